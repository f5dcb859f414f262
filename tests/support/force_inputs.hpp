#pragma once
// Force inputs built in code for the motion and guide tests.
#include "core/model/forces.hpp"

namespace sfgm::test {

// The robot at the origin facing +x (east), the goal 5 m ahead; nothing else around.
inline ForceInputs facing_east_goal_east() {
  ForceInputs in;
  in.robot = {{0.0, 0.0}, 0.0};
  in.goal = {5.0, 0.0};
  return in;
}

}  // namespace sfgm::test
