#include "core/io/policy_io.hpp"

#include <cstring>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/io/atomic_file.hpp"

namespace sfgm {
namespace {

using nlohmann::json;

constexpr const char* kMagic = "SFGM-POLICY";

[[noreturn]] void fail(const std::string& source, const std::string& what) {
  throw PolicyError(source + ": " + what);
}

std::string hex64(std::uint64_t v) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(v));
  return buf;
}

std::string order_name(ScenarioOrder o) { return o == ScenarioOrder::sample ? "sample" : "cycle"; }

json config_to_json(const TrainingConfig& c) {
  return {{"layout", std::string(layout_name(c.q.layout))},
          {"learning_rate", c.q.learning_rate},
          {"discount", c.q.discount},
          {"epsilon_start", c.q.epsilon_start},
          {"epsilon_decay", c.q.epsilon_decay},
          {"epsilon_min", c.q.epsilon_min},
          {"initial_q", static_cast<double>(c.q.initial_q)},
          {"sample_average_start", c.q.sample_average_start},
          {"trusted_updates", c.q.trusted_updates},
          {"scenario_order", order_name(c.order)},
          {"hold_while_state_unchanged", c.hold_while_state_unchanged},
          {"reward", c.guide_reward ? "guide" : "paper"},
          {"parameter_blend_time_s", c.parameter_blend_time_s},
          {"states", kStateCount},
          {"actions", kActionCount},
          {"parameters", kParameterCount}};
}

TrainingConfig config_from_json(const json& j, const std::string& source) {
  TrainingConfig c;
  const auto layout = layout_from_name(j.at("layout").get<std::string>());
  if (!layout) fail(source, "unknown action layout '" + j.at("layout").get<std::string>() + "'");
  c.q.layout = *layout;
  c.q.learning_rate = j.at("learning_rate").get<double>();
  c.q.discount = j.at("discount").get<double>();
  c.q.epsilon_start = j.at("epsilon_start").get<double>();
  c.q.epsilon_decay = j.at("epsilon_decay").get<double>();
  c.q.epsilon_min = j.at("epsilon_min").get<double>();
  c.q.initial_q = static_cast<float>(j.at("initial_q").get<double>());
  c.q.sample_average_start = j.at("sample_average_start").get<bool>();
  c.q.trusted_updates = j.at("trusted_updates").get<std::uint32_t>();
  const std::string order = j.at("scenario_order").get<std::string>();
  if (order != "cycle" && order != "sample") fail(source, "unknown scenario_order '" + order + "'");
  c.order = order == "sample" ? ScenarioOrder::sample : ScenarioOrder::cycle;
  c.hold_while_state_unchanged = j.at("hold_while_state_unchanged").get<bool>();
  const std::string reward = j.at("reward").get<std::string>();
  if (reward != "guide" && reward != "paper") fail(source, "unknown reward reading '" + reward + "'");
  c.guide_reward = reward == "guide";
  c.parameter_blend_time_s = j.value("parameter_blend_time_s", c.parameter_blend_time_s);  // absent before it was an option
  if (j.at("states").get<std::uint32_t>() != kStateCount || j.at("actions").get<int>() != kActionCount ||
      j.at("parameters").get<std::size_t>() != kParameterCount)
    fail(source, "made for a different state/action space (states " + j.at("states").dump() + ", actions " +
                     j.at("actions").dump() + ", parameters " + j.at("parameters").dump() + "), this build has " +
                     std::to_string(kStateCount) + ", " + std::to_string(kActionCount) + ", " +
                     std::to_string(kParameterCount));
  return c;
}

EpisodeStatus status_from_name(const std::string& name, const std::string& source) {
  for (EpisodeStatus s : {EpisodeStatus::running, EpisodeStatus::success, EpisodeStatus::collision,
                          EpisodeStatus::partner_lost, EpisodeStatus::timeout})
    if (name == status_name(s)) return s;
  fail(source, "unknown episode status '" + name + "'");
}

json history_to_json(const std::vector<EpisodeSummary>& history) {
  json rows = json::array();
  for (const EpisodeSummary& s : history)
    rows.push_back({s.episode, s.scenario, s.return_value, s.reward_sum, s.steps, s.success, status_name(s.status),
                    s.epsilon, s.explored_steps, s.wall_time_s});
  return rows;
}

std::vector<EpisodeSummary> history_from_json(const json& rows, const std::string& source) {
  std::vector<EpisodeSummary> history;
  for (const json& r : rows) {
    if (!r.is_array() || r.size() != 10) fail(source, "malformed training history row " + std::to_string(history.size()));
    EpisodeSummary s;
    s.episode = r[0].get<std::int64_t>();
    s.scenario = r[1].get<std::string>();
    s.return_value = r[2].get<double>();
    s.reward_sum = r[3].get<double>();
    s.steps = r[4].get<int>();
    s.success = r[5].get<bool>();
    s.status = status_from_name(r[6].get<std::string>(), source);
    s.epsilon = r[7].get<double>();
    s.explored_steps = r[8].get<int>();
    s.wall_time_s = r[9].get<double>();
    if (s.episode != static_cast<std::int64_t>(history.size()))
      fail(source, "training history is out of order at row " + std::to_string(history.size()));
    history.push_back(s);
  }
  return history;
}

json levels_to_json(const ParameterLevels& levels) {
  json j = json::object();
  for (std::size_t i = 0; i < kParameterCount; ++i) j[std::string(parameter_name(parameter_at(i)))] = levels[i];
  return j;
}

ParameterLevels levels_from_json(const json& j, const std::string& source) {
  ParameterLevels levels{};
  for (std::size_t i = 0; i < kParameterCount; ++i) {
    const int level = j.at(std::string(parameter_name(parameter_at(i)))).get<int>();
    if (level < 1 || level > kLevelCount) fail(source, "tuned baseline level out of 1..25");
    levels[i] = level;
  }
  return levels;
}

template <typename T>
void put(std::string& out, const T& v) {
  char buf[sizeof(T)];
  std::memcpy(buf, &v, sizeof(T));
  out.append(buf, sizeof(T));
}

template <typename T>
T take(const char*& p) {
  T v;
  std::memcpy(&v, p, sizeof(T));
  p += sizeof(T);
  return v;
}

std::size_t record_bytes(int tables) {
  return 2 * sizeof(std::uint32_t) +
         static_cast<std::size_t>(tables) * kActionCount * (sizeof(float) + sizeof(std::uint8_t));
}

}  // namespace


Policy policy_from_trainer(const Trainer& trainer) {
  Policy p{trainer.config(), trainer.seed(), {}, trainer.history(), std::nullopt, trainer.learner()};
  for (const Scenario& s : trainer.scenarios()) p.scenarios.push_back({s.name, scenario_fingerprint(s)});
  return p;
}

Trainer resume_trainer(Policy policy, std::vector<Scenario> scenarios, const std::string& source_name) {
  std::vector<ScenarioRef> given;
  for (const Scenario& s : scenarios) given.push_back({s.name, scenario_fingerprint(s)});
  if (given != policy.scenarios) {
    std::string what = "trained on scenarios [";
    for (std::size_t i = 0; i < policy.scenarios.size(); ++i)
      what += (i ? ", " : "") + policy.scenarios[i].name + " #" + hex64(policy.scenarios[i].fingerprint).substr(0, 8);
    what += "] but given [";
    for (std::size_t i = 0; i < given.size(); ++i)
      what += (i ? ", " : "") + given[i].name + " #" + hex64(given[i].fingerprint).substr(0, 8);
    fail(source_name, what + "]: resume needs the same scenario files in the same order");
  }
  return Trainer(std::move(scenarios), policy.config, policy.seed, std::move(policy.learner), std::move(policy.history));
}

std::string serialize_policy(const Policy& policy) {
  const QTables& t = policy.learner.tables();
  json header;
  header["format"] = "sfgm-policy";
  header["version"] = kPolicyVersion;
  header["config"] = config_to_json(policy.config);
  header["seed"] = std::to_string(policy.seed);  // as text: JSON numbers lose 64-bit seeds elsewhere
  json scenarios = json::array();
  for (const ScenarioRef& s : policy.scenarios) scenarios.push_back({{"name", s.name}, {"fingerprint", hex64(s.fingerprint)}});
  header["scenarios"] = scenarios;
  header["episodes"] = policy.history.size();
  header["history"] = history_to_json(policy.history);
  if (policy.tuned_baseline) {
    const TunedLevels& b = *policy.tuned_baseline;
    header["tuned_baseline"] = {{"levels", levels_to_json(b.levels)}, {"score", b.score},
                                {"success_percent", b.success_percent},
                                {"candidates_scored", b.candidates_scored}, {"method", b.method}};
  }
  const std::vector<std::uint32_t> visited = t.visited_states();
  header["visited_states"] = visited.size();
  header["tables"] = t.table_count();

  std::string payload;
  payload.reserve(visited.size() * record_bytes(t.table_count()));
  for (std::uint32_t x : visited) {
    put(payload, x);
    put(payload, t.visits(x));
    for (int k = 0; k < t.table_count(); ++k)
      for (int a = 0; a < kActionCount; ++a) put(payload, t.q(k, x, a));
    for (int k = 0; k < t.table_count(); ++k)
      for (int a = 0; a < kActionCount; ++a) put(payload, t.update_count(k, x, a));
  }
  const std::string head = header.dump(1) + "\n";
  std::uint64_t sum = fnv1a64(head.data(), head.size());
  sum = fnv1a64(payload.data(), payload.size(), sum);
  std::ostringstream first;
  first << kMagic << ' ' << kPolicyVersion << ' ' << head.size() << ' ' << payload.size() << ' ' << hex64(sum) << '\n';
  return first.str() + head + payload;
}

Policy parse_policy(const std::string& bytes, const std::string& source) {
  const std::size_t eol = bytes.find('\n');
  if (eol == std::string::npos || eol > 200) fail(source, "not an SFGM policy file (no header line)");
  std::istringstream first(bytes.substr(0, eol));
  std::string magic, sum_hex;
  long long version = 0, head_size = -1, payload_size = -1;
  first >> magic >> version >> head_size >> payload_size >> sum_hex;
  if (magic != kMagic) fail(source, "not an SFGM policy file (starts with '" + bytes.substr(0, std::min<std::size_t>(eol, 20)) + "')");
  if (version != kPolicyVersion)
    fail(source, "policy format version " + std::to_string(version) + ", this build reads version " + std::to_string(kPolicyVersion));
  if (!first || head_size < 0 || payload_size < 0 || sum_hex.size() != 16) fail(source, "malformed header line");
  const std::size_t expected = eol + 1 + static_cast<std::size_t>(head_size) + static_cast<std::size_t>(payload_size);
  if (bytes.size() < expected)
    fail(source, "truncated: " + std::to_string(bytes.size()) + " bytes, the header announces " + std::to_string(expected));
  if (bytes.size() > expected)
    fail(source, "corrupt: " + std::to_string(bytes.size() - expected) + " unexpected bytes after the payload");
  const char* head_begin = bytes.data() + eol + 1;
  const char* payload_begin = head_begin + head_size;
  std::uint64_t sum = fnv1a64(head_begin, static_cast<std::size_t>(head_size));
  sum = fnv1a64(payload_begin, static_cast<std::size_t>(payload_size), sum);
  if (hex64(sum) != sum_hex) fail(source, "corrupt: checksum mismatch (file says " + sum_hex + ", content gives " + hex64(sum) + ")");

  json header;
  try {
    header = json::parse(head_begin, payload_begin);
  } catch (const json::exception& e) {
    fail(source, std::string("corrupt JSON header: ") + e.what());
  }
  try {
    if (header.at("format") != "sfgm-policy") fail(source, "header format is not sfgm-policy");
    const TrainingConfig config = config_from_json(header.at("config"), source);
    Policy p{config, 0, {}, {}, std::nullopt, QLearner(config.q)};
    p.seed = std::stoull(header.at("seed").get<std::string>());
    for (const json& s : header.at("scenarios"))
      p.scenarios.push_back({s.at("name").get<std::string>(), std::stoull(s.at("fingerprint").get<std::string>(), nullptr, 16)});
    p.history = history_from_json(header.at("history"), source);
    if (header.at("episodes").get<std::size_t>() != p.history.size())
      fail(source, "episode count " + header.at("episodes").dump() + " differs from the history's " + std::to_string(p.history.size()));
    if (header.contains("tuned_baseline")) {
      const json& b = header.at("tuned_baseline");
      TunedLevels t;
      t.levels = levels_from_json(b.at("levels"), source);
      t.score = b.at("score").get<double>();
      t.success_percent = b.at("success_percent").get<double>();
      t.candidates_scored = b.at("candidates_scored").get<int>();
      t.method = b.at("method").get<std::string>();
      p.tuned_baseline = t;
    }
    QTables& t = p.learner.tables();
    if (header.at("tables").get<int>() != t.table_count())
      fail(source, "table count " + header.at("tables").dump() + " does not fit layout " + std::string(layout_name(config.q.layout)));
    const std::size_t states = header.at("visited_states").get<std::size_t>();
    if (states * record_bytes(t.table_count()) != static_cast<std::size_t>(payload_size))
      fail(source, "payload of " + std::to_string(payload_size) + " bytes does not hold " + std::to_string(states) + " states");
    const char* cursor = payload_begin;
    long long previous = -1;
    for (std::size_t i = 0; i < states; ++i) {
      const auto x = take<std::uint32_t>(cursor);
      const auto visits = take<std::uint32_t>(cursor);
      if (x >= kStateCount || static_cast<long long>(x) <= previous || visits == 0)
        fail(source, "corrupt payload: bad state record " + std::to_string(i));
      previous = x;
      t.set_visits(x, visits);
      for (int k = 0; k < t.table_count(); ++k)
        for (int a = 0; a < kActionCount; ++a) t.set_q(k, x, a, take<float>(cursor));
      for (int k = 0; k < t.table_count(); ++k)
        for (int a = 0; a < kActionCount; ++a) t.set_update_count(k, x, a, take<std::uint8_t>(cursor));
    }
    return p;
  } catch (const json::exception& e) {
    fail(source, std::string("malformed header: ") + e.what());
  } catch (const std::logic_error& e) {  // stoull
    fail(source, std::string("malformed header value: ") + e.what());
  }
}

void save_policy(const Policy& policy, const std::filesystem::path& file) {
  write_file_atomically(file, serialize_policy(policy));
}

Policy load_policy(const std::filesystem::path& file) {
  std::string bytes;
  try {
    bytes = read_file(file);
  } catch (const std::exception& e) {
    throw PolicyError(e.what());
  }
  return parse_policy(bytes, file.string());
}

}  // namespace sfgm
