#include "core/io/parameters_io.hpp"

#include <cmath>
#include <stdexcept>

#include "core/io/atomic_file.hpp"

namespace sfgm {
namespace {

[[noreturn]] void fail(const std::string& source, const std::string& where, const std::string& what) {
  throw std::runtime_error(source + ": " + where + ": " + what);
}

}  // namespace

SfgmParameters parameters_from_json(const nlohmann::json& j, const std::string& source) {
  if (!j.is_object()) fail(source, "/", "expected a JSON object with the 12 SFGM parameters");
  const bool by_level = j.contains("levels");
  const nlohmann::json& values = by_level ? j.at("levels") : j;
  if (by_level && j.size() != 1) fail(source, "/", "a levels file holds only the \"levels\" object");
  const std::string prefix = by_level ? "/levels/" : "/";
  if (!values.is_object()) fail(source, prefix, "expected an object");
  for (const auto& [key, value] : values.items())
    if (!parameter_from_name(key)) fail(source, prefix + key, "unknown parameter");
  SfgmParameters out;
  for (std::size_t i = 0; i < kParameterCount; ++i) {
    const Parameter p = parameter_at(i);
    const std::string name(parameter_name(p));
    if (!values.contains(name)) fail(source, prefix + name, "missing parameter");
    const nlohmann::json& v = values.at(name);
    if (!v.is_number()) fail(source, prefix + name, "expected a number");
    const double x = v.get<double>();
    if (!std::isfinite(x)) fail(source, prefix + name, "not a finite number");
    if (by_level) {
      if (!v.is_number_integer() || x < 1 || x > kLevelCount)
        fail(source, prefix + name, "level must be an integer in 1..25");
      out.set(p, level_value(p, v.get<int>()));
    } else {
      if (x < 0.0 || x > parameter_max(p))
        fail(source, prefix + name, "must lie in [0, " + std::to_string(parameter_max(p)) + "]");
      if ((p == Parameter::psi_kappa || p == Parameter::psi_h || p == Parameter::psi_rho) && x <= 0.0)
        fail(source, prefix + name, "an effective range must be positive");
      out.set(p, x);
    }
  }
  return out;
}

SfgmParameters load_parameters(const std::filesystem::path& file) {
  const std::string text = read_file(file);
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    throw std::runtime_error(file.string() + ": invalid JSON: " + e.what());
  }
  return parameters_from_json(j, file.string());
}

nlohmann::json parameters_to_json(const SfgmParameters& p) {
  nlohmann::json j = nlohmann::json::object();
  for (std::size_t i = 0; i < kParameterCount; ++i)
    j[std::string(parameter_name(parameter_at(i)))] = p.get(parameter_at(i));
  return j;
}

}  // namespace sfgm
