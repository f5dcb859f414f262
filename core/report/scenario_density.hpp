#pragma once
// A scenario's crowd density, people per m^2 of free floor: the axis of the report's density
// figure and the tiers' first axis (docs/SCENARIO.md, "Tiers").
#include "core/base/scenario.hpp"

namespace sfgm {

// The free floor reachable from the robot's start, m^2: 0.1 m cells whose centre is more than
// 0.05 m from every obstacle (and outside every solid one), 4-connected to the start's cell, so
// a wall of zero thickness between two cells separates them. 0 if the start is not free.
double free_area_m2(const Scenario& scenario);
// The scenario's people (every kind; the partner is not one of them) over free_area_m2; 0 when
// there is no free floor.
double crowd_density_per_m2(const Scenario& scenario);

}  // namespace sfgm
