#pragma once
// x5 of eq. (16), Fig. 3e: the closest obstacle hit of the LRF scan in each static zone.
#include <array>

#include "core/base/vec2.hpp"
#include "core/model/lrf.hpp"
#include "core/model/scan_hits.hpp"

namespace sfgm {

struct StateGeometry;

// For each zone s0..s4, the least distance from the robot's centre of the obstacle hits in it
// (+inf where none is). `hits` holds `scan`'s obstacle hits seen from the robot: a hit's exact point is computed
// only where its bounds leave its zone or its rank in the zone open, so the distances are
// those of the loop over every exact hit point, bit for bit.
std::array<double, 5> static_zone_hits(const LrfScan& scan, const ScanHits& hits, const StateGeometry& g);

}  // namespace sfgm
