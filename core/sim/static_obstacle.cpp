#include "core/sim/static_obstacle.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <utility>

namespace sfgm {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// Far above the rounding differences between the exact loop's formulas (atan2, wrap, cos and
// sin of the bearing) and the bounds' (dot and cross products), which are ~1e-15 relative.
constexpr double kSlack = 1e-8;

// The exact loop's reach of a point: r_R(phi) - d.
double exact_reach(const Vec2& p, const Pose& robot, const RobotConstants& c) {
  const Vec2 d = p - robot.position;
  return interaction_radius(c, wrap_angle(angle_of(d) - robot.heading_rad)) + 0.0 - d.norm();
}

// Bounds of a hit's reach from its approximate position (within `tolerance_m` of the exact one).
struct ReachBounds {
  double lower = -kInf, upper = kInf;
};

class ReachBounder {
 public:
  ReachBounder(const RobotConstants& c, double tolerance_m)
      : a_(c.ellipse_major_m), b_(c.ellipse_minor_m), tolerance_m_(tolerance_m) {
    const double m = std::min(a_, b_);
    // |d r_R / d phi| <= a b |a^2 - b^2| / (2 min(a, b)^3): how far a bearing error moves r_R.
    slope_m_per_rad_ = m > 0.0 ? a_ * b_ * std::abs(a_ * a_ - b_ * b_) / (2.0 * m * m * m) : kInf;
  }
  ReachBounds bounds(const ScanHits& hits, std::size_t k) const {
    const double f = hits.forward_m(k), l = hits.left_m(k);
    const double n = std::sqrt(f * f + l * l);
    if (!(n > 1e-3 + 2.0 * tolerance_m_) || !std::isfinite(slope_m_per_rad_)) return {};
    // r_R = a b / sqrt(b^2 cos^2 + a^2 sin^2) with cos = f / n, sin = l / n.
    const double r = a_ * b_ * n / std::sqrt(b_ * b_ * f * f + a_ * a_ * l * l);
    // The bearing is off by at most asin(tolerance / exact distance).
    const double error = slope_m_per_rad_ * (tolerance_m_ / (n - tolerance_m_)) + tolerance_m_ + kSlack;
    return {r - n - error, r - n + error};
  }

 private:
  double a_, b_, tolerance_m_, slope_m_per_rad_ = kInf;
};

// The hit reaching furthest in (first beam of the greatest exact reach above 0), if any.
std::optional<Vec2> reaching_point(const LrfScan& scan, const ScanHits& hits, const RobotConstants& c,
                                   double reach_range_m) {
  const Pose& robot = hits.robot();
  const ReachBounder bounder(c, hits.tolerance_m());
  // A reach above 0 means a hit inside the ellipse. A hit outside the ellipse with both semi-axes
  // longer by `margin` is at least margin min/max(a, b) (far more than the tolerance) outside
  // the ellipse itself: its exact reach is below 0 by as much, whatever the rounding.
  const double a = c.ellipse_major_m, b = c.ellipse_minor_m;
  const bool prefilter = std::min(a, b) > 0.0;
  const double margin = prefilter ? 1e3 * (hits.tolerance_m() + kSlack) * std::max(a, b) / std::min(a, b) : 0.0;
  const double inverse_a = prefilter ? 1.0 / (a + margin) : 0.0, inverse_b = prefilter ? 1.0 / (b + margin) : 0.0;
  auto tried = [&](std::size_t k) {  // without a branch: see ScanHits::for_each_near_kept
    const double u = hits.forward_m(k) * inverse_a, v = hits.left_m(k) * inverse_b;
    const bool in_range = !(scan.ranges_m[k] > reach_range_m), inside = !prefilter || u * u + v * v <= 1.0;
    return in_range & inside;
  };
  // Every hit inside the larger ellipse is within its major semi-axis of the centre.
  const double radius = prefilter ? (std::max(a, b) + margin) * (1.0 + 1e-9) : kInf;
  // One pass: a lower bound of the greatest reach, and the hits whose reach may be the greatest
  // (their upper bound above 0 and not below the lower bound so far; pruned, in beam order,
  // as it rises). Past kCapacity of them, a second pass over the beams finds them instead.
  constexpr std::size_t kCapacity = 32;
  std::array<std::pair<std::size_t, double>, kCapacity> candidates{};
  std::size_t count = 0;
  bool overflowed = false;
  double greatest = -kInf;
  bool any = false;
  hits.for_each_near_kept(radius, tried, [&](std::size_t k) {
    any = true;
    const ReachBounds bounds = bounder.bounds(hits, k);
    if (bounds.lower > greatest) {
      greatest = bounds.lower;
      std::size_t kept = 0;
      for (std::size_t i = 0; i < count; ++i)
        if (candidates[i].second >= greatest) candidates[kept++] = candidates[i];
      count = kept;
    }
    if (!(bounds.upper > 0.0 && bounds.upper >= greatest)) return;
    if (count == kCapacity)
      overflowed = true;
    else
      candidates[count++] = {k, bounds.upper};
  });
  if (!any) return std::nullopt;
  // The exact loop over the hits whose reach may be the greatest.
  double best = 0.0;
  std::optional<Vec2> reaching;
  auto exact = [&](std::size_t k) {
    const Vec2 p = scan.hit_point(static_cast<int>(k));
    const double reach = exact_reach(p, robot, c);
    if (reach > best) {
      best = reach;
      reaching = p;
    }
  };
  if (!overflowed) {
    for (std::size_t i = 0; i < count; ++i) exact(candidates[i].first);
    return reaching;
  }
  hits.for_each_near(radius, [&](std::size_t k) {
    if (!tried(k)) return;
    const double upper = bounder.bounds(hits, k).upper;
    if (upper > 0.0 && upper >= greatest) exact(k);
  });
  return reaching;
}

// The nearest obstacle hit (first beam of the least exact squared distance), if any.
std::optional<Vec2> nearest_point(const LrfScan& scan, const ScanHits& hits) {
  const Pose& robot = hits.robot();
  // One error bound of the squared distance for every hit (none is farther than `far_m`).
  const double tolerance = hits.tolerance_m();
  const double far_m = scan.max_range_m + (scan.sensor.position - robot.position).norm() + tolerance;
  const double error = 2.0 * far_m * tolerance + tolerance * tolerance + kSlack * (1.0 + far_m * far_m);
  const double least = hits.least_distance2_m2() + error;
  if (!(least < kInf)) return std::nullopt;
  double best = kInf;
  std::optional<Vec2> nearest;
  hits.for_each_near(std::sqrt(least + error) * (1.0 + 1e-9), [&](std::size_t k) {
    if (hits.distance2_m2(k) - error > least) return;
    const Vec2 p = scan.hit_point(static_cast<int>(k));
    const double d2 = (p - robot.position).squaredNorm();
    if (d2 < best) {
      best = d2;
      nearest = p;
    }
  });
  return nearest;
}

}  // namespace

std::optional<Vec2> closest_static_point(const LrfScan& scan, const ScanHits& hits, const RobotConstants& c,
                                         double reach_range_m) {
  std::optional<Vec2> h = reaching_point(scan, hits, c, reach_range_m);
  return h ? h : nearest_point(scan, hits);
}

}  // namespace sfgm
