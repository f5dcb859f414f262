#include "core/sim/scan_hits.hpp"

#include <algorithm>
#include <cmath>

namespace sfgm {
namespace {
// Beyond this |heading| the rounding of heading + beam angle alone (ulp 1.2e-10 rad at 1e6)
// would eat a visible part of the tolerance: the points are then computed exactly.
constexpr double kLargestRotatedHeading_rad = 1e6;
}  // namespace

void ScanHits::assign(const LrfScan& scan) {
  beams_.clear();
  points_.clear();
  const int n = static_cast<int>(std::min(scan.ranges_m.size(), scan.hit_kinds.size()));
  const bool exact = n <= 1 || !(std::abs(scan.sensor.heading_rad) < kLargestRotatedHeading_rad);
  tolerance_m_ = exact ? 0.0 : kTolerance_m;
  const double step = n > 1 ? scan.field_of_view_rad / (n - 1) : 0.0;
  const Vec2 turn = unit_from_angle(step);
  Vec2 u(1.0, 0.0);
  for (int k = 0; k < n; ++k) {
    // The same angle expression as LrfScan::hit_point, so a reseeded beam is exact.
    if (k % kReseedBeams == 0) u = unit_from_angle(scan.sensor.heading_rad + scan.beam_angle_rad(k));
    if (scan.hit_kinds[static_cast<std::size_t>(k)] == HitKind::obstacle) {
      beams_.push_back(k);
      points_.push_back(exact ? scan.hit_point(k)
                              : Vec2(scan.sensor.position + double(scan.ranges_m[static_cast<std::size_t>(k)]) * u));
    }
    u = Vec2(turn.x() * u.x() - turn.y() * u.y(), turn.y() * u.x() + turn.x() * u.y());
  }
}

}  // namespace sfgm
