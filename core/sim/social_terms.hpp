#pragma once
// The pairwise social-force terms of the pedestrian model (Helbing & Molnar 1995), per unit
// mass (m/s^2), shared by the crowd and the partner. They are inline: the crowd sums them
// for every pair of agents twice a decision, so a call and a square root or a division
// saved per pair is most of its cost. Every early return gives exactly the zero (or 1) the
// full formula gives there; they only skip the work (docs/MODEL.md, "People").
#include <algorithm>
#include <cmath>

#include "core/base/branchless.hpp"
#include "core/base/vec2.hpp"
#include "core/sim/pedestrian_model.hpp"

namespace sfgm {

// A moving disc as the social force terms see it.
struct SocialAgent {
  Vec2 position{0, 0};
  Vec2 velocity{0, 0};
  double radius_m = 0.25;
};

namespace social_detail {

// Far above the rounding of a squared distance (~1e-16 relative): a squared test that clears
// its threshold by this share decides the same as the exact test on the root.
constexpr double kSquaredMargin = 1e-9;
// The repulsion between people is cut off this many ranges B beyond the two radii.
constexpr double kRepulsionCutoffRanges = 7.0;

// Anisotropy of Helbing-Molnar: lambda + (1 - lambda)(1 + cos phi)/2, phi between the
// walking direction and the direction to the other. A person with no walking direction
// looks all round (weight 1).
inline double anisotropy_weight(const Vec2& heading, const Vec2& towards_other, double lambda) {
  if (heading.squaredNorm() < 1e-12) return 1.0;
  const double cos_phi = heading.dot(towards_other);
  return lambda + 0.5 * (1.0 - lambda) * (1.0 + cos_phi);
}

}  // namespace social_detail

// What both agents of a pair share in their repulsion (below): their distance d_ij and
// A exp((r_ij - d_ij)/B). A negative distance marks a pair beyond the cut-off (or on top of
// each other), where the term is zero. `away` is from one to the other, either way round.
struct RepulsionPair {
  double distance_m = -1.0;
  double magnitude_mps2 = 0.0;
};
inline RepulsionPair repulsion_pair(const Vec2& away, double r_ij, double strength_mps2, double range_m) {
  const double d2 = away.squaredNorm();
  // Beyond 7 ranges the term is below 1e-3 of A (people: 2.1 m, 0.002 m/s^2): skipped, to keep
  // crowds cheap. Pairs that far are told by the squared distance, without the root.
  const double cutoff_m = social_detail::kRepulsionCutoffRanges * range_m;
  const double reach_m = r_ij + cutoff_m;
  if (d2 > reach_m * reach_m * (1.0 + social_detail::kSquaredMargin)) return {};
  const double d_ij = std::sqrt(d2);  // away.norm()
  if (d_ij < 1e-9 || d_ij - r_ij > cutoff_m) return {};
  // Helbing & Molnar 1995 / Helbing et al. 2000: A exp((r_ij - d_ij)/B).
  return {d_ij, strength_mps2 * std::exp((r_ij - d_ij) / range_m)};
}
// One side of the pair: `away` from the other to self, weighted by self's heading w(phi).
inline Vec2 repulsion_of(const RepulsionPair& pair, const Vec2& away, const Vec2& heading, double lambda) {
  if (pair.distance_m < 0.0) return {0.0, 0.0};
  const Vec2 n_ij = away / pair.distance_m;  // other -> self
  return pair.magnitude_mps2 * social_detail::anisotropy_weight(heading, -n_ij, lambda) * n_ij;
}

// Repulsion A exp((r_ij - d_ij)/B) n_ij (lambda + (1 - lambda)(1 + cos phi)/2), with phi the
// angle between `heading` (unit, or zero for isotropic) and the direction to `other`.
inline Vec2 agent_repulsion(const SocialAgent& self, const Vec2& heading, const SocialAgent& other,
                            double strength_mps2, double range_m, double lambda) {
  const Vec2 away = self.position - other.position;
  return repulsion_of(repulsion_pair(away, self.radius_m + other.radius_m, strength_mps2, range_m), away, heading,
                      lambda);
}

// What both agents of a pair share in their look-ahead (below), with the same clearance either
// way round: the time of the closest approach and the clearance then missed (no push unless
// it is above 0). r = p_self - p_other and u = v_self - v_other, either way round (both flip).
struct AnticipationPair {
  double t_closest_s = 0.0;
  double missing_m = 0.0;
};
inline AnticipationPair anticipation_pair(const Vec2& r, const Vec2& u, double wanted_m, const PedestrianModel& m) {
  const double uu = u.squaredNorm();
  if (uu < 1e-6) return {};
  // Moving apart (t_closest <= 0 below): no division needed to tell.
  const double r_dot_u = r.dot(u);
  const double t_closest_s = -r_dot_u / uu;
  const Vec2 q = r + t_closest_s * u;  // predicted offset at the closest approach, q . u = 0
  const double q2 = q.squaredNorm();
  // One branch on every way to miss (moving apart, r . u >= 0; out of the horizon; a clearance
  // missed by nothing): in a crowd which one holds is unpredictable, that one does is not. The
  // same tests as one after the other; their work is done either way.
  if ((as_bit(r_dot_u >= 0.0) | as_bit(t_closest_s <= 0.0) | as_bit(t_closest_s > m.anticipation_horizon_s) |
       as_bit(q2 > wanted_m * wanted_m * (1.0 + social_detail::kSquaredMargin))) != 0)
    return {};
  return {t_closest_s, wanted_m - std::sqrt(q2)};
}
// Self's side of the pair: sideways away from the other's predicted position; a small bias to
// the right of the relative motion breaks the symmetry of an exact head-on approach (people
// keep right), by gain * missing / t^2, capped, weighted by self's heading.
inline Vec2 anticipation_of(const AnticipationPair& pair, const Vec2& r, const Vec2& u, const Vec2& heading,
                            const PedestrianModel& m) {
  if (pair.missing_m <= 0.0) return {0.0, 0.0};
  const Vec2 q = r + pair.t_closest_s * u;
  const Vec2 right = Vec2(u.y(), -u.x()) / std::sqrt(u.squaredNorm());
  const Vec2 side = unit_or_zero(q + 0.05 * right);
  const double t_s = std::max(pair.t_closest_s, 0.5);
  const double magnitude = std::min(m.anticipation_max_mps2, m.anticipation_gain * pair.missing_m / (t_s * t_s));
  const double r_norm = r.norm();
  const double weight =
      r_norm > 1e-9 ? social_detail::anisotropy_weight(heading, -r / r_norm, m.person_anisotropy) : 1.0;
  return magnitude * weight * side;
}

// Look-ahead: if self and other keep their velocities and come closer than their radii plus
// `clearance_m` within the horizon, push self sideways (away from other's predicted
// position, to the right when exactly head-on) by gain * missing / t^2, capped.
inline Vec2 collision_anticipation(const SocialAgent& self, const Vec2& heading, const SocialAgent& other,
                                   double clearance_m, const PedestrianModel& m) {
  const Vec2 r = self.position - other.position;  // other -> self
  const Vec2 u = self.velocity - other.velocity;  // self relative to other
  const double wanted_m = self.radius_m + other.radius_m + clearance_m;
  return anticipation_of(anticipation_pair(r, u, wanted_m, m), r, u, heading, m);
}

// The share of the desired speed left by `other` standing on self's walking line (1 if not).
inline double headway_factor(const SocialAgent& self, const Vec2& heading, double v0_mps, const SocialAgent& other,
                             const PedestrianModel& m) {
  if (v0_mps <= 1e-9 || heading.squaredNorm() < 1e-12) return 1.0;
  const Vec2 offset = other.position - self.position;
  const double along = offset.dot(heading);
  const double r_ij = self.radius_m + other.radius_m;
  const double lateral = std::abs(heading.x() * offset.y() - heading.y() * offset.x());
  // Behind, or not on the line: one branch on both (which of them holds is unpredictable).
  if ((as_bit(along <= 0.0) | as_bit(lateral >= r_ij + m.headway_lane_margin_m)) != 0) return 1.0;
  const double gap_m = offset.norm() - r_ij;
  return std::clamp(gap_m / (v0_mps * m.headway_time_s), m.headway_floor, 1.0);
}

}  // namespace sfgm
