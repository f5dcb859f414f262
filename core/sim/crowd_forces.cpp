// The crowd's social force sum (pedestrians.hpp): the pair terms among people once per
// decision from one snapshot of everyone, each pair computed once for both, and each person's
// own terms (goal, robot, partner, walls) at every physics sub-step.
#include <algorithm>
#include <cmath>
#include <limits>

#include "core/sim/pedestrians.hpp"
#include "core/sim/world.hpp"

namespace sfgm {
namespace {

SocialAgent social_agent(const AgentState& s) { return {s.position, s.velocity, s.radius_m}; }

Vec2 clamp_speed(const Vec2& v, double max_speed_mps) {
  const double speed = v.norm();
  if (max_speed_mps <= 0.0) return {0.0, 0.0};
  return speed > max_speed_mps ? Vec2(v * (max_speed_mps / speed)) : v;
}

// The gap headway_factor (social_terms.hpp) measures to the other at `r` = self - other, or
// +infinity if he is not on self's walking line; without a branch: in a crowd, who stands on
// whose line is unpredictable, and a mispredicted branch costs more than the root. The factor
// rises with the gap, so the smallest of the crowd's factors is the factor of the smallest
// gap: one division and clamp per person instead of one per neighbour, the same bits. The
// distance is the repulsion's when it has one (the root of the same square: -r's square is
// r's, either way round).
double headway_gap(const Vec2& r, double r_ij, double distance_m, const Vec2& heading, const PedestrianModel& m) {
  const Vec2 offset = -r;  // self -> other, exactly other - self
  const double along = offset.dot(heading);
  const double lateral = std::abs(heading.x() * offset.y() - heading.y() * offset.x());
  const double gap_m = (distance_m >= 0.0 ? distance_m : std::sqrt(offset.squaredNorm())) - r_ij;
  const unsigned off = as_bit(along <= 0.0) | as_bit(lateral >= r_ij + m.headway_lane_margin_m);
  return off != 0 ? std::numeric_limits<double>::infinity() : gap_m;
}

}  // namespace

Crowd::PairPart Crowd::pair_part(std::size_t i, const Snapshot& now, std::vector<PairTerms>& pairs) const {
  const PersonSpec& spec = people_[i];
  const PersonState& s = states_[i];
  const SocialAgent& self = now.people[i];

  // The goal term's direction and speed (v0 e): a finished route slows down on its last
  // waypoint; one who gives way backs off along his yield direction instead.
  const Vec2 to_goal = s.goal - self.position;
  PairPart part;
  part.e = unit_or_zero(to_goal);
  part.v0 = spec.speed_mps;
  if (spec.kind == PersonKind::route && s.route_finished)
    part.v0 *= std::min(1.0, to_goal.norm() / model_.arrival_distance_m);
  if (s.yield_left_s > 0.0) {
    part.e = s.yield_direction;
    part.v0 = model_.yield_speed_share * spec.speed_mps;
  }
  // The anisotropy looks along the walking direction (the desired one while walking).
  part.heading = part.v0 > 1e-6 ? part.e : unit_or_zero(self.velocity);
  const Vec2 heading = part.heading;
  const double lambda = model_.person_anisotropy;
  const double clearance_m = model_.person_passing_clearance_m;

  // One pass over the others within reach, in index order, those before i and those after in
  // two loops (no branch on j == i or on which side j is); the others add exactly nothing and
  // have a headway factor of exactly 1 (crowd_neighbours.hpp). A pair's distance, exponential,
  // time of closest approach and missed clearance are the same bits either way round (the
  // same squares, products and sums): whoever of two moving people comes first leaves them for
  // the other, in the pair's slot. The sums are locals: in `part` they might alias the stores
  // into `pairs`, and every addition would go through memory.
  double gap_m = part.gap_m;
  Vec2 people(0.0, 0.0), anticipation(0.0, 0.0);
  auto pair_with = [&](std::size_t j, std::size_t slot, bool earlier) {
    const SocialAgent& other = now.people[j];
    const Vec2 r = self.position - other.position;  // other -> self
    const Vec2 u = self.velocity - other.velocity;  // self relative to other
    const double r_ij = self.radius_m + other.radius_m;
    PairTerms pair;
    if (earlier && now.moving[j]) {
      pair = pairs[slot];
    } else {
      pair.repulsion = repulsion_pair(r, r_ij, model_.person_strength_mps2, model_.person_range_m);
      pair.anticipation = anticipation_pair(r, u, r_ij + clearance_m, model_);
      if (!earlier && now.moving[j]) pairs[slot] = pair;
    }
    gap_m = std::min(gap_m, headway_gap(r, r_ij, pair.repulsion.distance_m, heading, model_));
    people += repulsion_of(pair.repulsion, r, heading, lambda);
    anticipation += anticipation_of(pair.anticipation, r, u, heading, model_);
  };
  for (const CrowdNeighbours::Lower& low : now.near.lower(i))
    pair_with(static_cast<std::size_t>(low.index), static_cast<std::size_t>(low.slot), true);
  const CrowdNeighbours::Span<int> above = now.near.upper(i);
  const auto first_slot = static_cast<std::size_t>(now.near.upper_slot(i));
  for (std::size_t k = 0; k < above.size(); ++k) pair_with(static_cast<std::size_t>(above[k]), first_slot + k, false);
  part.gap_m = gap_m;
  part.people = Vec2(people.x(), people.y());
  part.anticipation = Vec2(anticipation.x(), anticipation.y());
  return part;
}

template <bool kTerms>
Vec2 Crowd::own_part(std::size_t i, const PairPart& part, const SocialAgent& self, const SocialAgent& robot,
                     const SocialAgent& partner, PersonForces& t) const {
  const PersonSpec& spec = people_[i];
  const double lambda = model_.person_anisotropy;
  const double v0 = part.v0;
  const Vec2& heading = part.heading;
  double headway = 1.0;
  if (!(v0 <= 1e-9 || heading.squaredNorm() < 1e-12)) {  // else every factor is 1
    // headway_factor's expression on the smallest gap (off everyone's line: infinity, 1).
    headway = std::min(headway, std::clamp(part.gap_m / (v0 * model_.headway_time_s), model_.headway_floor, 1.0));
    if (spec.reacts_to_robot) {  // an impassive walker (format 3) does not slow for them
      headway = std::min(headway, headway_factor(self, heading, v0, partner, model_));
      headway = std::min(headway, headway_factor(self, heading, v0, robot, model_));
    }
  }
  Vec2 a = (headway * v0 * part.e - self.velocity) / model_.relaxation_time_s;
  if constexpr (kTerms) t.goal = a;
  auto add = [&a](Vec2& term, const Vec2& f) {
    a += f;
    if constexpr (kTerms) term += f;
  };
  add(t.people, part.people);
  add(t.anticipation, part.anticipation);
  if (spec.reacts_to_robot) {  // an impassive walker (format 3) ignores the guided pair
    const double clearance_m = model_.person_passing_clearance_m;
    add(t.people, agent_repulsion(self, heading, partner, model_.person_strength_mps2, model_.person_range_m, lambda));
    add(t.anticipation, collision_anticipation(self, heading, partner, clearance_m, model_));
    // The robot: stronger and longer-ranged, and a wider passing clearance.
    add(t.robot, agent_repulsion(self, heading, robot, model_.robot_strength_mps2, model_.robot_range_m, lambda));
    add(t.anticipation, collision_anticipation(self, heading, robot, model_.robot_passing_clearance_m, model_));
  }
  add(t.walls, wall_repulsion(walls_, self.position, self.radius_m, model_));
  return a;
}

const std::vector<Vec2>& Crowd::substep(const World& world, double dt_s) {
  const std::size_t count = people_.size();
  velocities_.assign(count, Vec2(0.0, 0.0));
  const SocialAgent robot = social_agent(world.robot()), partner = social_agent(world.partner());
  PersonForces unused;
  for (std::size_t i = 0; i < count; ++i) {
    if (!now_.moving[i]) continue;
    const SocialAgent self = social_agent(world.person(static_cast<int>(i)));
    const Vec2 v = self.velocity + dt_s * own_part<false>(i, pair_parts_[i], self, robot, partner, unused);
    velocities_[i] = clamp_speed(v, model_.max_speed_factor * people_[i].speed_mps);
  }
  return velocities_;
}

void Crowd::take_snapshot(const World& world, Snapshot& now) const {
  now.time_s = world.time_s();
  // Replayed people (World::replayed_begin) are in `people` as others, never moving of their
  // own: no force is computed for them, theirs are fresh in every pair.
  now.moving.assign(static_cast<std::size_t>(world.person_count()), 0);
  for (std::size_t i = 0; i < people_.size(); ++i) now.moving[i] = moves_now(static_cast<int>(i), now.time_s);
  now.people.resize(static_cast<std::size_t>(world.person_count()));
  for (int i = 0; i < world.person_count(); ++i)
    now.people[static_cast<std::size_t>(i)] = social_agent(world.person(i));
  now.robot = social_agent(world.robot());
  now.partner = social_agent(world.partner());
  now.near.build(now.people, speed_bound_mps_, model_, area_, search_);
}

bool Crowd::moves_now(int index, double time_s) const {
  const PersonSpec& spec = people_[static_cast<std::size_t>(index)];
  // A start delay (format 2): he stands where he is until then.
  return spec.kind != PersonKind::static_person && !states_[static_cast<std::size_t>(index)].left &&
         time_s >= spec.start_delay_s;
}

std::vector<PersonForces> Crowd::forces_now(const World& world) const {
  // The terms the next sub-step applies: the pair terms of a snapshot now, as the next decision
  // takes them, and the own terms at the same state.
  Snapshot now;
  take_snapshot(world, now);
  std::vector<PairTerms> pairs(now.near.pair_count());
  std::vector<PersonForces> out(people_.size());
  for (std::size_t i = 0; i < people_.size(); ++i)
    if (now.moving[i]) own_part<true>(i, pair_part(i, now, pairs), now.people[i], now.robot, now.partner, out[i]);
  return out;
}

}  // namespace sfgm
