// Writing the recording (trajectory_io.hpp): doubles round-trip bit for bit, non-finite
// values as the strings "inf", "-inf", "nan".
#include <algorithm>
#include <charconv>
#include <cmath>

#include "core/io/atomic_file.hpp"
#include "core/io/scenario_io.hpp"
#include "core/io/trajectory_fields.hpp"
#include "core/io/trajectory_io.hpp"

namespace sfgm {

using nlohmann::json;
using namespace trajectory_fields;

namespace {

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
  if (written.ec == std::errc() && parsed.ec == std::errc() && static_cast<float>(shortest) == r) {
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
  return {
      {"end", {{"status", status_name(t.status)}, {"end_time_s", number(t.end_time_s)}, {"frames", t.frames.size()}}}};
}

}  // namespace

nlohmann::json frame_to_json(const Frame& f) {
  json people = json::array();
  const std::size_t first_replayed = f.people.size() - std::min(f.people.size(), f.track_ids.size());
  for (std::size_t i = 0; i < f.people.size(); ++i) {
    people.push_back(agent_to_json(f.people[i]));
    if (i >= first_replayed) people.back()["track_id"] = f.track_ids[i - first_replayed];  // scenario format 3
  }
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
    collisions.push_back(
        {{"time_s", number(e.time_s)}, {"a", body_to_json(e.a)}, {"b", body_to_json(e.b)}, {"point", vec(e.point)}});
  }
  json out = {{"index", f.index},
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
  // Optional keys, only where there is something: recordings without them stay as they were.
  if (!f.people_forces.empty()) {
    json list = json::array();
    for (const PersonForces& p : f.people_forces) {
      json terms = json::object();
      for (const auto& field : kPersonForceFields) terms[field.name] = vec(p.*field.member);
      list.push_back(std::move(terms));
    }
    out["people_forces"] = std::move(list);
  }
  if (f.hand) {
    const Hand& h = *f.hand;
    out["hand"] = {{"agent", h.agent == Hand::Agent::partner ? "partner" : "person"},
                   {"person", h.person},
                   {"target_m", vec(h.target_m)},
                   {"time_constant_s", number(h.time_constant_s)},
                   {"max_speed_mps", number(h.max_speed_mps)}};
  }
  return out;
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

void write_trajectory(const Trajectory& t, const Scenario& scenario, const std::filesystem::path& file) {
  write_file_atomically(file, trajectory_to_jsonl(t, scenario));
}

}  // namespace sfgm
