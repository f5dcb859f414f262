#include "core/sim/motion_safety.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace sfgm {
namespace {

// Pose after `t` seconds of constant (v, w) from `start` (exact unicycle arc).
Pose advance(const Pose& start, double v, double w, double t) {
  Pose p = start;
  const double dtheta = w * t;
  if (std::abs(dtheta) < 1e-9) {
    p.position += v * t * Vec2(std::cos(start.heading_rad), std::sin(start.heading_rad));
  } else {
    const double r = v / w;
    p.position += r * Vec2(std::sin(start.heading_rad + dtheta) - std::sin(start.heading_rad),
                           -std::cos(start.heading_rad + dtheta) + std::cos(start.heading_rad));
  }
  p.heading_rad = start.heading_rad + dtheta;
  return p;
}

double sweep_clearance(const Pose& pose, double v, double w, double period_s, const Footprint& f,
                       const std::vector<Vec2>& points) {
  double least = std::numeric_limits<double>::infinity();
  for (double k : {0.25, 0.5, 0.75, 1.0})
    least = std::min(least, footprint_clearance(advance(pose, v, w, k * period_s), f, points));
  return least;
}

}  // namespace

std::vector<Vec2> nearby_obstacle_points(const LrfScan& scan, const Vec2& robot_position, double reach_m) {
  std::vector<Vec2> points;
  const double reach2 = reach_m * reach_m;
  // A hit farther from the sensor than the reach plus the sensor's distance from the centre
  // cannot be within the reach: skipped before any trigonometry.
  const double sensor_offset = (scan.sensor.position - robot_position).norm();
  const float range_limit = static_cast<float>(reach_m + sensor_offset);
  for (std::size_t i = 0; i < scan.ranges_m.size(); ++i) {
    if (scan.hit_kinds[i] != HitKind::obstacle || scan.ranges_m[i] > range_limit) continue;
    const Vec2 p = scan.hit_point(static_cast<int>(i));
    if ((p - robot_position).squaredNorm() <= reach2) points.push_back(p);
  }
  return points;
}

std::vector<Vec2> nearby_obstacle_points(const LrfScan& scan, const ScanHits& hits, double reach_m) {
  std::vector<Vec2> points;
  const Vec2& robot_position = hits.robot().position;
  const double reach2 = reach_m * reach_m;
  const double bound_m = reach_m + hits.tolerance_m() + 1e-8;  // far above the rounding
  hits.for_each_near(bound_m, [&](std::size_t k) {
    const Vec2 p = scan.hit_point(static_cast<int>(k));
    if ((p - robot_position).squaredNorm() <= reach2) points.push_back(p);
  });
  return points;
}

double footprint_clearance(const Pose& pose, const Footprint& f, const std::vector<Vec2>& points) {
  const double c = std::cos(pose.heading_rad), s = std::sin(pose.heading_rad);
  double least = std::numeric_limits<double>::infinity();
  for (const Vec2& p : points) {
    const Vec2 d = p - pose.position;
    const double x = std::abs(c * d.x() + s * d.y()) - 0.5 * f.length_m;
    const double y = std::abs(-s * d.x() + c * d.y()) - 0.5 * f.width_m;
    const double outside = std::hypot(std::max(x, 0.0), std::max(y, 0.0));
    least = std::min(least, x > 0.0 || y > 0.0 ? outside : std::max(x, y));
  }
  return least;
}

double guard_sweep_radius_m(const Footprint& f, double forward_mps, double period_s) {
  return 0.5 * std::hypot(f.length_m, f.width_m) + f.margin_m + std::abs(forward_mps) * period_s;
}

SafeCommand guard_motion(const Pose& pose, double v, double w, double period_s, const Footprint& f,
                         const std::vector<Vec2>& points) {
  if (points.empty()) return {v, w, false};
  // No point within the circle the footprint can sweep (half diagonal, margin, the arc's
  // length): nothing to check, which is the common case away from walls.
  const double sweep_radius = guard_sweep_radius_m(f, v, period_s);
  double nearest2 = std::numeric_limits<double>::infinity();
  for (const Vec2& p : points) nearest2 = std::min(nearest2, (p - pose.position).squaredNorm());
  if (nearest2 > sweep_radius * sweep_radius) return {v, w, false};
  const double now = footprint_clearance(pose, f, points);
  const double required = std::min(f.margin_m, now);
  const std::array<std::array<double, 2>, 7> candidates{
      {{v, w}, {v, 0.5 * w}, {v, 0.0}, {0.5 * v, 0.0}, {0.0, w}, {0.0, 0.5 * w}, {0.0, 0.0}}};
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    const auto [cv, cw] = candidates[i];
    if (sweep_clearance(pose, cv, cw, period_s, f, points) >= required - 1e-12) return {cv, cw, i > 0};
  }
  return {0.0, 0.0, true};
}

}  // namespace sfgm
