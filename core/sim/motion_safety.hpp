#pragma once
// A guard on the commanded motion, as a real base controller has one: before a decision's
// (forward speed, turn rate) is sent, the robot's footprint is swept along it over the
// decision period and checked against the obstacle points the LRF sees. A command that would
// put the footprint on a seen point is scaled down (turn first, then speed). Only what the
// sensor sees is used: the 120 deg blind sector behind a URG-04LX stays blind.
#include <vector>

#include "core/base/vec2.hpp"
#include "core/model/lrf.hpp"
#include "core/model/scan_hits.hpp"
#include "core/sim/robot_spec.hpp"

namespace sfgm {

struct Footprint {
  double length_m = RobotSpec{}.length_m;
  double width_m = RobotSpec{}.width_m;
  double margin_m = 0.03;  // kept clear around the box
};

struct SafeCommand {
  double forward_mps = 0.0;
  double turn_rps = 0.0;
  bool limited = false;  // the command was scaled down
};

// Points (world frame) of obstacle hits within `reach_m` of the robot's centre.
std::vector<Vec2> nearby_obstacle_points(const LrfScan& scan, const Vec2& robot_position, double reach_m);
// The same points, in the same order, from the scan's obstacle hits seen from the robot: only
// the hits whose bound leaves them within the reach get their exact point.
std::vector<Vec2> nearby_obstacle_points(const LrfScan& scan, const ScanHits& hits, double reach_m);

// Distance from the footprint's box (no margin) at `pose` to the nearest of `points`:
// negative inside the box; +infinity without points.
double footprint_clearance(const Pose& pose, const Footprint& footprint, const std::vector<Vec2>& points);

// The first of (v, w), (v, w/2), (v, 0), (v/2, 0), (0, w), (0, w/2), (0, 0) whose sweep over
// `period_s` (poses at a quarter, half, three quarters and the end of the arc) keeps the
// clearance at least the margin, or, when the robot is already closer than that, does not
// reduce it; (0, 0) when none does. So the guard never traps a robot that is already close:
// moving away is always allowed.
// The radius around the robot's centre that the footprint can sweep over `period_s` at
// `forward_mps` (half diagonal, margin, the arc's length): guard_motion leaves a command alone
// when no point is within it.
double guard_sweep_radius_m(const Footprint& footprint, double forward_mps, double period_s);

SafeCommand guard_motion(const Pose& pose, double forward_mps, double turn_rps, double period_s,
                         const Footprint& footprint, const std::vector<Vec2>& points);

}  // namespace sfgm
