// Reading the recording (trajectory_io.hpp, docs/RECORDING.md) with the strict JSON reader:
// every line is parsed on its own, every field checked (types, ranges, unknown keys), and a
// refusal names the file, the line, the column and the JSON pointer inside the line.
#include <climits>
#include <cmath>
#include <limits>
#include <string_view>
#include <utility>
#include <vector>

#include "core/io/json_reader.hpp"
#include "core/io/scenario_io_detail.hpp"
#include "core/io/text_lines.hpp"
#include "core/io/trajectory_fields.hpp"
#include "core/io/trajectory_io.hpp"
#include "core/model/lrf.hpp"
#include "core/model/state.hpp"

namespace sfgm {

using Json = nlohmann::json;
using Pointer = Json::json_pointer;
using namespace trajectory_fields;

namespace {

// A recording of the longest allowed episode (1 h at 20 decisions per second) is ~1.5 GB.
constexpr std::size_t kMaxRecordingBytes = std::size_t{2} << 30;
// One line: the header holds the scenario (at most 8 MiB as a file, a little more as written
// back); a frame of 1,000 people and a 1,081-beam scan takes well under 1 MiB.
constexpr std::size_t kMaxRecordingLineBytes = std::size_t{32} << 20;

template <class Table>
void add_names(const Table& table, std::vector<std::string_view>& names) {
  for (const auto& field : table) names.emplace_back(field.name);
}

double number_or_zero(JsonReader& r, const Json& v, const Pointer& at, const char* key) {
  return r.recorded_number(v, at, key).value_or(0.0);
}
Vec2 vec_or_zero(JsonReader& r, const Json& v, const Pointer& at, const char* key) {
  return r.recorded_vec2(v, at, key).value_or(Vec2(0.0, 0.0));
}

// An agent's state is a body's: NaN or an infinity there ("nan", "inf") is no position.
void agent_fields(JsonReader& r, const Json& v, const Pointer& at, AgentState& a) {
  a.position = vec_or_zero(r, v, at, "position");
  a.velocity = vec_or_zero(r, v, at, "velocity");
  a.heading_rad = number_or_zero(r, v, at, "heading_rad");
  a.radius_m = number_or_zero(r, v, at, "radius_m");
  const auto finite = [&](bool ok, const char* key, const char* what) {
    if (!ok) r.error(at / key, std::string("must be finite: ") + what + " of a body, not NaN or an infinity");
  };
  finite(a.position.allFinite(), "position", "the position");
  finite(a.velocity.allFinite(), "velocity", "the velocity");
  finite(std::isfinite(a.heading_rad), "heading_rad", "the heading");
  finite(std::isfinite(a.radius_m), "radius_m", "the radius");
}

AgentState agent_from(JsonReader& r, const Json& v, const Pointer& at) {
  AgentState a;
  if (!r.object(v, at, {"position", "velocity", "heading_rad", "radius_m"})) return a;
  agent_fields(r, v, at, a);
  return a;
}

// A person of a frame; a replayed one (scenario format 3) also has his file's "track_id".
AgentState person_from(JsonReader& r, const Json& v, const Pointer& at, std::optional<std::int64_t>& track_id) {
  track_id.reset();
  if (!v.is_object() || !v.contains("track_id")) return agent_from(r, v, at);
  AgentState a;
  if (!r.object(v, at, {"position", "velocity", "heading_rad", "radius_m", "track_id"})) return a;
  agent_fields(r, v, at, a);
  track_id =
      r.integer(v, at, "track_id", std::numeric_limits<std::int64_t>::min(), std::numeric_limits<std::int64_t>::max())
          .value_or(0);
  return a;
}

template <class T, std::size_t N>
void read_doubles(JsonReader& r, const Json& v, const Pointer& at, const std::array<DoubleField<T>, N>& fields,
                  T& out) {
  std::vector<std::string_view> names;
  add_names(fields, names);
  if (!r.object(v, at, names)) return;
  for (const auto& field : fields) out.*field.member = number_or_zero(r, v, at, field.name);
}

ForceBreakdown forces_from(JsonReader& r, const Json& v, const Pointer& at) {
  ForceBreakdown f;
  static const std::vector<std::string_view> names = [] {
    std::vector<std::string_view> all;
    add_names(kForceVectors, all);
    add_names(kForceScalars, all);
    add_names(kForceFlags, all);
    return all;
  }();
  if (!r.object(v, at, names)) return f;
  for (const auto& field : kForceVectors) f.*field.member = vec_or_zero(r, v, at, field.name);
  for (const auto& field : kForceScalars) f.*field.member = number_or_zero(r, v, at, field.name);
  for (const auto& field : kForceFlags) f.*field.member = r.boolean(v, at, field.name).value_or(false);
  return f;
}

SfgmParameters parameters_from(JsonReader& r, const Json& v, const Pointer& at) {
  SfgmParameters p;
  std::vector<std::string> keys;
  for (std::size_t i = 0; i < kParameterCount; ++i) keys.emplace_back(parameter_name(parameter_at(i)));
  const std::vector<std::string_view> names(keys.begin(), keys.end());
  if (!r.object(v, at, names)) return p;
  for (std::size_t i = 0; i < kParameterCount; ++i) p.set(parameter_at(i), number_or_zero(r, v, at, keys[i].c_str()));
  return p;
}

// Each level in 1..25, or all 0 when the parameters were given as values (`sfgm run --params`).
ParameterLevels levels_from(JsonReader& r, const Json& v, const Pointer& at) {
  ParameterLevels levels{};
  const Json* list = r.array(v, at, "levels", kParameterCount);
  if (list == nullptr) return levels;
  for (std::size_t i = 0; i < kParameterCount; ++i)
    levels[i] = static_cast<int>(r.integer((*list)[i], at / "levels" / i, 0, kLevelCount).value_or(0));
  const bool all_zero = std::all_of(levels.begin(), levels.end(), [](int l) { return l == 0; });
  const bool none_zero = std::none_of(levels.begin(), levels.end(), [](int l) { return l == 0; });
  if (!all_zero && !none_zero)
    r.error(at / "levels", "levels are either all 0 (parameters given as values) or each in 1..25");
  return levels;
}

BodyRef body_from(JsonReader& r, const Json& v, const Pointer& at) {
  BodyRef b;
  if (!r.object(v, at, {"kind", "index"})) return b;
  if (const auto kind = r.choice(v, at, "kind", {"robot", "partner", "person", "obstacle"})) b.kind = kBodyKinds[*kind];
  b.index = static_cast<int>(r.integer(v, at, "index", -1, INT_MAX).value_or(0));
  return b;
}

LrfScan scan_from(JsonReader& r, const Json& v, const Pointer& at) {
  LrfScan s;
  if (!r.object(v, at, {"sensor", "max_range_m", "field_of_view_rad", "ranges_m", "hit_kinds"})) return s;
  if (const Json* sensor = r.member(v, at, "sensor");
      sensor && r.object(*sensor, at / "sensor", {"position", "heading_rad"})) {
    s.sensor.position = vec_or_zero(r, *sensor, at / "sensor", "position");
    s.sensor.heading_rad = number_or_zero(r, *sensor, at / "sensor", "heading_rad");
  }
  s.max_range_m = number_or_zero(r, v, at, "max_range_m");
  s.field_of_view_rad = number_or_zero(r, v, at, "field_of_view_rad");
  const Json* ranges = r.array(v, at, "ranges_m");
  const std::size_t n = ranges ? ranges->size() : 0;
  s.ranges_m.reserve(n);
  for (std::size_t i = 0; i < n; ++i)
    s.ranges_m.push_back(static_cast<float>(r.recorded_number((*ranges)[i], at / "ranges_m" / i).value_or(0.0)));
  const std::optional<std::string> codes = r.string(v, at, "hit_kinds");
  if (!codes) return s;
  if (ranges && codes->size() != n) {
    r.error(at / "hit_kinds",
            "has " + std::to_string(codes->size()) + " hit kinds for " + std::to_string(n) + " ranges");
    return s;
  }
  s.hit_kinds.reserve(codes->size());
  for (std::size_t i = 0; i < codes->size(); ++i) {
    const char c = (*codes)[i];
    if (c < '0' || c > '3') {
      r.error(at / "hit_kinds", "character " + std::to_string(i) + " is '" + escape_control(std::string(1, c)) +
                                    "', expected 0 (none), 1 (obstacle), 2 (person) or 3 (partner)");
      return s;
    }
    s.hit_kinds.push_back(static_cast<HitKind>(c - '0'));
  }
  return s;
}

CollisionEvent collision_from(JsonReader& r, const Json& v, const Pointer& at) {
  CollisionEvent e;
  if (!r.object(v, at, {"time_s", "a", "b", "point"})) return e;
  e.time_s = number_or_zero(r, v, at, "time_s");
  if (const Json* a = r.member(v, at, "a")) e.a = body_from(r, *a, at / "a");
  if (const Json* b = r.member(v, at, "b")) e.b = body_from(r, *b, at / "b");
  e.point = vec_or_zero(r, v, at, "point");
  return e;
}

PersonForces person_forces_from(JsonReader& r, const Json& v, const Pointer& at) {
  PersonForces p;
  std::vector<std::string_view> names;
  add_names(kPersonForceFields, names);
  if (!r.object(v, at, names)) return p;
  for (const auto& field : kPersonForceFields) p.*field.member = vec_or_zero(r, v, at, field.name);
  return p;
}

Hand hand_from(JsonReader& r, const Json& v, const Pointer& at) {
  Hand h;
  if (!r.object(v, at, {"agent", "person", "target_m", "time_constant_s", "max_speed_mps"})) return h;
  if (const auto agent = r.choice(v, at, "agent", {"person", "partner"}))
    h.agent = *agent == 1 ? Hand::Agent::partner : Hand::Agent::person;
  h.person = static_cast<int>(r.integer(v, at, "person", 0, INT_MAX).value_or(0));
  h.target_m = vec_or_zero(r, v, at, "target_m");
  h.time_constant_s = r.number_in(v, at, "time_constant_s", 1e-3, 1e3).value_or(0.15);
  h.max_speed_mps = r.number_in(v, at, "max_speed_mps", 0.0, 1e3).value_or(3.0);
  return h;
}

Frame read_frame(JsonReader& r, const Json& j) {
  const Pointer at;
  Frame f;
  if (!r.object(j, at,
                {"index", "time_s", "robot", "robot_forward_mps", "robot_turn_rps", "partner", "partner_features",
                 "people", "forces", "desired_velocity", "local_goal", "parameters", "levels", "state_index", "reward",
                 "scan", "collisions"},
                {"people_forces", "hand"}))
    return f;
  f.index = static_cast<int>(r.integer(j, at, "index", 0, INT_MAX).value_or(0));
  f.time_s = number_or_zero(r, j, at, "time_s");
  if (const Json* v = r.member(j, at, "robot")) f.robot = agent_from(r, *v, at / "robot");
  f.robot_forward_mps = number_or_zero(r, j, at, "robot_forward_mps");
  f.robot_turn_rps = number_or_zero(r, j, at, "robot_turn_rps");
  if (const Json* v = r.member(j, at, "partner")) f.partner = agent_from(r, *v, at / "partner");
  if (const Json* v = r.member(j, at, "partner_features"))
    read_doubles(r, *v, at / "partner_features", kPartnerFeatureFields, f.partner_features);
  if (const Json* people = r.array(j, at, "people")) {
    std::optional<std::int64_t> track_id;
    for (std::size_t i = 0; i < people->size(); ++i) {
      f.people.push_back(person_from(r, (*people)[i], at / "people" / i, track_id));
      if (track_id)
        f.track_ids.push_back(*track_id);
      else if (!f.track_ids.empty())
        r.error(at / "people" / i, "a person without \"track_id\" after a replayed one: the replayed come last");
    }
  }
  if (const Json* v = r.member(j, at, "forces")) f.forces = forces_from(r, *v, at / "forces");
  f.desired_velocity = vec_or_zero(r, j, at, "desired_velocity");
  f.local_goal = vec_or_zero(r, j, at, "local_goal");
  if (const Json* v = r.member(j, at, "parameters")) f.parameters = parameters_from(r, *v, at / "parameters");
  f.levels = levels_from(r, j, at);
  f.state_index = static_cast<std::uint32_t>(r.integer(j, at, "state_index", 0, kStateCount - 1).value_or(0));
  if (const Json* v = r.member(j, at, "reward")) read_doubles(r, *v, at / "reward", kRewardFields, f.reward);
  if (const Json* v = r.member(j, at, "scan")) f.scan = scan_from(r, *v, at / "scan");
  if (const Json* list = r.array(j, at, "collisions"))
    for (std::size_t i = 0; i < list->size(); ++i)
      f.collisions.push_back(collision_from(r, (*list)[i], at / "collisions" / i));
  if (j.contains("people_forces")) {
    if (const Json* list = r.array(j, at, "people_forces", f.people.size()))
      for (std::size_t i = 0; i < list->size(); ++i)
        f.people_forces.push_back(person_forces_from(r, (*list)[i], at / "people_forces" / i));
  }
  if (const auto it = j.find("hand"); it != j.end()) f.hand = hand_from(r, *it, at / "hand");
  return f;
}

struct Header {
  Scenario scenario;
  Trajectory trajectory;  // frames empty
};

// The header's scenario, read and checked like a scenario file, its problems under /scenario.
void scenario_from(JsonReader& r, const Json& v, Scenario& scenario) {
  const Pointer at("/scenario");
  if (!scenario_detail::read_scenario_value(r, v, at, scenario)) return;
  std::set<std::string> unreadable;
  for (const std::string& u : r.unreadable())
    if (u.rfind("/scenario", 0) == 0) unreadable.insert(u.substr(9));
  for (FileIssue& issue : scenario_detail::check_scenario_except(scenario, r.file(), unreadable))
    r.error_at("/scenario" + issue.pointer, issue.message);
}

Header header_from(JsonReader& r, const Json& j) {
  const Pointer at;
  Header h;
  if (!j.is_object()) {
    r.error(at, "the header must be an object {\"format\": \"sfgm-trajectory\", ...}");
    return h;
  }
  const std::optional<std::string> format = r.string(j, at, "format");
  if (format && *format != kTrajectoryFormat)
    r.error(at / "format", "expected \"" + std::string(kTrajectoryFormat) + "\", got " + describe_json(j.at("format")));
  if (const Json* version = r.member(j, at, "version");
      version && !(version->is_number_unsigned() && version->get<std::uint64_t>() == kTrajectoryVersion))
    r.error(at / "version", "unsupported version " +
                                (version->is_primitive() ? version->dump() : describe_json(*version)) +
                                " (this build reads " + std::to_string(kTrajectoryVersion) + ")");
  if (!j.contains("format") || !j.contains("version")) r.error(at, "missing \"format\" or \"version\"");
  if (!r.ok()) return h;
  r.object(j, at, {"format", "version", "scenario_name", "scenario", "seed", "decision_period_s", "head_model"});
  h.trajectory.scenario_name = r.string(j, at, "scenario_name").value_or("");
  h.trajectory.seed = r.unsigned_integer(j, at, "seed").value_or(0);
  const std::optional<double> period = r.number(j, at, "decision_period_s");
  if (period && !(*period > 0.0)) r.error(at / "decision_period_s", "must be a positive finite number of seconds");
  h.trajectory.decision_period_s = period.value_or(0.1);
  if (const auto head = r.choice(j, at, "head_model", {"look_at_robot", "sinusoidal", "sigmoid_turn"}))
    h.trajectory.head_model = kHeadModels[*head];
  if (const Json* scenario = r.member(j, at, "scenario")) scenario_from(r, *scenario, h.scenario);
  return h;
}

void footer_into(JsonReader& r, const Json& j, Trajectory& t) {
  const Pointer at("/end");
  if (!r.object(j, Pointer(), {"end"})) return;
  const Json& end = j.at("end");
  if (!r.object(end, at, {"status", "end_time_s", "frames"})) return;
  if (const auto status = r.choice(end, at, "status", {"running", "success", "collision", "partner_lost", "timeout"}))
    t.status = kStatuses[*status];
  t.end_time_s = number_or_zero(r, end, at, "end_time_s");
  const auto frames = r.unsigned_integer(end, at, "frames");
  if (frames && *frames != t.frames.size())
    r.error(at / "frames", "the footer counts " + std::to_string(*frames) + " frames but the file holds " +
                               std::to_string(t.frames.size()));
}

[[noreturn]] void refuse_line(const std::string& file, std::size_t line, const std::string& message) {
  throw FileError({{file, "", line, 1, message}});
}

}  // namespace

Frame frame_from_json(const nlohmann::json& j, const std::string& source_name, int line) {
  JsonReader r(source_name, static_cast<std::size_t>(std::max(line, 1)));
  Frame f = read_frame(r, j);
  r.throw_if_any();
  return f;
}

namespace {

// A frame whose people or scan do not fit the header's scenario would be drawn and measured as
// another episode's: the scenario's own people come first, one per scenario person, and a
// recorded scan has one range per beam of the scenario's LRF.
void check_frame_fits(JsonReader& r, const Frame& f, const Scenario& scenario) {
  const std::size_t own = f.people.size() - f.track_ids.size();
  if (own != scenario.people.size())
    r.error(Pointer("/people"), "holds " + std::to_string(own) +
                                    " of the scenario's people, the header's scenario has " +
                                    std::to_string(scenario.people.size()));
  const std::size_t beams = static_cast<std::size_t>(lrf_model(scenario.lrf.preset).beam_count);
  if (!f.scan.ranges_m.empty() && f.scan.ranges_m.size() != beams)
    r.error(Pointer("/scan/ranges_m"), "holds " + std::to_string(f.scan.ranges_m.size()) + " ranges, the scenario's " +
                                           std::string(lrf_preset_name(scenario.lrf.preset)) + " has " +
                                           std::to_string(beams) + " beams");
}

// The lines after the header: frames, then the footer, then nothing. `next` gives each line
// and its number.
template <class NextLine>
RecordedEpisode parse_lines(const std::string& source_name, const NextLine& next) {
  std::string text;
  std::size_t line = 0;
  if (!next(text, line)) refuse_line(source_name, 1, "empty file, expected the header line");
  const auto parse_line = [&](JsonReader& r) {
    std::optional<Json> j = r.parse(text);
    if (!j) {
      std::vector<FileIssue> issues = r.take_issues();
      for (FileIssue& issue : issues) issue.message = "not valid JSON: " + issue.message;
      throw FileError(std::move(issues));
    }
    return std::move(*j);
  };
  JsonReader header_reader(source_name, 1);
  Header header = header_from(header_reader, parse_line(header_reader));
  header_reader.throw_if_any();
  RecordedEpisode episode{std::move(header.scenario), std::move(header.trajectory)};
  Trajectory& t = episode.trajectory;
  bool footer_seen = false;
  while (next(text, line)) {
    if (footer_seen) refuse_line(source_name, line, "content after the footer line {\"end\": ...}");
    if (text.empty()) refuse_line(source_name, line, "empty line, expected a frame or the footer");
    JsonReader r(source_name, line);
    const Json j = parse_line(r);
    if (j.is_object() && j.contains("end")) {
      footer_into(r, j, t);
      footer_seen = true;
    } else {
      t.frames.push_back(read_frame(r, j));
      if (r.ok()) check_frame_fits(r, t.frames.back(), episode.scenario);
    }
    r.throw_if_any();
  }
  if (!footer_seen) refuse_line(source_name, line + 1, "file ends before the footer line {\"end\": ...} (truncated?)");
  return episode;
}

}  // namespace

RecordedEpisode parse_trajectory(const std::string& jsonl, const std::string& source_name) {
  const std::string_view all(jsonl);
  std::size_t start = 0, count = 0;
  return parse_lines(source_name, [&](std::string& text, std::size_t& line) {
    if (start >= all.size()) return false;
    std::size_t end = all.find('\n', start);
    if (end == std::string_view::npos) end = all.size();
    std::string_view l = all.substr(start, end - start);
    if (!l.empty() && l.back() == '\r') l.remove_suffix(1);
    text.assign(l);
    start = end + 1;
    line = ++count;
    return true;
  });
}

RecordedEpisode read_trajectory(const std::filesystem::path& file) {
  TextLines lines(file.string(), kMaxRecordingBytes, kMaxRecordingLineBytes);
  return parse_lines(file.string(), [&lines](std::string& text, std::size_t& line) {
    const bool more = lines.next(text);
    line = more ? lines.line_number() : line;
    return more;
  });
}

}  // namespace sfgm
