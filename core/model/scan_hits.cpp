#include "core/model/scan_hits.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sfgm {
namespace {
// Beyond this |heading| the rounding of heading + beam angle alone (ulp 1.2e-10 rad at 1e6)
// would eat a visible part of the tolerance: the hits are then computed exactly.
constexpr double kLargestRotatedHeading_rad = 1e6;
}  // namespace

void ScanHits::assign(const LrfScan& scan, const Pose& robot, double near_m) {
  robot_ = robot;
  near_m_ = near_m;
  const std::size_t n = std::min(scan.ranges_m.size(), scan.hit_kinds.size());
  kinds_.assign(scan.hit_kinds.begin(), scan.hit_kinds.begin() + static_cast<std::ptrdiff_t>(n));
  forward_.resize(n);
  left_.resize(n);
  const Vec2 heading = unit_from_angle(robot.heading_rad);
  auto to_robot_frame = [&](const Vec2& d, std::size_t k) {
    forward_[k] = heading.x() * d.x() + heading.y() * d.y();
    left_[k] = heading.x() * d.y() - heading.y() * d.x();
  };
  const bool exact =
      !(std::abs(scan.sensor.heading_rad) < kLargestRotatedHeading_rad) || scan.sensor.heading_rad != robot.heading_rad;
  tolerance_m_ = exact ? 0.0 : kTolerance_m;
  if (exact) {
    for (std::size_t k = 0; k < n; ++k) to_robot_frame(scan.hit_point(static_cast<int>(k)) - robot.position, k);
    list_near();
    return;
  }
  if (beam_cos_.size() != n || table_fov_rad_ != scan.field_of_view_rad) {
    beam_cos_.resize(n);
    beam_sin_.resize(n);
    for (std::size_t k = 0; k < n; ++k) {
      const double a = scan.beam_angle_rad(static_cast<int>(k));
      beam_cos_[k] = std::cos(a), beam_sin_[k] = std::sin(a);
    }
    table_fov_rad_ = scan.field_of_view_rad;
  }
  to_robot_frame(scan.sensor.position - robot.position, 0);
  const double base_forward = forward_[0], base_left = left_[0];
  const float* ranges = scan.ranges_m.data();
  const double *c = beam_cos_.data(), *s = beam_sin_.data();
  double *f = forward_.data(), *l = left_.data();
  // list_near() folded into the same pass, without a branch per beam (hits near and far, of
  // obstacles and of people, interleave): every beam is written to the list, which only
  // advances on a near obstacle hit.
  if (near_.size() < n) near_.resize(n);
  int* near = near_.data();
  std::size_t near_count = 0;
  const double inf = std::numeric_limits<double>::infinity();
  double least = inf;
  const double near2 = near_m_ * near_m_;
  const HitKind* kinds = kinds_.data();
  for (std::size_t k = 0; k < n; ++k) {
    const double forward = base_forward + double(ranges[k]) * c[k], left = base_left + double(ranges[k]) * s[k];
    f[k] = forward;
    l[k] = left;
    const bool obstacle = kinds[k] == HitKind::obstacle;
    const double d2 = obstacle ? forward * forward + left * left : inf;  // distance2_m2(k)
    least = std::min(least, d2);
    near[near_count] = static_cast<int>(k);
    near_count += static_cast<std::size_t>(d2 <= near2);
  }
  near_count_ = near_count;
  least_distance2_m2_ = least;
}

void ScanHits::list_near() {
  // The near list as assign() keeps it: near_[0, near_count_) in a buffer that keeps its size.
  if (near_.size() < size()) near_.resize(size());
  std::size_t near_count = 0;
  double least = std::numeric_limits<double>::infinity();
  const double near2 = near_m_ * near_m_;
  for (std::size_t k = 0; k < size(); ++k) {
    if (!obstacle(k)) continue;
    const double d2 = distance2_m2(k);
    least = std::min(least, d2);
    if (d2 <= near2) near_[near_count++] = static_cast<int>(k);
  }
  near_count_ = near_count;
  least_distance2_m2_ = least;
}

}  // namespace sfgm
