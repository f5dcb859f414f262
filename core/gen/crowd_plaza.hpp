#pragma once
// The workload of `sfgm bench --people-sweep` (README, "Crowds at scale"): an open square plaza
// of free walkers at a fixed density, with a few pillars, the robot, its partner and a goal
// 14 m ahead, drawn from a seed. The plaza grows with the crowd, so each person meets about
// as many others whatever its size, as in a real crowd of that density.
#include <cstdint>

#include "core/base/scenario.hpp"

namespace sfgm::generation {

struct CrowdPlazaSpec {
  int people = 100;
  double density_per_m2 = 0.1;  // between robot_sf's "high" (0.08) and its stress tests (0.12)
  std::uint64_t seed = 1;
};

Scenario crowd_plaza(const CrowdPlazaSpec& spec);

}  // namespace sfgm::generation
