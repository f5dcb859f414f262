#include "app/studio/core/agent_pin.hpp"

#include <cmath>
#include <limits>

#include "core/draw/scene_draw.hpp"

namespace sfgm::studio {

bool ViewportClick::frame(bool pressed, bool released, bool in_viewport, double moved_px) {
  if (pressed) armed_ = in_viewport;
  if (armed_ && moved_px > kClickSlopPx) armed_ = false;  // a drag, not a click
  if (!released || !armed_) return false;
  armed_ = false;
  return true;
}

std::optional<AgentPin> pick_pin_agent(const Frame& frame, const Vec2& at_m, double reach_m) {
  double best = std::numeric_limits<double>::infinity();
  std::optional<AgentPin> picked;
  auto consider = [&](const AgentState& a, AgentPin pin) {
    const double d = (a.position - at_m).norm();
    if (d > a.radius_m + reach_m || d >= best) return;
    best = d;
    picked = pin;
  };
  consider(frame.robot, {AgentPin::Kind::robot, 0});
  consider(frame.partner, {AgentPin::Kind::partner, 0});
  for (std::size_t i = 0; i < frame.people.size(); ++i)
    consider(frame.people[i], {AgentPin::Kind::person, static_cast<int>(i)});
  return picked;
}

namespace {

void robot_forces(const Frame& f, PinnedValues& v) {
  for (std::size_t i = 0; i < kForceTermCount; ++i)
    v.forces.push_back({force_term_name(force_term_at(i)), force_term_vector(f.forces, force_term_at(i)), "N"});
}

void person_forces(const Frame& f, std::size_t i, PinnedValues& v) {
  if (i >= f.people_forces.size()) {
    v.forces_note = "this recording holds no forces of the people";
    return;
  }
  const PersonForces& p = f.people_forces[i];
  Vec2 sum = Vec2::Zero();
  for (std::size_t t = 0; t < kPersonForceTermCount; ++t) {
    const auto term = static_cast<PersonForceTerm>(t);
    v.forces.push_back({person_force_name(term), person_force_vector(p, term), "m/s^2"});
    sum += v.forces.back().value;
  }
  v.forces.push_back({"sum", sum, "m/s^2"});
}

}  // namespace

PinnedValues pinned_values(const Frame& frame, const Scenario& scenario, const AgentPin& pin) {
  PinnedValues v;
  switch (pin.kind) {
    case AgentPin::Kind::robot:
      v.present = true;
      v.name = "robot";
      v.state = frame.robot;
      robot_forces(frame, v);
      break;
    case AgentPin::Kind::partner:
      v.present = true;
      v.name = "partner";
      v.state = frame.partner;
      v.forces_note = "the partner's own model forces are not recorded; rho, alpha, beta: see Forces below";
      break;
    case AgentPin::Kind::person: {
      const auto i = static_cast<std::size_t>(pin.person);
      v.name = i < scenario.people.size() && !scenario.people[i].name.empty() ? scenario.people[i].name
                                                                              : "person " + std::to_string(i + 1);
      if (pin.person < 0 || i >= frame.people.size()) break;
      v.present = true;
      v.state = frame.people[i];
      // The replayed people are the last track_ids.size() of `people` (core/sim/trajectory.hpp).
      const std::size_t first_replayed = frame.people.size() - frame.track_ids.size();
      if (i >= first_replayed) v.track_id = frame.track_ids[i - first_replayed];
      person_forces(frame, i, v);
      break;
    }
  }
  return v;
}

nlohmann::json pinned_json(const PinnedValues& v, const Frame& frame, const AgentPin& pin) {
  const char* kinds[] = {"robot", "partner", "person"};
  nlohmann::json out = {{"kind", kinds[static_cast<int>(pin.kind)]},
                        {"name", v.name},
                        {"present", v.present},
                        {"frame_index", frame.index}};
  if (!v.present) return out;
  const AgentState& a = v.state;
  out["position_m"] = {a.position.x(), a.position.y()};
  out["velocity_mps"] = {a.velocity.x(), a.velocity.y()};
  out["speed_mps"] = a.velocity.norm();
  out["heading_deg"] = a.heading_rad * 180.0 / kPi;
  out["track_id"] = v.track_id ? nlohmann::json(*v.track_id) : nlohmann::json(nullptr);
  nlohmann::json forces = nlohmann::json::object();
  for (const PinnedForce& f : v.forces) forces[f.name] = {f.value.x(), f.value.y()};
  out["forces"] = forces;
  return out;
}

}  // namespace sfgm::studio
