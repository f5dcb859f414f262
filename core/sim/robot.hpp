#pragma once
// The robot's drive: from the velocity the guiding force asks for to the (forward speed,
// turn rate) command sent to the P3DX. Three stages, in this order:
//   1. force to motion (docs/MODEL.md, "force to motion"): the waiting rule and the turn band
//      give a target speed and heading;
//   2. the PID of Sec. III on the heading error (gains kp, ki, kd are learned parameters);
//   3. the motion guard (motion_safety.hpp) against driving onto what the LRF sees.
#include "core/model/forces.hpp"
#include "core/model/lrf.hpp"
#include "core/model/parameters.hpp"
#include "core/model/scan_hits.hpp"
#include "core/sim/robot_spec.hpp"

namespace sfgm {

// What the force-to-motion mapping asks of the drive.
struct MotionTarget {
  double speed_mps = 0.0;    // desired forward speed, >= 0
  double heading_rad = 0.0;  // desired heading
};

// A guide robot waits facing its way; it never turns round to walk back to the partner. So
// the part of v_d pointing back along e0 is dropped (only its sideways part steers); below
// the waiting speed (0.2 m/s) the robot only creeps forward, and the heading target turns
// from e0 to the command's direction as the command speeds up through [0.1, 0.3] m/s.
//
// What the guide knows of its partner and its goal (docs/MODEL.md, "waiting for the partner"):
// the coordination part of v_d acts only along the path (its sideways part turned the robot
// into the inner wall of a turn while it waited), the forward speed falls to zero as the
// partner falls behind from slow_m to stop_m (no creeping away from a partner who stopped),
// and at the goal the robot stands and waits for him, as it does wherever he is out of its
// sight behind an obstacle.
struct GuideContext {
  double partner_distance_m = 0.0;
  Vec2 coordination_velocity{0.0, 0.0};  // F_coord / c, the partner's share of v_d
  bool at_goal = false;
  double slow_m = 3.0;
  double stop_m = 4.0;
  bool partner_hidden = false;  // out of sight behind an obstacle: the guide waits for him
  bool giving_way = false;      // before a narrow passage somebody comes through: it waits
};
MotionTarget motion_target(const ForceInputs& in, const Vec2& v_desired, const GuideContext& guide = {});

// The PID on the heading error, with an integral clamp (1 rad s) against wind-up while the
// robot turns in place or waits. No derivative on the first decision.
class HeadingPid {
 public:
  double turn_rps(double error_rad, const SfgmParameters& gains, double period_s);

 private:
  double integral_ = 0.0;
  double previous_error_rad_ = 0.0;
  bool has_previous_error_ = false;
};

struct RobotCommand {
  double forward_mps = 0.0;
  double turn_rps = 0.0;
};

struct DriveConfig {
  bool guard_motion = true;      // scale down a command that would sweep onto a seen point
  double guard_margin_m = 0.03;  // kept clear around the footprint
};

// One robot's drive: holds the PID's state across decisions.
class RobotDrive {
 public:
  explicit RobotDrive(RobotSpec spec = {}, DriveConfig config = {}) : spec_(spec), config_(config) {}

  // The command for one decision of `period_s`: target -> PID -> limits -> guard. `hits`, when
  // given, holds the scan's obstacle hits seen from in.robot (the guard then finds the points
  // near the footprint without the trigonometry of the far ones; the same points).
  RobotCommand command(const ForceInputs& in, const LrfScan& scan, const Vec2& v_desired, const SfgmParameters& gains,
                       double period_s, const GuideContext& guide = {}, const ScanHits* hits = nullptr);

  const RobotSpec& spec() const { return spec_; }

 private:
  RobotSpec spec_;
  DriveConfig config_;
  HeadingPid pid_;
};

}  // namespace sfgm
