// The policy header's schema (policy_header.hpp): the writer and, key by key, the reader.
#include "core/io/policy_header.hpp"

#include <cerrno>
#include <climits>
#include <cstdio>
#include <cstdlib>

#include "core/io/json_reader.hpp"
#include "core/io/scenario_limits.hpp"
#include "core/model/state.hpp"

namespace sfgm::policy_detail {

using Json = nlohmann::json;
using Pointer = Json::json_pointer;

namespace {

// Ranges a training configuration can meaningfully take (the CLI's options have the same).
constexpr double kMaxAbsInitialQ = 1e6;
constexpr std::int64_t kMaxTrustedUpdates = 255;  // update counts saturate at 255

Json levels_to_json(const ParameterLevels& levels);
ParameterLevels levels_from_json(JsonReader& r, const Json& j, const Pointer& at);

Json config_to_json(const TrainingConfig& c) {
  Json j = {{"layout", std::string(layout_name(c.q.layout))},
            {"learning_rate", c.q.learning_rate},
            {"discount", c.q.discount},
            {"epsilon_start", c.q.epsilon_start},
            {"epsilon_decay", c.q.epsilon_decay},
            {"epsilon_min", c.q.epsilon_min},
            {"initial_q", static_cast<double>(c.q.initial_q)},
            {"sample_average_start", c.q.sample_average_start},
            {"trusted_updates", c.q.trusted_updates},
            {"scenario_order", c.order == ScenarioOrder::sample ? "sample" : "cycle"},
            {"hold_while_state_unchanged", c.hold_while_state_unchanged},
            {"reward", c.guide_reward ? "guide" : "paper"},
            {"parameter_blend_time_s", c.parameter_blend_time_s},
            {"states", state_count(c.q.state_extras)},
            {"actions", kActionCount},
            {"parameters", kParameterCount}};
  // Only when not the mid levels, so that a policy trained without --fallback tuned is the
  // same file as before the option existed.
  if (c.q.fallback_levels != mid_levels()) j["fallback_levels"] = levels_to_json(c.q.fallback_levels);
  if (c.q.correction_margin >= 0.0) j["correction_margin"] = c.q.correction_margin;
  if (c.q.state_extras.any()) j["state_extras"] = state_extras_text(c.q.state_extras);
  if (c.turn_weight != 1.0) j["turn_weight"] = c.turn_weight;
  if (c.heading_step_weight > 0.0) j["heading_step_weight"] = c.heading_step_weight;
  if (c.turn_credit.weight > 0.0) {  // only when on: a policy trained without it is the same file as before
    j["turn_credit"] = c.turn_credit.weight;
    j["turn_credit_horizon_s"] = c.turn_credit.horizon_s;
  }
  return j;
}

TrainingConfig config_from_json(JsonReader& r, const Json& j, const Pointer& at) {
  TrainingConfig c;
  if (!r.object(j, at,
                {"layout", "learning_rate", "discount", "epsilon_start", "epsilon_decay", "epsilon_min", "initial_q",
                 "sample_average_start", "trusted_updates", "scenario_order", "hold_while_state_unchanged", "reward",
                 "states", "actions", "parameters"},
                {"parameter_blend_time_s", "fallback_levels", "correction_margin", "turn_weight", "turn_credit",
                 "turn_credit_horizon_s", "heading_step_weight",
                 "state_extras"}))  // optional: absent in older files (and for mid)
    return c;
  if (const auto layout = r.choice(j, at, "layout", {"per-parameter", "joint"}))
    c.q.layout = *layout == 0 ? ActionLayout::per_parameter : ActionLayout::joint;
  c.q.learning_rate = r.number_in(j, at, "learning_rate", 1e-9, 1.0).value_or(c.q.learning_rate);
  c.q.discount = r.number_in(j, at, "discount", 0.0, 1.0).value_or(c.q.discount);
  c.q.epsilon_start = r.number_in(j, at, "epsilon_start", 0.0, 1.0).value_or(c.q.epsilon_start);
  c.q.epsilon_decay = r.number_in(j, at, "epsilon_decay", 1e-9, 1.0).value_or(c.q.epsilon_decay);
  c.q.epsilon_min = r.number_in(j, at, "epsilon_min", 0.0, 1.0).value_or(c.q.epsilon_min);
  c.q.initial_q =
      static_cast<float>(r.number_in(j, at, "initial_q", -kMaxAbsInitialQ, kMaxAbsInitialQ).value_or(c.q.initial_q));
  c.q.sample_average_start = r.boolean(j, at, "sample_average_start").value_or(true);
  c.q.trusted_updates =
      static_cast<std::uint32_t>(r.integer(j, at, "trusted_updates", 0, kMaxTrustedUpdates).value_or(0));
  if (const auto order = r.choice(j, at, "scenario_order", {"cycle", "sample"}))
    c.order = *order == 0 ? ScenarioOrder::cycle : ScenarioOrder::sample;
  c.hold_while_state_unchanged = r.boolean(j, at, "hold_while_state_unchanged").value_or(true);
  if (const auto reward = r.choice(j, at, "reward", {"guide", "paper"})) c.guide_reward = *reward == 0;
  if (j.contains("parameter_blend_time_s"))
    c.parameter_blend_time_s =
        r.number_in(j, at, "parameter_blend_time_s", 0.0, 1e3).value_or(c.parameter_blend_time_s);
  if (j.contains("fallback_levels"))
    c.q.fallback_levels = levels_from_json(r, j.at("fallback_levels"), at / "fallback_levels");
  if (j.contains("turn_weight")) c.turn_weight = r.number_in(j, at, "turn_weight", 0.0, 1e3).value_or(1.0);
  if (j.contains("turn_credit")) c.turn_credit.weight = r.number_in(j, at, "turn_credit", 0.0, 1e4).value_or(0.0);
  if (j.contains("heading_step_weight"))
    c.heading_step_weight = r.number_in(j, at, "heading_step_weight", 0.0, 1e3).value_or(0.0);
  if (j.contains("turn_credit_horizon_s"))
    c.turn_credit.horizon_s = r.number_in(j, at, "turn_credit_horizon_s", 0.0, 1e3).value_or(c.turn_credit.horizon_s);
  if (j.contains("correction_margin"))
    c.q.correction_margin = r.number_in(j, at, "correction_margin", 0.0, kMaxAbsInitialQ).value_or(-1.0);
  if (j.contains("state_extras")) {
    std::string bad;
    const std::optional<std::string> text = r.string(j, at, "state_extras");
    const std::optional<StateExtras> extras = text ? parse_state_extras(*text, &bad) : std::nullopt;
    if (extras)
      c.q.state_extras = *extras;
    else if (text)
      r.error(at / "state_extras", "unknown state extra \"" + bad + "\" (passage-width, turn-ahead)");
  }
  if (c.q.layout == ActionLayout::joint && c.q.fallback_levels != mid_levels())
    r.error(at / "fallback_levels", "the joint layout falls back to the mid levels only");
  const auto space = [&](const char* key, std::int64_t expected) {
    const Json* v = r.member(j, at, key);
    if (v && !(v->is_number_integer() && v->get<std::int64_t>() == expected))
      r.error(at / key, "made for a different state/action space: " + describe_json(*v) + ", this build has " +
                            std::to_string(expected));
  };
  space("states", state_count(c.q.state_extras));
  space("actions", kActionCount);
  space("parameters", static_cast<std::int64_t>(kParameterCount));
  return c;
}

// A 64-bit number written as text: all digits (base 10 or 16), no sign, no trailing junk.
std::optional<std::uint64_t> number_text(JsonReader& r, const Json& j, const Pointer& at, const char* key, int base) {
  const std::optional<std::string> s = r.string(j, at, key);
  if (!s) return std::nullopt;
  const char* digits = base == 16 ? "0123456789abcdefABCDEF" : "0123456789";
  const std::size_t max_digits = base == 16 ? 16 : 20;
  if (s->empty() || s->size() > max_digits || s->find_first_not_of(digits) != std::string::npos) {
    r.error(at / key, std::string("expected ") + (base == 16 ? "up to 16 hex digits" : "a decimal number as text") +
                          ", got " + describe_json(j.at(key)));
    return std::nullopt;
  }
  errno = 0;
  const unsigned long long v = std::strtoull(s->c_str(), nullptr, base);
  if (errno == ERANGE) {
    r.error(at / key, "does not fit 64 bits");
    return std::nullopt;
  }
  return v;
}

Json history_to_json(const std::vector<EpisodeSummary>& history) {
  Json rows = Json::array();
  for (const EpisodeSummary& s : history)
    rows.push_back({s.episode, s.scenario, s.return_value, s.reward_sum, s.steps, s.success, status_name(s.status),
                    s.epsilon, s.explored_steps});
  return rows;
}

std::vector<EpisodeSummary> history_from_json(JsonReader& r, const Json& j, const Pointer& at) {
  std::vector<EpisodeSummary> history;
  const Json* rows = r.array(j, at, "history");
  if (rows == nullptr) return history;
  for (std::size_t i = 0; i < rows->size(); ++i) {
    const Json& row = (*rows)[i];
    const Pointer p = at / "history" / i;
    // Nine values; files written while the history still held wall time have a tenth, ignored.
    if (!row.is_array() || (row.size() != 9 && row.size() != 10)) {
      r.error(p, "expected a training history row of 9 values, got " + describe_json(row));
      return history;
    }
    EpisodeSummary s;
    s.episode = r.integer(row[0], p / 0, static_cast<std::int64_t>(i), static_cast<std::int64_t>(i)).value_or(0);
    s.scenario = r.string(row[1], p / 1).value_or("");
    // A scenario name, as the scenario checks allow it: it reaches curve.csv and terminals.
    if (s.scenario.size() > kMaxNameBytes)
      r.error(p / 1, "scenario name of " + std::to_string(s.scenario.size()) + " bytes, more than the limit of " +
                         std::to_string(kMaxNameBytes));
    else if (escape_control(s.scenario) != s.scenario)
      r.error(p / 1, "scenario name holds characters that cannot be shown as they are: \"" +
                         escape_control(s.scenario) + "\"");
    s.return_value = r.number(row[2], p / 2).value_or(0.0);
    s.reward_sum = r.number(row[3], p / 3).value_or(0.0);
    s.steps = static_cast<int>(r.integer(row[4], p / 4, 0, INT32_MAX).value_or(0));
    s.success = r.boolean(row[5], p / 5).value_or(false);
    if (const auto name = r.string(row[6], p / 6)) {
      bool known = false;
      for (EpisodeStatus status : {EpisodeStatus::running, EpisodeStatus::success, EpisodeStatus::collision,
                                   EpisodeStatus::partner_lost, EpisodeStatus::timeout})
        if (*name == status_name(status)) {
          s.status = status;
          known = true;
        }
      if (!known) r.error(p / 6, "unknown episode status " + describe_json(row[6]));
    }
    s.epsilon = r.number(row[7], p / 7).value_or(0.0);
    if (s.epsilon < 0.0 || s.epsilon > 1.0) r.error(p / 7, "epsilon must lie in [0, 1]");
    s.explored_steps = static_cast<int>(r.integer(row[8], p / 8, 0, INT32_MAX).value_or(0));
    history.push_back(s);
  }
  return history;
}

Json levels_to_json(const ParameterLevels& levels) {
  Json j = Json::object();
  for (std::size_t i = 0; i < kParameterCount; ++i) j[std::string(parameter_name(parameter_at(i)))] = levels[i];
  return j;
}

ParameterLevels levels_from_json(JsonReader& r, const Json& j, const Pointer& at) {
  ParameterLevels levels{};
  levels.fill(1);
  std::vector<std::string> keys;
  for (std::size_t i = 0; i < kParameterCount; ++i) keys.emplace_back(parameter_name(parameter_at(i)));
  if (r.object(j, at, std::vector<std::string_view>(keys.begin(), keys.end())))
    for (std::size_t i = 0; i < kParameterCount; ++i)
      levels[i] = static_cast<int>(r.integer(j, at, keys[i].c_str(), 1, kLevelCount).value_or(1));
  return levels;
}

TunedLevels tuned_from_json(JsonReader& r, const Json& j, const Pointer& at) {
  TunedLevels t;
  if (!r.object(j, at, {"levels", "score", "success_percent", "candidates_scored", "method"})) return t;
  if (const Json* levels = r.member(j, at, "levels")) t.levels = levels_from_json(r, *levels, at / "levels");
  t.score = r.number(j, at, "score").value_or(0.0);
  t.success_percent = r.number_in(j, at, "success_percent", 0.0, 100.0).value_or(0.0);
  t.candidates_scored = static_cast<int>(r.integer(j, at, "candidates_scored", 0, INT32_MAX).value_or(0));
  t.method = r.string(j, at, "method").value_or("");
  return t;
}

}  // namespace

Json header_to_json(const PolicyHeader& policy) {
  Json header;
  header["format"] = "sfgm-policy";
  header["version"] = kPolicyVersion;
  header["config"] = config_to_json(policy.config);
  header["seed"] = std::to_string(policy.seed);  // as text: JSON numbers lose 64-bit seeds elsewhere
  Json scenarios = Json::array();
  for (const ScenarioRef& s : policy.scenarios)
    scenarios.push_back({{"name", s.name}, {"fingerprint", hex64(s.fingerprint)}});
  header["scenarios"] = scenarios;
  header["episodes"] = policy.history.size();
  header["history"] = history_to_json(policy.history);
  if (policy.tuned_baseline) {
    const TunedLevels& b = *policy.tuned_baseline;
    header["tuned_baseline"] = {{"levels", levels_to_json(b.levels)},
                                {"score", b.score},
                                {"success_percent", b.success_percent},
                                {"candidates_scored", b.candidates_scored},
                                {"method", b.method}};
  }
  header["visited_states"] = policy.visited_states;
  header["tables"] = policy.tables;
  return header;
}

PolicyHeader read_policy_header(const std::string& text, const std::string& source, std::size_t first_line) {
  JsonReader r(source, first_line);
  const std::optional<Json> parsed = r.parse(text);
  r.throw_if_any();
  const Json& j = *parsed;
  const Pointer at;
  PolicyHeader h;
  if (!r.object(j, at,
                {"format", "version", "config", "seed", "scenarios", "episodes", "history", "visited_states", "tables"},
                {"tuned_baseline"})) {
    r.throw_if_any();
  }
  if (const auto format = r.string(j, at, "format"); format && *format != "sfgm-policy")
    r.error(at / "format", "not sfgm-policy: " + describe_json(j.at("format")));
  r.integer(j, at, "version", kPolicyVersion, kPolicyVersion);
  if (const Json* config = r.member(j, at, "config")) h.config = config_from_json(r, *config, at / "config");
  h.seed = number_text(r, j, at, "seed", 10).value_or(0);
  if (const Json* list = r.array(j, at, "scenarios"))
    for (std::size_t i = 0; i < list->size(); ++i) {
      const Json& s = (*list)[i];
      const Pointer p = at / "scenarios" / i;
      if (!r.object(s, p, {"name", "fingerprint"})) continue;
      h.scenarios.push_back({r.string(s, p, "name").value_or(""), number_text(r, s, p, "fingerprint", 16).value_or(0)});
    }
  h.history = history_from_json(r, j, at);
  if (const auto episodes = r.unsigned_integer(j, at, "episodes"); episodes && *episodes != h.history.size())
    r.error(at / "episodes", "episode count " + std::to_string(*episodes) + " differs from the history's " +
                                 std::to_string(h.history.size()));
  if (j.contains("tuned_baseline"))
    h.tuned_baseline = tuned_from_json(r, j.at("tuned_baseline"), at / "tuned_baseline");
  h.visited_states =
      static_cast<std::size_t>(r.integer(j, at, "visited_states", 0, state_count(h.config.q.state_extras)).value_or(0));
  h.tables = static_cast<int>(r.integer(j, at, "tables", 1, static_cast<std::int64_t>(kParameterCount)).value_or(1));
  r.throw_if_any();
  return h;
}

}  // namespace sfgm::policy_detail
