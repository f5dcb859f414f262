// The robot module: force-to-motion mapping, heading PID, drive limits, and the reward
// assembly it feeds (hand-computed values).
#include <gtest/gtest.h>

#include <cmath>

#include "core/model/reward.hpp"
#include "core/sim/robot.hpp"
#include "tests/support/force_inputs.hpp"

namespace sfgm {
namespace {

using test::facing_east_goal_east;

TEST(MotionTarget, FastCommandSetsHeadingAndSpeed) {
  // v_d = (0.6, 0.6): well above the turn band, so the heading is the command's, 45 deg.
  const MotionTarget t = motion_target(facing_east_goal_east(), {0.6, 0.6});
  EXPECT_NEAR(t.speed_mps, std::hypot(0.6, 0.6), 1e-12);
  EXPECT_NEAR(t.heading_rad, kPi / 4.0, 1e-12);
}

TEST(MotionTarget, BackwardPartIsDroppedAndSlowCommandWaitsFacingE0) {
  // v_d = (-0.5, 0.1): the part back along e0 goes, leaving (0, 0.1): below 0.2 m/s, so
  // the robot waits (speed max(0, along) = 0) and at 0.1 m/s the heading target is e0.
  const MotionTarget t = motion_target(facing_east_goal_east(), {-0.5, 0.1});
  EXPECT_DOUBLE_EQ(t.speed_mps, 0.0);
  EXPECT_NEAR(t.heading_rad, 0.0, 1e-12);
}

TEST(MotionTarget, TurnBandBlendsHalfWayAtItsMiddle) {
  // v_command = (0, 0.2): 0.2 m/s is the middle of [0.1, 0.3], so half of the 90 deg turn.
  const MotionTarget t = motion_target(facing_east_goal_east(), {0.0, 0.2});
  EXPECT_NEAR(t.heading_rad, kPi / 4.0, 1e-12);
  EXPECT_NEAR(t.speed_mps, 0.2, 1e-12);  // not waiting: 0.2 is not below the waiting speed
}

TEST(HeadingPid, ProportionalIntegralAndDerivativeByHand) {
  SfgmParameters g;
  g.kp = 2.0;
  g.ki = 0.5;
  g.kd = 0.1;
  HeadingPid pid;
  // First decision: no derivative; integral 0.2 * 0.1 = 0.02.
  EXPECT_NEAR(pid.turn_rps(0.2, g, 0.1), 2.0 * 0.2 + 0.5 * 0.02, 1e-12);
  // Second: integral 0.02 + 0.01 = 0.03, derivative (0.1 - 0.2) / 0.1 = -1.
  EXPECT_NEAR(pid.turn_rps(0.1, g, 0.1), 2.0 * 0.1 + 0.5 * 0.03 + 0.1 * -1.0, 1e-12);
}

TEST(HeadingPid, IntegralIsClampedAtOneRadianSecond) {
  SfgmParameters g;
  g.ki = 1.0;
  HeadingPid pid;
  double turn = 0.0;
  for (int i = 0; i < 100; ++i) turn = pid.turn_rps(3.0, g, 0.1);  // 0.3 rad s per decision
  EXPECT_NEAR(turn, 1.0, 1e-12);
}

TEST(RobotDrive, CommandRespectsTheP3dxLimits) {
  SfgmParameters g;
  g.kp = 100.0;  // saturates the turn rate
  RobotDrive drive(RobotSpec{}, DriveConfig{false, 0.03});
  const RobotCommand c = drive.command(facing_east_goal_east(), LrfScan{}, {0.0, 3.0}, g, 0.1);
  EXPECT_NEAR(c.turn_rps, 300.0 * kPi / 180.0, 1e-12);  // the P3DX's 300 deg/s
  // Heading error 90 deg: cos = 0, so no forward speed while turning round.
  EXPECT_NEAR(c.forward_mps, 0.0, 1e-12);
}

TEST(DecisionReward, AddsTurnLagAndTerminalTerms) {
  StateFeatures f;
  ForceBreakdown forces;
  DecisionAftermath after;
  after.robot_heading_rad = 0.0;
  after.goal_direction_rad = 0.0;        // r_theta = 11 - 10 = 1
  after.turn_rps = 120.0 * kPi / 180.0;  // half-way from 90 to 150 deg/s: r_turn = -5
  after.partner_distance_before_m = 2.7;
  after.partner_distance_after_m = 2.725;  // 2.5 cm beyond the far edge: r_lag = -5
  after.end = DecisionEnd::success;
  const RewardTerms r = decision_reward(f, forces, after);
  EXPECT_NEAR(r.r_theta, 1.0, 1e-12);
  EXPECT_NEAR(r.r_turn, -5.0, 1e-9);
  EXPECT_NEAR(r.r_lag, -5.0, 1e-9);
  EXPECT_DOUBLE_EQ(r.r_success, kSuccessReward);
  after.end = DecisionEnd::failure;
  EXPECT_DOUBLE_EQ(decision_reward(f, forces, after).r_success, kFailureReward);
  after.end = DecisionEnd::none;
  EXPECT_DOUBLE_EQ(decision_reward(f, forces, after).r_success, 0.0);
}

}  // namespace
}  // namespace sfgm
