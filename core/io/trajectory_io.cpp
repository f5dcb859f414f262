#include "core/io/trajectory_io.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <limits>
#include <set>
#include <string_view>
#include <utility>
#include <vector>

#include "core/io/atomic_file.hpp"
#include "core/io/scenario_io.hpp"

namespace sfgm {

using nlohmann::json;

TrajectoryFileError::TrajectoryFileError(std::string file, int line, std::string message)
    : std::runtime_error(file + ": line " + std::to_string(line) + ": " + message),
      file_(std::move(file)),
      line_(line),
      message_(std::move(message)) {}

namespace {

// ---- field tables: one list per struct drives both writing and reading ----

template <class T>
struct DoubleField {
  const char* name;
  double T::*member;
};
template <class T>
struct VecField {
  const char* name;
  Vec2 T::*member;
};
template <class T>
struct BoolField {
  const char* name;
  bool T::*member;
};

const std::array<VecField<ForceBreakdown>, 15> kForceVectors = {{
    {"F_g", &ForceBreakdown::F_g},
    {"F_kappa", &ForceBreakdown::F_kappa},
    {"F_h", &ForceBreakdown::F_h},
    {"F_nav", &ForceBreakdown::F_nav},
    {"F_rho", &ForceBreakdown::F_rho},
    {"F_alpha", &ForceBreakdown::F_alpha},
    {"F_beta", &ForceBreakdown::F_beta},
    {"F_coord", &ForceBreakdown::F_coord},
    {"F_guide", &ForceBreakdown::F_guide},
    {"f_soc_kappa", &ForceBreakdown::f_soc_kappa},
    {"f_phy_kappa", &ForceBreakdown::f_phy_kappa},
    {"f_soc_h", &ForceBreakdown::f_soc_h},
    {"f_phy_h", &ForceBreakdown::f_phy_h},
    {"f_soc_rho", &ForceBreakdown::f_soc_rho},
    {"f_phy_rho", &ForceBreakdown::f_phy_rho},
}};
const std::array<DoubleField<ForceBreakdown>, 12> kForceScalars = {{
    {"d_R_kappa", &ForceBreakdown::d_R_kappa},
    {"r_R_kappa", &ForceBreakdown::r_R_kappa},
    {"phi_kappa_rad", &ForceBreakdown::phi_kappa_rad},
    {"omega_kappa", &ForceBreakdown::omega_kappa},
    {"d_R_h", &ForceBreakdown::d_R_h},
    {"r_R_h", &ForceBreakdown::r_R_h},
    {"phi_h_rad", &ForceBreakdown::phi_h_rad},
    {"omega_h", &ForceBreakdown::omega_h},
    {"d_R_rho", &ForceBreakdown::d_R_rho},
    {"phi_rho_rad", &ForceBreakdown::phi_rho_rad},
    {"alpha_rad", &ForceBreakdown::alpha_rad},
    {"beta_rad", &ForceBreakdown::beta_rad},
}};
const std::array<BoolField<ForceBreakdown>, 3> kForceFlags = {{
    {"kappa_active", &ForceBreakdown::kappa_active},
    {"h_active", &ForceBreakdown::h_active},
    {"partner_present", &ForceBreakdown::partner_present},
}};
const std::array<DoubleField<PartnerFeatures>, 7> kPartnerFeatureFields = {{
    {"rho_m", &PartnerFeatures::rho_m},
    {"alpha_rad", &PartnerFeatures::alpha_rad},
    {"beta_rad", &PartnerFeatures::beta_rad},
    {"phi_rad", &PartnerFeatures::phi_rad},
    {"movement_direction_rad", &PartnerFeatures::movement_direction_rad},
    {"head_direction_rad", &PartnerFeatures::head_direction_rad},
    {"speed_mps", &PartnerFeatures::speed_mps},
}};
const std::array<DoubleField<RewardTerms>, 7> kRewardFields = {{
    {"r_theta", &RewardTerms::r_theta},
    {"r_kappa", &RewardTerms::r_kappa},
    {"r_h", &RewardTerms::r_h},
    {"r_partner", &RewardTerms::r_partner},
    {"r_success", &RewardTerms::r_success},
    {"r_turn", &RewardTerms::r_turn},
    {"r_lag", &RewardTerms::r_lag},
}};

constexpr std::array<EpisodeStatus, 5> kStatuses = {
    EpisodeStatus::running, EpisodeStatus::success, EpisodeStatus::collision,
    EpisodeStatus::partner_lost, EpisodeStatus::timeout};

const char* head_model_label(HeadModel m) {
  switch (m) {
    case HeadModel::look_at_robot: return "look_at_robot";
    case HeadModel::sinusoidal: return "sinusoidal";
    case HeadModel::sigmoid_turn: return "sigmoid_turn";
  }
  return "look_at_robot";
}
constexpr std::array<HeadModel, 3> kHeadModels = {HeadModel::look_at_robot, HeadModel::sinusoidal,
                                                  HeadModel::sigmoid_turn};

const char* body_kind_label(BodyKind k) {
  switch (k) {
    case BodyKind::robot: return "robot";
    case BodyKind::partner: return "partner";
    case BodyKind::person: return "person";
    case BodyKind::obstacle: return "obstacle";
  }
  return "obstacle";
}
constexpr std::array<BodyKind, 4> kBodyKinds = {BodyKind::robot, BodyKind::partner,
                                                BodyKind::person, BodyKind::obstacle};

// ---- writing ----

// JSON has no infinities or NaN: those are written as the strings "inf", "-inf", "nan".
json number(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  return v;
}

json vec(const Vec2& v) { return json::array({number(v.x()), number(v.y())}); }

// A float range as the double nearest to its shortest decimal form, so the file holds
// "1.2345" rather than "1.2345000505447388". Reading casts back to float; where that cast
// would not give the same float, the float's exact double value is written instead.
json range_number(float r) {
  if (!std::isfinite(r)) return number(static_cast<double>(r));
  char buffer[32];
  const auto written = std::to_chars(buffer, buffer + sizeof buffer, r);
  double shortest = 0.0;
  const auto parsed = std::from_chars(buffer, written.ptr, shortest);
  if (written.ec == std::errc() && parsed.ec == std::errc() &&
      static_cast<float>(shortest) == r) {
    return shortest;
  }
  return static_cast<double>(r);
}

json agent_to_json(const AgentState& a) {
  return {{"position", vec(a.position)},
          {"velocity", vec(a.velocity)},
          {"heading_rad", number(a.heading_rad)},
          {"radius_m", number(a.radius_m)}};
}

json body_to_json(const BodyRef& b) { return {{"kind", body_kind_label(b.kind)}, {"index", b.index}}; }

json forces_to_json(const ForceBreakdown& f) {
  json j = json::object();
  for (const auto& field : kForceVectors) j[field.name] = vec(f.*field.member);
  for (const auto& field : kForceScalars) j[field.name] = number(f.*field.member);
  for (const auto& field : kForceFlags) j[field.name] = f.*field.member;
  return j;
}

json scan_to_json(const LrfScan& s) {
  json ranges = json::array();
  for (float r : s.ranges_m) ranges.push_back(range_number(r));
  std::string kinds;
  kinds.reserve(s.hit_kinds.size());
  for (HitKind k : s.hit_kinds) kinds.push_back(static_cast<char>('0' + static_cast<int>(k)));
  return {{"sensor", {{"position", vec(s.sensor.position)}, {"heading_rad", number(s.sensor.heading_rad)}}},
          {"max_range_m", number(s.max_range_m)},
          {"field_of_view_rad", number(s.field_of_view_rad)},
          {"ranges_m", std::move(ranges)},
          {"hit_kinds", std::move(kinds)}};
}

json header_to_json(const Trajectory& t, const Scenario& scenario) {
  return {{"format", kTrajectoryFormat},
          {"version", kTrajectoryVersion},
          {"scenario_name", t.scenario_name},
          {"scenario", scenario_to_json(scenario)},
          {"seed", t.seed},
          {"decision_period_s", number(t.decision_period_s)},
          {"head_model", head_model_label(t.head_model)}};
}

json footer_to_json(const Trajectory& t) {
  return {{"end",
           {{"status", status_name(t.status)},
            {"end_time_s", number(t.end_time_s)},
            {"frames", t.frames.size()}}}};
}

// ---- reading ----

// Where a value sits: file, line, and the JSON pointer inside that line's object.
class Reader {
 public:
  Reader(const json& j, std::string pointer, const std::string& file, int line)
      : j_(j), pointer_(std::move(pointer)), file_(file), line_(line) {}

  [[noreturn]] void fail(const std::string& what) const {
    throw TrajectoryFileError(file_, line_, (pointer_.empty() ? "/" : pointer_) + ": " + what);
  }

  Reader child(const std::string& key) const { return {field(key), pointer_ + "/" + key, file_, line_}; }
  Reader element(std::size_t i) const {
    return {j_.at(i), pointer_ + "/" + std::to_string(i), file_, line_};
  }
  const json& value() const { return j_; }

  // Object access: a key must exist; finish() then refuses keys nobody asked for.
  const json& field(const std::string& key) const {
    if (!j_.is_object()) fail("expected an object");
    const auto it = j_.find(key);
    if (it == j_.end()) fail("missing field \"" + key + "\"");
    used_.insert(key);
    return *it;
  }
  void finish() const {
    for (const auto& item : j_.items()) {
      if (used_.count(item.key()) == 0) fail("unknown field \"" + item.key() + "\"");
    }
  }

  double as_double() const {
    if (j_.is_number()) return j_.get<double>();
    if (j_.is_string()) {
      const auto& s = j_.get_ref<const std::string&>();
      if (s == "inf") return std::numeric_limits<double>::infinity();
      if (s == "-inf") return -std::numeric_limits<double>::infinity();
      if (s == "nan") return std::numeric_limits<double>::quiet_NaN();
    }
    fail("expected a number (or \"inf\", \"-inf\", \"nan\"), got " + j_.dump());
  }
  template <class Int>
  Int as_integer() const {
    if (!j_.is_number_integer()) fail("expected an integer, got " + j_.dump());
    if (j_.is_number_unsigned()) {
      const auto v = j_.get<std::uint64_t>();
      if (v > static_cast<std::uint64_t>(std::numeric_limits<Int>::max())) fail("integer out of range");
      return static_cast<Int>(v);
    }
    const auto v = j_.get<std::int64_t>();
    if (v < static_cast<std::int64_t>(std::numeric_limits<Int>::min()) ||
        (v > 0 && static_cast<std::uint64_t>(v) > static_cast<std::uint64_t>(std::numeric_limits<Int>::max()))) {
      fail("integer out of range");
    }
    return static_cast<Int>(v);
  }
  bool as_bool() const {
    if (!j_.is_boolean()) fail("expected true or false, got " + j_.dump());
    return j_.get<bool>();
  }
  const std::string& as_string() const {
    if (!j_.is_string()) fail("expected a string, got " + j_.dump());
    return j_.get_ref<const std::string&>();
  }
  std::size_t array_size() const {
    if (!j_.is_array()) fail("expected an array");
    return j_.size();
  }
  Vec2 as_vec() const {
    if (array_size() != 2) fail("expected [x, y]");
    return {element(0).as_double(), element(1).as_double()};
  }

  double number_field(const std::string& key) const { return child(key).as_double(); }
  Vec2 vec_field(const std::string& key) const { return child(key).as_vec(); }

 private:
  const json& j_;
  std::string pointer_;
  const std::string& file_;
  int line_;
  mutable std::set<std::string> used_;
};

AgentState agent_from(const Reader& r) {
  AgentState a;
  a.position = r.vec_field("position");
  a.velocity = r.vec_field("velocity");
  a.heading_rad = r.number_field("heading_rad");
  a.radius_m = r.number_field("radius_m");
  r.finish();
  return a;
}

template <class T, std::size_t N>
void read_doubles(const Reader& r, const std::array<DoubleField<T>, N>& fields, T& out) {
  for (const auto& field : fields) out.*field.member = r.number_field(field.name);
}

ForceBreakdown forces_from(const Reader& r) {
  ForceBreakdown f;
  for (const auto& field : kForceVectors) f.*field.member = r.vec_field(field.name);
  read_doubles(r, kForceScalars, f);
  for (const auto& field : kForceFlags) f.*field.member = r.child(field.name).as_bool();
  r.finish();
  return f;
}

SfgmParameters parameters_from(const Reader& r) {
  SfgmParameters p;
  for (std::size_t i = 0; i < kParameterCount; ++i) {
    const Parameter which = parameter_at(i);
    p.set(which, r.number_field(std::string(parameter_name(which))));
  }
  r.finish();
  return p;
}

ParameterLevels levels_from(const Reader& r) {
  if (r.array_size() != kParameterCount) {
    r.fail("expected an array of " + std::to_string(kParameterCount) + " integers");
  }
  ParameterLevels levels{};
  for (std::size_t i = 0; i < kParameterCount; ++i) levels[i] = r.element(i).as_integer<int>();
  return levels;
}

BodyRef body_from(const Reader& r) {
  BodyRef b;
  const std::string& kind = r.child("kind").as_string();
  bool known = false;
  for (BodyKind k : kBodyKinds) {
    if (kind == body_kind_label(k)) {
      b.kind = k;
      known = true;
    }
  }
  if (!known) r.child("kind").fail("unknown body kind \"" + kind + "\" (robot, partner, person, obstacle)");
  b.index = r.child("index").as_integer<int>();
  r.finish();
  return b;
}

LrfScan scan_from(const Reader& r) {
  LrfScan s;
  const Reader sensor = r.child("sensor");
  s.sensor.position = sensor.vec_field("position");
  s.sensor.heading_rad = sensor.number_field("heading_rad");
  sensor.finish();
  s.max_range_m = r.number_field("max_range_m");
  s.field_of_view_rad = r.number_field("field_of_view_rad");
  const Reader ranges = r.child("ranges_m");
  const std::size_t n = ranges.array_size();
  s.ranges_m.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    s.ranges_m.push_back(static_cast<float>(ranges.element(i).as_double()));
  }
  const Reader kinds = r.child("hit_kinds");
  const std::string& codes = kinds.as_string();
  if (codes.size() != n) {
    kinds.fail("has " + std::to_string(codes.size()) + " hit kinds for " + std::to_string(n) +
               " ranges");
  }
  s.hit_kinds.reserve(n);
  for (std::size_t i = 0; i < codes.size(); ++i) {
    if (codes[i] < '0' || codes[i] > '3') {
      kinds.fail(std::string("character ") + std::to_string(i) + " is '" + codes[i] +
                 "', expected 0 (none), 1 (obstacle), 2 (person) or 3 (partner)");
    }
    s.hit_kinds.push_back(static_cast<HitKind>(codes[i] - '0'));
  }
  r.finish();
  return s;
}

CollisionEvent collision_from(const Reader& r) {
  CollisionEvent e;
  e.time_s = r.number_field("time_s");
  e.a = body_from(r.child("a"));
  e.b = body_from(r.child("b"));
  e.point = r.vec_field("point");
  r.finish();
  return e;
}

struct Header {
  Scenario scenario;
  Trajectory trajectory;  // frames empty
};

Header header_from(const json& j, const std::string& file) {
  const Reader r(j, "", file, 1);
  if (!j.is_object()) r.fail("the header must be an object {\"format\": \"sfgm-trajectory\", ...}");
  const std::string& format = r.child("format").as_string();
  if (format != kTrajectoryFormat) {
    r.child("format").fail("expected \"" + std::string(kTrajectoryFormat) + "\", got \"" + format + "\"");
  }
  const int version = r.child("version").as_integer<int>();
  if (version != kTrajectoryVersion) {
    r.child("version").fail("unsupported version " + std::to_string(version) + " (this build reads " +
                            std::to_string(kTrajectoryVersion) + ")");
  }
  Header h;
  h.trajectory.scenario_name = r.child("scenario_name").as_string();
  h.trajectory.seed = r.child("seed").as_integer<std::uint64_t>();
  h.trajectory.decision_period_s = r.number_field("decision_period_s");
  if (!(h.trajectory.decision_period_s > 0.0) || !std::isfinite(h.trajectory.decision_period_s)) {
    r.child("decision_period_s").fail("must be a positive finite number of seconds");
  }
  const std::string& head = r.child("head_model").as_string();
  bool known = false;
  for (HeadModel m : kHeadModels) {
    if (head == head_model_label(m)) {
      h.trajectory.head_model = m;
      known = true;
    }
  }
  if (!known) {
    r.child("head_model").fail("unknown head model \"" + head +
                               "\" (look_at_robot, sinusoidal, sigmoid_turn)");
  }
  const json& scenario = r.field("scenario");
  try {
    h.scenario = parse_scenario(scenario.dump(), file + " (header scenario)");
  } catch (const ScenarioError& e) {
    std::string issues;
    for (const auto& issue : e.issues()) {
      issues += (issues.empty() ? "" : "; ") + issue.location + ": " + issue.message;
    }
    r.child("scenario").fail("invalid scenario: " + issues);
  }
  r.finish();
  return h;
}

void footer_into(const json& j, const std::string& file, int line, Trajectory& t) {
  const Reader outer(j, "", file, line);
  const Reader r = outer.child("end");
  outer.finish();
  const std::string& status = r.child("status").as_string();
  bool known = false;
  for (EpisodeStatus s : kStatuses) {
    if (status == status_name(s)) {
      t.status = s;
      known = true;
    }
  }
  if (!known) r.child("status").fail("unknown status \"" + status + "\"");
  t.end_time_s = r.number_field("end_time_s");
  const auto frames = r.child("frames").as_integer<std::uint64_t>();
  if (frames != t.frames.size()) {
    r.child("frames").fail("the footer counts " + std::to_string(frames) + " frames but the file holds " +
                           std::to_string(t.frames.size()));
  }
  r.finish();
}

json parse_line(const std::string& text, const std::string& file, int line) {
  try {
    return json::parse(text);
  } catch (const json::parse_error& e) {
    // nlohmann says "... parse error at line 1, column 57: what"; keep the column and what.
    std::string what = e.what();
    const auto column = what.find("column ");
    if (column != std::string::npos) what = what.substr(column);
    throw TrajectoryFileError(file, line, "not valid JSON: " + what);
  }
}

}  // namespace

nlohmann::json frame_to_json(const Frame& f) {
  json people = json::array();
  for (const AgentState& p : f.people) people.push_back(agent_to_json(p));
  json features = json::object();
  for (const auto& field : kPartnerFeatureFields) features[field.name] = number(f.partner_features.*field.member);
  json parameters = json::object();
  for (std::size_t i = 0; i < kParameterCount; ++i) {
    const Parameter which = parameter_at(i);
    parameters[std::string(parameter_name(which))] = number(f.parameters.get(which));
  }
  json reward = json::object();
  for (const auto& field : kRewardFields) reward[field.name] = number(f.reward.*field.member);
  json collisions = json::array();
  for (const CollisionEvent& e : f.collisions) {
    collisions.push_back({{"time_s", number(e.time_s)},
                          {"a", body_to_json(e.a)},
                          {"b", body_to_json(e.b)},
                          {"point", vec(e.point)}});
  }
  return {{"index", f.index},
          {"time_s", number(f.time_s)},
          {"robot", agent_to_json(f.robot)},
          {"robot_forward_mps", number(f.robot_forward_mps)},
          {"robot_turn_rps", number(f.robot_turn_rps)},
          {"partner", agent_to_json(f.partner)},
          {"partner_features", std::move(features)},
          {"people", std::move(people)},
          {"forces", forces_to_json(f.forces)},
          {"desired_velocity", vec(f.desired_velocity)},
          {"local_goal", vec(f.local_goal)},
          {"parameters", std::move(parameters)},
          {"levels", f.levels},
          {"state_index", f.state_index},
          {"reward", std::move(reward)},
          {"scan", scan_to_json(f.scan)},
          {"collisions", std::move(collisions)}};
}

Frame frame_from_json(const nlohmann::json& j, const std::string& source_name, int line) {
  const Reader r(j, "", source_name, line);
  Frame f;
  f.index = r.child("index").as_integer<int>();
  f.time_s = r.number_field("time_s");
  f.robot = agent_from(r.child("robot"));
  f.robot_forward_mps = r.number_field("robot_forward_mps");
  f.robot_turn_rps = r.number_field("robot_turn_rps");
  f.partner = agent_from(r.child("partner"));
  const Reader features = r.child("partner_features");
  read_doubles(features, kPartnerFeatureFields, f.partner_features);
  features.finish();
  const Reader people = r.child("people");
  for (std::size_t i = 0, n = people.array_size(); i < n; ++i) f.people.push_back(agent_from(people.element(i)));
  f.forces = forces_from(r.child("forces"));
  f.desired_velocity = r.vec_field("desired_velocity");
  f.local_goal = r.vec_field("local_goal");
  f.parameters = parameters_from(r.child("parameters"));
  f.levels = levels_from(r.child("levels"));
  f.state_index = r.child("state_index").as_integer<std::uint32_t>();
  const Reader reward = r.child("reward");
  read_doubles(reward, kRewardFields, f.reward);
  reward.finish();
  f.scan = scan_from(r.child("scan"));
  const Reader collisions = r.child("collisions");
  for (std::size_t i = 0, n = collisions.array_size(); i < n; ++i) {
    f.collisions.push_back(collision_from(collisions.element(i)));
  }
  r.finish();
  return f;
}

std::string trajectory_to_jsonl(const Trajectory& t, const Scenario& scenario) {
  std::string out = header_to_json(t, scenario).dump();
  out += '\n';
  for (const Frame& f : t.frames) {
    out += frame_to_json(f).dump();
    out += '\n';
  }
  out += footer_to_json(t).dump();
  out += '\n';
  return out;
}

RecordedEpisode parse_trajectory(const std::string& jsonl, const std::string& source_name) {
  std::vector<std::string_view> lines;
  const std::string_view text(jsonl);
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    std::string_view l = text.substr(start, end - start);
    if (!l.empty() && l.back() == '\r') l.remove_suffix(1);
    lines.push_back(l);
    start = end + 1;
  }
  if (lines.empty()) throw TrajectoryFileError(source_name, 1, "empty file, expected the header line");

  Header header = header_from(parse_line(std::string(lines[0]), source_name, 1), source_name);
  RecordedEpisode episode{std::move(header.scenario), std::move(header.trajectory)};
  Trajectory& t = episode.trajectory;
  bool footer_seen = false;
  for (std::size_t i = 1; i < lines.size(); ++i) {
    const int line = static_cast<int>(i) + 1;
    if (footer_seen) {
      throw TrajectoryFileError(source_name, line, "content after the footer line {\"end\": ...}");
    }
    if (lines[i].empty()) throw TrajectoryFileError(source_name, line, "empty line, expected a frame or the footer");
    const json j = parse_line(std::string(lines[i]), source_name, line);
    if (j.is_object() && j.contains("end")) {
      footer_into(j, source_name, line, t);
      footer_seen = true;
    } else {
      t.frames.push_back(frame_from_json(j, source_name, line));
    }
  }
  if (!footer_seen) {
    throw TrajectoryFileError(source_name, static_cast<int>(lines.size()) + 1,
                              "file ends before the footer line {\"end\": ...} (truncated?)");
  }
  return episode;
}

void write_trajectory(const Trajectory& t, const Scenario& scenario, const std::filesystem::path& file) {
  write_file_atomically(file, trajectory_to_jsonl(t, scenario));
}

RecordedEpisode read_trajectory(const std::filesystem::path& file) {
  return parse_trajectory(read_file(file), file.string());
}

}  // namespace sfgm
