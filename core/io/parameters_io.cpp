#include "core/io/parameters_io.hpp"

#include <cmath>

#include "core/io/json_reader.hpp"

namespace sfgm {

namespace {

constexpr std::size_t kMaxParametersFileBytes = 1u << 20;

// Reads the 12 parameters of `values` (at `at`) as SI values or as levels.
SfgmParameters read_parameters(JsonReader& r, const nlohmann::json& values, const JsonReader::Json::json_pointer& at,
                               bool by_level) {
  SfgmParameters out;
  std::vector<std::string> keys;
  for (std::size_t i = 0; i < kParameterCount; ++i) keys.emplace_back(parameter_name(parameter_at(i)));
  if (!r.object(values, at, std::vector<std::string_view>(keys.begin(), keys.end()))) return out;
  for (std::size_t i = 0; i < kParameterCount; ++i) {
    const Parameter p = parameter_at(i);
    const char* name = keys[i].c_str();
    if (by_level) {
      if (const auto level = r.integer(values, at, name, 1, kLevelCount))
        out.set(p, level_value(p, static_cast<int>(*level)));
      continue;
    }
    const std::optional<double> x = r.number_in(values, at, name, 0.0, parameter_max(p));
    if (!x) continue;
    if ((p == Parameter::psi_kappa || p == Parameter::psi_h || p == Parameter::psi_rho) && *x <= 0.0)
      r.error(at / name, "an effective range must be positive");
    out.set(p, *x);
  }
  return out;
}

SfgmParameters read_parameters_document(JsonReader& r, const nlohmann::json& j) {
  using Pointer = JsonReader::Json::json_pointer;
  if (!j.is_object()) {
    r.error(Pointer(), "expected a JSON object with the 12 SFGM parameters, got " + describe_json(j));
    return {};
  }
  if (!j.contains("levels")) return read_parameters(r, j, Pointer(), false);
  if (j.size() != 1) r.error(Pointer(), "a levels file holds only the \"levels\" object");
  return read_parameters(r, j.at("levels"), Pointer("/levels"), true);
}

}  // namespace

SfgmParameters parameters_from_json(const nlohmann::json& j, const std::string& source) {
  JsonReader r(source);
  const SfgmParameters p = read_parameters_document(r, j);
  r.throw_if_any();
  return p;
}

SfgmParameters load_parameters(const std::filesystem::path& file) {
  return parse_parameters(read_text_file(file.string(), kMaxParametersFileBytes), file.string());
}

SfgmParameters parse_parameters(const std::string& text, const std::string& source) {
  JsonReader r(source);
  const std::optional<nlohmann::json> j = r.parse(text);
  r.throw_if_any();
  const SfgmParameters p = read_parameters_document(r, *j);
  r.throw_if_any();
  return p;
}

nlohmann::json parameters_to_json(const SfgmParameters& p) {
  nlohmann::json j = nlohmann::json::object();
  for (std::size_t i = 0; i < kParameterCount; ++i)
    j[std::string(parameter_name(parameter_at(i)))] = p.get(parameter_at(i));
  return j;
}

}  // namespace sfgm
