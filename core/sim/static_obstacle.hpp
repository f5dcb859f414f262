#pragma once
// h of eq. (5)-(7): which point of the LRF scan the static obstacle force acts from.
#include <optional>

#include "core/base/vec2.hpp"
#include "core/model/forces.hpp"
#include "core/model/lrf.hpp"
#include "core/model/scan_hits.hpp"

namespace sfgm {

// The obstacle hit that reaches furthest into the interaction ellipse (the largest
// r_R(phi) - d, docs/MODEL.md "which obstacle"; only hits within `reach_range_m` of the sensor
// are tried), or the nearest hit when none reaches in; none without obstacle hits. Ties go to
// the lower beam. `hits` holds `scan`'s obstacle hits seen from the robot: the exact point is computed only for
// the beams its bounds cannot rule out, and the answer is the exact loop's, bit for bit.
std::optional<Vec2> closest_static_point(const LrfScan& scan, const ScanHits& hits, const RobotConstants& c,
                                         double reach_range_m);

}  // namespace sfgm
