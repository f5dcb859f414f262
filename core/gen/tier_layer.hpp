#pragma once
// What a tier adds on top of a family's draw (core/gen/tiers.hpp): walkers up to the tier's
// density, their speeds and reactions, the partner's behaviour and the LRF noise. Internal to
// core/gen.
#include "core/gen/generator_parts.hpp"
#include "core/gen/tiers.hpp"

namespace sfgm::generation {

// The area of free floor reachable from the robot's start, m^2: 0.1 m cells whose centre is
// more than 0.05 m from every obstacle, 4-connected to the start's cell (so a zero-thickness
// wall between two cells separates them).
struct FreeFloor {
  std::vector<Vec2> cells;  // centres of the reachable cells
  double area_m2() const { return 0.01 * static_cast<double>(cells.size()); }
};
FreeFloor free_floor(const Scenario& s);

// Nothing for easy: the family's draw as it always was.
void apply_tier(Scenario& s, Draw& d, const TierSpec& tier);

}  // namespace sfgm::generation
