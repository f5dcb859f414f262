#pragma once
// Small scenarios built in code for the core tests.
#include "core/base/scenario.hpp"

namespace sfgm::test {

// An empty 20 x 4 m corridor along +x; robot at x = 2 heading +x, goal at x = 16.
inline Scenario corridor(double length_m = 20.0) {
  Scenario s;
  s.name = "corridor";
  s.bounds = {{0.0, 0.0}, {length_m, 4.0}};
  s.obstacles.push_back(WallObstacle{{{0.0, 0.0}, {length_m, 0.0}}, false});
  s.obstacles.push_back(WallObstacle{{{0.0, 4.0}, {length_m, 4.0}}, false});
  s.robot_start = {{2.0, 2.0}, 0.0};
  s.goal = {{length_m - 4.0, 2.0}, 0.5};
  s.partner.start = {0.5, 2.0};
  s.time_limit_s = 60.0;
  s.seed = 7;
  return s;
}

}  // namespace sfgm::test
