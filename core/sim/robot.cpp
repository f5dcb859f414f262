#include "core/sim/robot.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/sim/motion_safety.hpp"

namespace sfgm {
namespace {

// PID integral clamp (rad s): stops wind-up while the robot turns in place or waits.
constexpr double kIntegralLimit = 1.0;
// Below this desired speed the robot is waiting: it keeps facing along the path and only
// creeps forward, so small sideways residues of the forces cannot spin it on the spot.
constexpr double kWaitSpeed_mps = 0.2;
// Band of command speeds over which the heading target turns from e0 to the command.
constexpr double kTurnBandLow_mps = 0.1;
constexpr double kTurnBandHigh_mps = 0.3;
// Reach of the guard's obstacle points: the footprint's half diagonal (0.30 m), the margin
// and a decision's travel at the P3DX's top speed (0.12 m), with room to spare.
constexpr double kGuardReach_m = 0.6;

}  // namespace

MotionTarget motion_target(const ForceInputs& in, const Vec2& v_asked, const GuideContext& guide) {
  const double heading = in.robot.heading_rad;
  if (guide.at_goal) return {0.0, heading};  // stands at the goal and waits for the partner
  const Vec2 e0_vec = in.goal - in.robot.position;
  const Vec2 e0 = e0_vec.norm() > 1e-9 ? Vec2(e0_vec.normalized()) : unit_from_angle(heading);
  // The partner slows or holds the guide along its way; he does not steer it.
  const Vec2 coord = guide.coordination_velocity;
  const Vec2 v_desired = v_asked - (coord - coord.dot(e0) * e0);
  const double along = v_desired.dot(e0);
  const Vec2 v_command = along >= 0.0 ? v_desired : Vec2(v_desired - along * e0);
  const bool waiting = v_command.norm() < kWaitSpeed_mps;
  MotionTarget target;
  target.speed_mps = waiting ? std::max(0.0, along) : v_command.norm();
  // Continuous in the command speed, so a command hovering about the waiting speed does not
  // flip the target between e0 and the command (docs/MODEL.md, item 8).
  const double towards_command =
      std::clamp((v_command.norm() - kTurnBandLow_mps) / (kTurnBandHigh_mps - kTurnBandLow_mps), 0.0, 1.0);
  target.heading_rad = angle_of(e0) + towards_command * wrap_angle(angle_of(v_command) - angle_of(e0));
  // "The robot will stop or wait when the target partner left behind" (Sec. III-B).
  if (guide.stop_m > guide.slow_m)
    target.speed_mps *= std::clamp((guide.stop_m - guide.partner_distance_m) / (guide.stop_m - guide.slow_m), 0.0, 1.0);
  if (guide.partner_hidden) target.speed_mps = 0.0;  // he comes round into view on the trail
  if (guide.giving_way) target.speed_mps = 0.0;      // until nobody comes the other way
  return target;
}

double HeadingPid::turn_rps(double error_rad, const SfgmParameters& gains, double period_s) {
  integral_ = std::clamp(integral_ + error_rad * period_s, -kIntegralLimit, kIntegralLimit);
  const double derivative = has_previous_error_ ? wrap_angle(error_rad - previous_error_rad_) / period_s : 0.0;
  previous_error_rad_ = error_rad;
  has_previous_error_ = true;
  return gains.kp * error_rad + gains.ki * integral_ + gains.kd * derivative;
}

RobotCommand RobotDrive::command(const ForceInputs& in, const LrfScan& scan, const Vec2& v_desired,
                                 const SfgmParameters& gains, double period_s, const GuideContext& guide,
                                 const ScanHits* hits) {
  const MotionTarget target = motion_target(in, v_desired, guide);
  const double error = wrap_angle(target.heading_rad - in.robot.heading_rad);
  RobotCommand c;
  c.turn_rps = std::clamp(pid_.turn_rps(error, gains, period_s), -spec_.max_turn_rps, spec_.max_turn_rps);
  // Forward speed follows the target speed, reduced while the heading is off.
  c.forward_mps = std::clamp(target.speed_mps * std::max(0.0, std::cos(error)), 0.0, spec_.max_forward_mps);
  if (config_.guard_motion) {
    const Footprint footprint{spec_.length_m, spec_.width_m, config_.guard_margin_m};
    const bool prepared = hits && hits->robot().position == in.robot.position;
    // With every obstacle hit beyond the sweep radius (the prepared hits' least distance, less
    // their tolerance and a slack far above the rounding) the guard leaves the command alone:
    // the points need not be made.
    if (prepared && std::sqrt(hits->least_distance2_m2()) - hits->tolerance_m() - 1e-8 >
                        guard_sweep_radius_m(footprint, c.forward_mps, period_s))
      return c;
    const std::vector<Vec2> points = prepared ? nearby_obstacle_points(scan, *hits, kGuardReach_m)
                                              : nearby_obstacle_points(scan, in.robot.position, kGuardReach_m);
    const SafeCommand safe = guard_motion(in.robot, c.forward_mps, c.turn_rps, period_s, footprint, points);
    c.forward_mps = safe.forward_mps;
    c.turn_rps = safe.turn_rps;
  }
  return c;
}

}  // namespace sfgm
