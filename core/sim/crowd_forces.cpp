// The crowd's social force sum (pedestrians.hpp): every person's acceleration from one
// snapshot of everyone, the repulsion of each pair of walkers computed once for both.
#include <algorithm>
#include <cmath>
#include <limits>

#include "core/sim/pedestrians.hpp"
#include "core/sim/world.hpp"

namespace sfgm {
namespace {

SocialAgent social_agent(const AgentState& s) { return {s.position, s.velocity, s.radius_m}; }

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

template <bool kTerms>
Vec2 Crowd::sum_forces(std::size_t i, const Snapshot& now, SumBuffers& buffers, PersonForces& t) const {
  const PersonSpec& spec = people_[i];
  const PersonState& s = states_[i];
  const SocialAgent& self = now.people[i];

  // Goal term (v0 e - v) / tau_p; a finished route slows down on its last waypoint; one who
  // gives way backs off along his yield direction instead.
  const Vec2 to_goal = s.goal - self.position;
  Vec2 e = unit_or_zero(to_goal);
  double v0 = spec.speed_mps;
  if (spec.kind == PersonKind::route && s.route_finished)
    v0 *= std::min(1.0, to_goal.norm() / model_.arrival_distance_m);
  if (s.yield_left_s > 0.0) {
    e = s.yield_direction;
    v0 = model_.yield_speed_share * spec.speed_mps;
  }
  // The anisotropy looks along the walking direction (the desired one while walking).
  const Vec2 heading = v0 > 1e-6 ? e : unit_or_zero(self.velocity);
  const double lambda = model_.person_anisotropy;
  const double clearance_m = model_.person_passing_clearance_m;

  // One pass over the others within reach, in index order, those before i and those after in
  // two loops (no branch on j == i or on which side j is); the others add exactly nothing and
  // have a headway factor of exactly 1 (crowd_neighbours.hpp). It gathers each neighbour's
  // pushes, which depend on the heading only, and the smallest headway gap; the pushes are
  // summed below, after the goal term that the headway scales, in the same order as always
  // (the golden hashes). A pair's distance, exponential, time of closest approach and missed
  // clearance are the same bits either way round (the same squares, products and sums):
  // whoever of two moving people comes first leaves them for the other, in the pair's slot.
  const CrowdNeighbours::Span<CrowdNeighbours::Lower> below = now.near.lower(i);
  const CrowdNeighbours::Span<int> above = now.near.upper(i);
  std::vector<Vec2>& pushes = buffers.pushes;
  if (pushes.size() < 2 * (below.size() + above.size())) pushes.resize(2 * (below.size() + above.size()));
  Vec2* push = pushes.data();
  double gap_m = std::numeric_limits<double>::infinity();
  auto pair_with = [&](std::size_t j, std::size_t slot, bool earlier) {
    const SocialAgent& other = now.people[j];
    const Vec2 r = self.position - other.position;  // other -> self
    const Vec2 u = self.velocity - other.velocity;  // self relative to other
    const double r_ij = self.radius_m + other.radius_m;
    PairTerms pair;
    if (earlier && now.moving[j]) {
      pair = buffers.pairs[slot];
    } else {
      pair.repulsion = repulsion_pair(r, r_ij, model_.person_strength_mps2, model_.person_range_m);
      pair.anticipation = anticipation_pair(r, u, r_ij + clearance_m, model_);
      if (!earlier && now.moving[j]) buffers.pairs[slot] = pair;
    }
    gap_m = std::min(gap_m, headway_gap(r, r_ij, pair.repulsion.distance_m, heading, model_));
    *push++ = repulsion_of(pair.repulsion, r, heading, lambda);
    *push++ = anticipation_of(pair.anticipation, r, u, heading, model_);
  };
  for (const CrowdNeighbours::Lower& low : below)
    pair_with(static_cast<std::size_t>(low.index), static_cast<std::size_t>(low.slot), true);
  const auto first_slot = static_cast<std::size_t>(now.near.upper_slot(i));
  for (std::size_t k = 0; k < above.size(); ++k) pair_with(static_cast<std::size_t>(above[k]), first_slot + k, false);

  double headway = 1.0;
  if (!(v0 <= 1e-9 || heading.squaredNorm() < 1e-12)) {  // else every factor is 1
    // headway_factor's expression on the smallest gap (off everyone's line: infinity, 1).
    headway = std::min(headway, std::clamp(gap_m / (v0 * model_.headway_time_s), model_.headway_floor, 1.0));
    if (spec.reacts_to_robot) {  // an impassive walker (format 3) does not slow for them
      headway = std::min(headway, headway_factor(self, heading, v0, now.partner, model_));
      headway = std::min(headway, headway_factor(self, heading, v0, now.robot, model_));
    }
  }
  Vec2 a = (headway * v0 * e - self.velocity) / model_.relaxation_time_s;
  if constexpr (kTerms) t.goal = a;

  // Summed into `a` in the same order as always (the golden hashes); each term on the side.
  auto add = [&a](Vec2& term, const Vec2& f) {
    a += f;
    if constexpr (kTerms) term += f;
  };
  for (const Vec2* p = pushes.data(); p != push; p += 2) {
    add(t.people, p[0]);
    add(t.anticipation, p[1]);
  }
  if (spec.reacts_to_robot) {  // an impassive walker (format 3) ignores the guided pair
    add(t.people,
        agent_repulsion(self, heading, now.partner, model_.person_strength_mps2, model_.person_range_m, lambda));
    add(t.anticipation, collision_anticipation(self, heading, now.partner, clearance_m, model_));

    // The robot: stronger and longer-ranged, and a wider passing clearance.
    add(t.robot, agent_repulsion(self, heading, now.robot, model_.robot_strength_mps2, model_.robot_range_m, lambda));
    add(t.anticipation, collision_anticipation(self, heading, now.robot, model_.robot_passing_clearance_m, model_));
  }

  add(t.walls, wall_repulsion(walls_, self.position, self.radius_m, model_));
  // A copy, not `a` itself: a returned `a` would be built in the caller's memory, which the
  // stores into `pairs` might alias, so every addition above went through memory.
  return Vec2(a.x(), a.y());
}

Vec2 Crowd::social_acceleration(int index, const Snapshot& now, SumBuffers& buffers, PersonForces* terms) const {
  PersonForces unused;
  const std::size_t i = static_cast<std::size_t>(index);
  return terms != nullptr ? sum_forces<true>(i, now, buffers, *terms) : sum_forces<false>(i, now, buffers, unused);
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
  Snapshot now;
  take_snapshot(world, now);
  SumBuffers buffers;
  buffers.pairs.resize(now.near.pair_count());
  std::vector<PersonForces> out(people_.size());
  for (int i = 0; i < static_cast<int>(people_.size()); ++i)
    if (now.moving[static_cast<std::size_t>(i)])
      social_acceleration(i, now, buffers, &out[static_cast<std::size_t>(i)]);
  return out;
}

}  // namespace sfgm
