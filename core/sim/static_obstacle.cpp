#include "core/sim/static_obstacle.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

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

// Bounds of a hit's reach from its approximate point (within `tolerance_m` of the exact one).
struct ReachBounds {
  double lower = -kInf, upper = kInf;
};

class ReachBounder {
 public:
  ReachBounder(const Pose& robot, const RobotConstants& c, double tolerance_m)
      : robot_(robot.position),
        heading_(unit_from_angle(robot.heading_rad)),
        a_(c.ellipse_major_m),
        b_(c.ellipse_minor_m),
        tolerance_m_(tolerance_m) {
    const double m = std::min(a_, b_);
    // |d r_R / d phi| <= a b |a^2 - b^2| / (2 min(a, b)^3): how far a bearing error moves r_R.
    slope_m_per_rad_ = m > 0.0 ? a_ * b_ * std::abs(a_ * a_ - b_ * b_) / (2.0 * m * m * m) : kInf;
    largest_radius_m_ = std::max(a_, b_);
  }
  // Cheap: r_R is at most the larger semi-axis and d at least range - |sensor - robot|.
  double coarse_upper(double range_m, double sensor_offset_m) const {
    return largest_radius_m_ - (range_m - sensor_offset_m) + tolerance_m_ + kSlack;
  }
  ReachBounds bounds(const Vec2& approx_point) const {
    const Vec2 d = approx_point - robot_;
    const double n = d.norm();
    if (!(n > 4.0 * tolerance_m_ + 1e-6) || !std::isfinite(slope_m_per_rad_)) return {};
    const double cs = heading_.dot(d) / n, sn = (heading_.x() * d.y() - heading_.y() * d.x()) / n;
    const double r = a_ * b_ / std::sqrt(b_ * b_ * cs * cs + a_ * a_ * sn * sn);
    const double error = slope_m_per_rad_ * (tolerance_m_ / (n - tolerance_m_)) + tolerance_m_ + kSlack;
    return {r - n - error, r - n + error};
  }

 private:
  Vec2 robot_, heading_;
  double a_, b_, tolerance_m_, slope_m_per_rad_ = kInf, largest_radius_m_ = kInf;
};

}  // namespace

std::optional<Vec2> closest_static_point(const LrfScan& scan, const ScanHits& hits, const Pose& robot,
                                         const RobotConstants& c, double reach_range_m) {
  const double tolerance = hits.tolerance_m();
  const ReachBounder bounder(robot, c, tolerance);
  const double sensor_offset = (scan.sensor.position - robot.position).norm();
  // Squared distances: one error bound for every hit (distances stay below range + offset).
  const double far_m = scan.max_range_m + sensor_offset + tolerance;
  const double distance2_error = 2.0 * far_m * tolerance + tolerance * tolerance + kSlack * (1.0 + far_m * far_m);
  auto in_reach_range = [&](std::size_t j) {
    return !(scan.ranges_m[static_cast<std::size_t>(hits.beam(j))] > reach_range_m);
  };

  // Pass 1: an upper bound of the least distance, a lower bound of the greatest reach.
  double least_distance2 = kInf, greatest_reach = -kInf;
  for (std::size_t j = 0; j < hits.size(); ++j) {
    least_distance2 = std::min(least_distance2, (hits.approx_point(j) - robot.position).squaredNorm());
    if (!in_reach_range(j)) continue;
    const double range = scan.ranges_m[static_cast<std::size_t>(hits.beam(j))];
    if (bounder.coarse_upper(range, sensor_offset) < greatest_reach) continue;
    greatest_reach = std::max(greatest_reach, bounder.bounds(hits.approx_point(j)).lower);
  }
  least_distance2 += distance2_error;

  // Pass 2: the exact loop over the hits that can still be the nearest or reach furthest.
  // Only a reach above 0 counts, and the first beam of the greatest exact reach wins.
  double best_reach = 0.0, best_distance2 = kInf;
  std::optional<Vec2> nearest, reaching;
  for (std::size_t j = 0; j < hits.size(); ++j) {
    const bool may_be_nearest =
        (hits.approx_point(j) - robot.position).squaredNorm() - distance2_error <= least_distance2;
    bool may_reach = false;
    if (in_reach_range(j)) {
      const double range = scan.ranges_m[static_cast<std::size_t>(hits.beam(j))];
      const double coarse = bounder.coarse_upper(range, sensor_offset);
      if (coarse > 0.0 && coarse >= greatest_reach) {
        const double upper = bounder.bounds(hits.approx_point(j)).upper;
        may_reach = upper > 0.0 && upper >= greatest_reach;
      }
    }
    if (!may_be_nearest && !may_reach) continue;
    const Vec2 p = scan.hit_point(hits.beam(j));
    if (may_be_nearest) {
      const double d2 = (p - robot.position).squaredNorm();
      if (d2 < best_distance2) {
        best_distance2 = d2;
        nearest = p;
      }
    }
    if (may_reach) {
      const double reach = exact_reach(p, robot, c);
      if (reach > best_reach) {
        best_reach = reach;
        reaching = p;
      }
    }
  }
  return reaching ? reaching : nearest;
}

}  // namespace sfgm
