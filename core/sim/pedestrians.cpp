#include "core/sim/pedestrians.hpp"

#include <algorithm>
#include <cmath>
#include <variant>

#include "core/sim/obstacle_geometry.hpp"
#include "core/sim/world.hpp"

namespace sfgm {

Crowd::Crowd(const Scenario& scenario, PedestrianModel model)
    : people_(scenario.people),
      walls_(wall_geometry(scenario)),
      area_(scenario.bounds),
      now_{},
      model_(model),
      states_(scenario.people.size()) {
  for (std::size_t i = 0; i < people_.size(); ++i) {
    const PersonSpec& spec = people_[i];
    PersonState& s = states_[i];
    // v0 is his speed, less near a route's end, or a share of it while he gives way.
    speed_bound_mps_.push_back(spec.speed_mps * std::max(1.0, model_.yield_speed_share));
    s.goal = spec.start;
    if (spec.kind == PersonKind::route) {
      if (spec.waypoints.empty()) {
        s.route_finished = true;
      } else {
        s.goal = spec.waypoints.front();
      }
    }
  }
}

Vec2 Crowd::current_goal(int person) const { return states_.at(static_cast<std::size_t>(person)).goal; }

int Crowd::waypoint_index(int person) const { return states_.at(static_cast<std::size_t>(person)).next_waypoint; }

Vec2 Crowd::draw_free_goal(const World& world, const PersonSpec& spec, const Vec2& position, Mt19937_64& rng) const {
  const Bounds& b = spec.region ? *spec.region : world.scenario().bounds;
  const double margin = model_.free_goal_margin_m + spec.radius_m;
  auto axis = [&](double lo, double hi) {
    lo += margin;
    hi -= margin;
    if (hi <= lo) return 0.5 * (lo + hi);
    return std::uniform_real_distribution<double>(lo, hi)(rng);
  };
  const double clearance = spec.radius_m + model_.free_goal_clearance_m;
  Vec2 fallback = position;
  bool have_fallback = false;
  for (int attempt = 0; attempt < 200; ++attempt) {
    const double x = axis(b.min.x(), b.max.x());
    const double y = axis(b.min.y(), b.max.y());
    const Vec2 candidate(x, y);
    if (world.point_in_obstacle(candidate, clearance)) continue;
    if ((candidate - position).norm() >= model_.free_goal_min_distance_m) return candidate;
    if (!have_fallback) {
      fallback = candidate;
      have_fallback = true;
    }
  }
  return fallback;
}

void Crowd::set_free_goal(int index, const World& world, const Vec2& position, Mt19937_64& rng) {
  const PersonSpec& spec = people_[static_cast<std::size_t>(index)];
  PersonState& s = states_[static_cast<std::size_t>(index)];
  s.goal = draw_free_goal(world, spec, position, rng);
  s.time_towards_goal_s = 0.0;
  s.slow_time_s = 0.0;
  const double speed = std::max(spec.speed_mps, 0.05);
  s.goal_timeout_s = 2.0 * (s.goal - position).norm() / speed + model_.free_goal_slack_s;
}

void Crowd::advance_goal(int index, const World& world, const Vec2& position, double dt_s, Mt19937_64& rng) {
  const PersonSpec& spec = people_[static_cast<std::size_t>(index)];
  PersonState& s = states_[static_cast<std::size_t>(index)];
  switch (spec.kind) {
    case PersonKind::static_person:
      break;
    case PersonKind::route: {
      if (s.route_finished) break;
      const int count = static_cast<int>(spec.waypoints.size());
      if ((position - spec.waypoints[static_cast<std::size_t>(s.next_waypoint)]).norm() < model_.waypoint_tolerance_m) {
        ++s.next_waypoint;
        if (s.next_waypoint >= count) {
          if (std::isinf(s.route_end_s)) s.route_end_s = world.time_s();
          if (spec.loop) {
            s.next_waypoint = 0;
          } else if (spec.leave_at_end) {
            s.next_waypoint = count - 1;
            s.route_finished = true;
            s.left = true;  // the episode takes the body out of the world
            break;
          } else {
            s.next_waypoint = count;
            s.route_finished = true;
            break;  // the goal stays on the last waypoint
          }
        }
        s.goal = spec.waypoints[static_cast<std::size_t>(s.next_waypoint)];
      }
      break;
    }
    case PersonKind::free: {
      s.time_towards_goal_s += dt_s;
      const double speed = world.person(index).velocity.norm();
      s.slow_time_s = speed < 0.2 * spec.speed_mps ? s.slow_time_s + dt_s : 0.0;
      const bool reached = (position - s.goal).norm() < model_.waypoint_tolerance_m;
      if (reached || s.time_towards_goal_s > s.goal_timeout_s || s.slow_time_s > model_.stuck_time_s)
        set_free_goal(index, world, position, rng);
      break;
    }
  }
}

bool Crowd::walking_to_goal(int index) const {
  const PersonSpec& spec = people_[static_cast<std::size_t>(index)];
  const PersonState& s = states_[static_cast<std::size_t>(index)];
  if (s.left || spec.speed_mps <= 0.0) return false;
  return spec.kind == PersonKind::free || (spec.kind == PersonKind::route && !s.route_finished);
}

void Crowd::fill_intents(const World& world, std::vector<Intent>& all) const {
  all.clear();
  // The robot and its partner have the right of way over the people (a guided pair, as
  // people already give the robot a wider berth); among people the lower index has it.
  const AgentState& robot = world.robot();
  all.push_back({now_.robot, Vec2(std::cos(robot.heading_rad), std::sin(robot.heading_rad)), 0, true, true});
  // A partner without right of way (format 3) ranks after every person: nobody yields to him.
  const int partner_rank = world.scenario().partner.behaviour.right_of_way ? 1 : 2 + static_cast<int>(people_.size());
  all.push_back({now_.partner, unit_or_zero(now_.robot.position - now_.partner.position), partner_rank, true, true});
  // Everyone, at 2 + his index; one who has left is kept out of every face-off.
  for (std::size_t j = 0; j < people_.size(); ++j) {
    const bool going = walking_to_goal(static_cast<int>(j)) && world.time_s() >= people_[j].start_delay_s;
    const Vec2 way = going ? unit_or_zero(states_[j].goal - now_.people[j].position) : Vec2(0.0, 0.0);
    all.push_back({now_.people[j], way, 2 + static_cast<int>(j), false, !states_[j].left});
  }
}

namespace {
// Is `other` ahead of `self` on his walking line `way`, within the face-off range?
bool faces(const SocialAgent& self, const Vec2& way, const SocialAgent& other, const PedestrianModel& m) {
  const Vec2 offset = other.position - self.position;
  const double along = offset.dot(way);
  if (along <= 0.0) return false;
  const double r_ij = self.radius_m + other.radius_m;
  const double lateral = std::abs(way.x() * offset.y() - way.y() * offset.x());
  return lateral < r_ij + m.face_off_lane_margin_m && offset.norm() - r_ij < m.face_off_range_m;
}
}  // namespace

void Crowd::resolve_face_offs(const World& world, double dt_s) {
  // Who faces whom is needed only by someone stalled or standing at his route's end: filled
  // (in place) at the first need, which comes before any goal below changes.
  bool filled = false;
  // The first of the robot, the partner and person i's neighbours, in that order, for whom
  // `test` holds (or null): people out of his reach cannot face him (crowd_neighbours.hpp).
  auto first_near = [&](std::size_t i, auto&& test) -> const Intent* {
    if (!filled) fill_intents(world, intents_);
    filled = true;
    // Replayed people (after the crowd's own in the world) are in the lists but have no intent:
    // they never take part in a face-off.
    auto passes = [&](std::size_t k) { return k < intents_.size() && intents_[k].present && test(intents_[k]); };
    for (std::size_t k = 0; k < 2; ++k)
      if (passes(k)) return &intents_[k];
    for (const CrowdNeighbours::Lower& low : now_.near.lower(i))
      if (passes(2 + static_cast<std::size_t>(low.index))) return &intents_[2 + static_cast<std::size_t>(low.index)];
    for (int j : now_.near.upper(i))
      if (passes(2 + static_cast<std::size_t>(j))) return &intents_[2 + static_cast<std::size_t>(j)];
    return nullptr;
  };
  for (std::size_t i = 0; i < people_.size(); ++i) {
    const PersonSpec& spec = people_[i];
    PersonState& s = states_[i];
    // gives_way false (format 3): neither rule below is his.
    if (spec.kind == PersonKind::static_person || s.left || world.time_s() < spec.start_delay_s || !spec.gives_way)
      continue;
    const SocialAgent& self = now_.people[i];
    // An impassive walker (format 3) sees neither the robot nor the partner.
    auto ignored = [&spec](const Intent& other) { return other.guided && !spec.reacts_to_robot; };
    const int rank = 2 + static_cast<int>(i);
    if (s.yield_left_s > 0.0) {
      s.yield_left_s = std::max(0.0, s.yield_left_s - dt_s);
      continue;
    }
    if (walking_to_goal(static_cast<int>(i))) {
      // Held on his way by someone coming the other way with the right of way: he gives way.
      // (His way, a root and a division, is only needed once he has stalled long enough.)
      s.stalled_s = self.velocity.norm() < 0.2 * spec.speed_mps ? s.stalled_s + dt_s : 0.0;
      if (s.stalled_s < model_.face_off_time_s) continue;
      const Vec2 way = unit_or_zero(s.goal - self.position);
      if (way.squaredNorm() < 1e-12) continue;
      const Intent* oncoming = first_near(i, [&](const Intent& other) {
        return other.rank < rank && !(other.direction.dot(way) >= model_.face_off_opposed_cos) && !ignored(other) &&
               faces(self, way, other.agent, model_);
      });
      if (oncoming) {
        const Vec2 right(way.y(), -way.x());
        s.yield_direction = unit_or_zero(right - way);  // back off, and to his right
        s.yield_left_s = model_.yield_time_s;
        s.stalled_s = 0.0;
        if (oncoming->guided) ++give_ways_to_guide_;  // the robot or the partner
      }
      continue;
    }
    if (spec.kind != PersonKind::route || !s.route_finished) continue;
    // Standing at the end of his route in the way of someone slowed in front of him: after a
    // moment he steps aside, to that one's left (it keeps right), or right if a wall is there.
    const Intent* held = first_near(i, [&](const Intent& other) {
      return other.rank != rank && !(other.direction.squaredNorm() < 1e-12) && !ignored(other) &&
             !(other.agent.velocity.norm() >= 0.2) && faces(other.agent, other.direction, self, model_);
    });
    s.blocking_s = held ? s.blocking_s + dt_s : 0.0;
    if (!held || s.blocking_s < model_.face_off_time_s) continue;
    const Vec2 left(-held->direction.y(), held->direction.x());
    const Vec2 to_left = self.position + model_.step_aside_m * left;
    const Vec2 to_right = self.position - model_.step_aside_m * left;
    const bool left_blocked = world.point_in_obstacle(to_left, spec.radius_m);
    // Both sides walled (a narrow corridor): he goes left as far as the wall lets him.
    s.goal = left_blocked && !world.point_in_obstacle(to_right, spec.radius_m) ? to_right : to_left;
    s.blocking_s = 0.0;
    if (held->guided) ++give_ways_to_guide_;
  }
}

void Crowd::begin_decision(const World& world, double period_s, Mt19937_64& rng) {
  const int count = static_cast<int>(people_.size());
  if (!initialised_) {
    for (int i = 0; i < count; ++i)
      if (people_[static_cast<std::size_t>(i)].kind == PersonKind::free)
        set_free_goal(i, world, world.person(i).position, rng);
    initialised_ = true;
  }
  // Goals first (each reads only its own person), in index order so the draws are fixed.
  for (int i = 0; i < count; ++i) advance_goal(i, world, world.person(i).position, period_s, rng);

  // Then every pair part from one snapshot of the old state.
  take_snapshot(world, now_);  // refilled in place: no allocation per step
  pairs_.resize(now_.near.pair_count());
  resolve_face_offs(world, period_s);
  pair_parts_.assign(people_.size(), PairPart{});
  for (std::size_t i = 0; i < people_.size(); ++i)
    if (now_.moving[i]) pair_parts_[i] = pair_part(i, now_, pairs_);
}

}  // namespace sfgm
