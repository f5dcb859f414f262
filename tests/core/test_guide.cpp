// The guide's task in the buildings people draw (docs/MODEL.md, "Waiting, following,
// choosing, arriving"): each rule checked on a situation worked out by hand.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/learn/guide_outcome.hpp"
#include "core/model/forces.hpp"
#include "core/sim/episode.hpp"
#include "core/sim/obstacle_geometry.hpp"
#include "core/sim/partner.hpp"
#include "core/sim/robot.hpp"
#include "core/sim/world.hpp"
#include "tests/support/force_inputs.hpp"

namespace sfgm {
namespace {

using test::facing_east_goal_east;

TEST(GuideWaits, ForwardSpeedFallsToZeroAsThePartnerFallsBehind) {
  GuideContext g;  // slow from 3 m, stop at 4 m
  g.partner_distance_m = 2.0;
  EXPECT_NEAR(motion_target(facing_east_goal_east(), {0.6, 0.0}, g).speed_mps, 0.6, 1e-12);
  g.partner_distance_m = 3.5;  // half way through the band: 0.6 x 0.5
  EXPECT_NEAR(motion_target(facing_east_goal_east(), {0.6, 0.0}, g).speed_mps, 0.3, 1e-12);
  // The creep of the old rule: a waiting command of 0.1 m/s along e0 with the partner at 4.5 m.
  g.partner_distance_m = 4.5;
  EXPECT_EQ(motion_target(facing_east_goal_east(), {0.1, 0.0}, g).speed_mps, 0.0);
  EXPECT_NEAR(motion_target(facing_east_goal_east(), {0.1, 0.0}).speed_mps, 0.1, 1e-12);  // without context
}

TEST(GuideWaits, PartnerPullDoesNotSteerTheRobot) {
  // v_d = (0.6, 0.3) of which (0, 0.3) is the partner's (a partner behind the corner, to the
  // left): only (0.6, 0) is left, so the robot keeps heading along e0 at 0.6 m/s.
  GuideContext g;
  g.partner_distance_m = 2.0;
  g.coordination_velocity = {-0.2, 0.3};  // the along-path part (-0.2) stays in v_d
  const MotionTarget t = motion_target(facing_east_goal_east(), {0.6, 0.3}, g);
  EXPECT_NEAR(t.heading_rad, 0.0, 1e-12);
  EXPECT_NEAR(t.speed_mps, 0.6, 1e-12);
}

TEST(GuideWaits, StandsAtTheGoal) {
  GuideContext g;
  g.at_goal = true;
  ForceInputs in = facing_east_goal_east();
  in.robot.heading_rad = 0.4;
  const MotionTarget t = motion_target(in, {0.8, 0.0}, g);
  EXPECT_EQ(t.speed_mps, 0.0);
  EXPECT_EQ(t.heading_rad, 0.4);
}

Scenario room() {
  Scenario s;
  s.name = "room";
  s.bounds = {{0.0, 0.0}, {10.0, 10.0}};
  s.robot_start = {{5.0, 5.0}, 0.0};
  s.goal.position = {5.0, 2.0};
  s.partner.start = {3.5, 5.0};
  s.lrf.noise_stddev_m = 0.0;
  s.people.clear();
  return s;
}

TEST(ObstacleChoice, TheWallAheadInsideTheEllipseWinsOverTheNearerOneBeside) {
  // A wall 0.8 m to the left (outside the 0.7 m minor reach: r - d = -0.1) and one 1.2 m
  // ahead (inside the 1.8 m major reach: r - d = 0.6). The nearest would give no force.
  Scenario s = room();
  s.obstacles.push_back(WallObstacle{{{3.0, 5.8}, {8.0, 5.8}}, false});
  s.obstacles.push_back(WallObstacle{{{6.2, 3.0}, {6.2, 5.6}}, false});
  Episode e(s, 1);
  const ForceInputs& in = e.observation().force_inputs;
  ASSERT_TRUE(in.closest_static_point.has_value());
  EXPECT_NEAR(in.closest_static_point->x(), 6.2, 1e-3);
  EXPECT_NEAR(in.closest_static_point->y(), 5.0, 0.02);  // one beam is 0.35 deg: 7 mm at 1 m
  const ForceBreakdown f = evaluate_forces(in, parameters_from_levels(mid_levels()));
  EXPECT_TRUE(f.h_active);
  EXPECT_NEAR(f.d_R_h, 1.2, 0.01);
  // Pushes back from the wall ahead, eq. (5)-(7) at the mid levels (k_h = 13/25 x 20 = 10.4 N,
  // psi_h = 13/25 x 3.6 = 1.872 m), phi = 0 (r = 1.8 m, omega = 1), d = 1.2 m:
  // 10.4 exp(0.6 / 1.872) + 10.4 x 0.6 = 14.33 + 6.24 = 20.57 N; 0.3 N allows for the beam's 7 mm.
  EXPECT_NEAR(f.F_h.x(), -20.57, 0.3);
}

TEST(Success, NeedsThePartnerWithinReachAndInSight) {
  // The robot starts on the goal. The partner 1.5 m away in the open: success at once.
  Scenario s = room();
  s.goal.position = s.robot_start.position;
  {
    Episode e(s, 1);
    e.step(Decision::of_levels(mid_levels()));
    EXPECT_EQ(e.status(), EpisodeStatus::success);
    EXPECT_TRUE(e.trajectory().robot_arrived);
    EXPECT_TRUE(e.trajectory().partner_arrived);
  }
  // The same with a wall between them: the robot waits at the goal; not a success.
  s.obstacles.push_back(WallObstacle{{{4.3, 3.0}, {4.3, 7.0}}, false});
  Episode e(s, 1);
  for (int k = 0; k < 5; ++k) e.step(Decision::of_levels(mid_levels()));
  EXPECT_EQ(e.status(), EpisodeStatus::running);
  EXPECT_TRUE(e.trajectory().robot_arrived);
  EXPECT_FALSE(e.trajectory().partner_arrived);
  EXPECT_NEAR((e.world().robot().position - s.goal.position).norm(), 0.0, 0.01);  // it stood still
}

TEST(Success, LineOfSightCrossesNoOutline) {
  const std::vector<Obstacle> walls{WallObstacle{{{1.0, -1.0}, {1.0, 1.0}}, false}, CircleObstacle{{5.0, 0.0}, 0.5}};
  EXPECT_FALSE(line_of_sight(walls, {0.0, 0.0}, {2.0, 0.0}));
  EXPECT_TRUE(line_of_sight(walls, {0.0, 2.0}, {2.0, 2.0}));
  EXPECT_FALSE(line_of_sight(walls, {3.0, 0.0}, {7.0, 0.0}));
  EXPECT_TRUE(line_of_sight(walls, {3.0, 1.0}, {7.0, 1.0}));
}

TEST(PartnerFollows, IsNotPushedBackAlongTheTrail) {
  // Walking backwards at 0.7 m/s (as an oncoming crowd pushed him), with the robot 5 m ahead:
  // one episode step (dt = 0.05 s) of the goal term alone would leave -0.7 + dt (v_d + 0.7) / 0.5
  // < 0 (v_d is at most 0.75 m/s: -0.555 m/s); he holds his ground instead.
  const double dt = EpisodeConfig{}.physics_step_s;
  Scenario s = room();
  s.robot_start = {{9.0, 5.0}, 0.0};
  s.partner.start = {4.0, 5.0};
  World world(s);
  Mt19937_64 rng(4);
  Partner partner(s, rng);
  world.command_partner({-0.7, 0.0});
  world.step(dt);
  const Vec2 v = partner.update(world, dt, rng);
  EXPECT_GE(v.x(), -1e-12);
}

TEST(Outcome, PersonalSpaceFromBodyEdges) {
  AgentState robot;
  robot.position = {0.0, 0.0};
  robot.heading_rad = 0.0;
  // Straight ahead: the box's front is 0.2275 m from the centre.
  EXPECT_NEAR(distance_to_robot_box(robot, {1.0, 0.0}), 1.0 - 0.2275, 1e-12);
  // Beside: the side is 0.1905 m off.
  EXPECT_NEAR(distance_to_robot_box(robot, {0.0, -1.0}), 1.0 - 0.1905, 1e-12);
  EXPECT_EQ(distance_to_robot_box(robot, {0.1, 0.1}), 0.0);
  // A person (r = 0.25) whose centre is 1.6 m ahead: edge to edge 1.6 - 0.2275 - 0.25 = 1.1225
  // < 1.2, so inside the personal space; centre to centre (1.6 m) would say outside.
  Trajectory t;
  t.status = EpisodeStatus::timeout;
  for (int i = 0; i < 11; ++i) {
    Frame f;
    f.time_s = 0.1 * i;
    f.robot = robot;
    AgentState p;
    p.position = {1.6, 0.0};
    f.people.push_back(p);
    t.frames.push_back(f);
  }
  const GuideOutcome o = guide_outcome(t);
  EXPECT_NEAR(o.personal_edge_time_s, 1.0, 1e-9);  // 10 intervals, the last frame is a place
  EXPECT_EQ(o.failure_cause, "timeout");           // 1 s is too short to call it a deadlock
}

TEST(GuideWaits, NeverEndsFarFromAPartnerWhoStands) {
  // A partner who (nearly) stands - speeds drawn in [0, 0.01] m/s - 1.8 m behind the robot,
  // the goal 15 m ahead: over 30 s and several seeds the robot stops by 4 m and never ends
  // more than 4 m from him (a little momentum over the band is allowed while moving).
  Scenario s = room();
  s.bounds = {{0.0, 0.0}, {20.0, 10.0}};
  s.robot_start = {{3.3, 5.0}, 0.0};
  s.partner.start = {1.5, 5.0};
  s.partner.max_speed_mps = 0.01;
  s.goal.position = {18.3, 5.0};
  s.time_limit_s = 30.0;
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const Trajectory t = run_fixed_episode(s, seed, parameters_from_levels(mid_levels()));
    double farthest = 0.0;
    for (const Frame& f : t.frames) farthest = std::max(farthest, (f.robot.position - f.partner.position).norm());
    EXPECT_LE(farthest, 4.1) << "seed " << seed;
    EXPECT_LE((t.frames.back().robot.position - t.frames.back().partner.position).norm(), 4.0) << "seed " << seed;
    EXPECT_NE(t.status, EpisodeStatus::partner_lost);
  }
}

}  // namespace
}  // namespace sfgm
