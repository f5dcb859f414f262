#pragma once
// What became of the guiding task in one trial, beyond the status: whether the robot and the
// partner arrived, the failure cause, and the time another person's body was inside the
// robot's personal space measured edge to edge.
#include <string>
#include <vector>

#include "core/sim/trajectory.hpp"

namespace sfgm {

struct GuideOutcome {
  bool robot_arrived = false;
  bool partner_arrived = false;
  // "" on success; else collision, partner_lost, left_behind (robot at the goal, partner not
  // arrived when time ran out), deadlock (timeout, robot moved < 0.5 m in its last 10 s),
  // timeout (the rest).
  std::string failure_cause;
  double personal_edge_time_s = 0.0;  // time any person's edge is within 1.2 m of the robot's box
};

// Distance from p to the robot's box (0.455 x 0.381 m, P3DX) at `robot`; 0 inside.
double distance_to_robot_box(const AgentState& robot, const Vec2& p, double length_m = 0.455, double width_m = 0.381);

GuideOutcome guide_outcome(const Trajectory& t, double personal_m = 1.2);

}  // namespace sfgm
