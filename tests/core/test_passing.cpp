// People passing each other where there is room for one: a door, a narrow corridor
// (docs/MODEL.md, "People give way"). Each case is worked out by hand.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "core/sim/episode.hpp"
#include "core/sim/pedestrians.hpp"
#include "core/sim/world.hpp"

namespace sfgm {
namespace {

const double kDt = sfgm::EpisodeConfig{}.physics_step_s;

// A 20 m x 12 m hall split at x = 10 by a 0.16 m thick wall with a 1.0 m door at y = 5.5..6.5.
// The robot stands far off in a corner unless a test moves it; the partner beside it.
Scenario hall_with_door() {
  Scenario s;
  s.name = "door";
  s.bounds = {{0.0, 0.0}, {20.0, 12.0}};
  s.obstacles.push_back(BoxObstacle{{10.0, 2.75}, {0.08, 2.75}, 0.0});
  s.obstacles.push_back(BoxObstacle{{10.0, 9.25}, {0.08, 2.75}, 0.0});
  s.robot_start = {{19.0, 11.0}, 0.0};
  s.goal.position = {1.0, 1.0};
  s.partner.start = {17.5, 11.0};
  return s;
}

// A straight corridor along x, from y = 5.1 to 6.9 (1.8 m), 20 m long.
Scenario corridor() {
  Scenario s;
  s.name = "corridor";
  s.bounds = {{0.0, 0.0}, {20.0, 12.0}};
  s.obstacles.push_back(BoxObstacle{{10.0, 5.0}, {10.0, 0.1}, 0.0});
  s.obstacles.push_back(BoxObstacle{{10.0, 7.0}, {10.0, 0.1}, 0.0});
  s.robot_start = {{19.0, 11.0}, 0.0};
  s.goal.position = {1.0, 1.0};
  s.partner.start = {17.5, 11.0};
  return s;
}

PersonSpec walker(const Vec2& start, std::vector<Vec2> waypoints, double speed_mps) {
  PersonSpec p;
  p.name = "walker";
  p.kind = PersonKind::route;
  p.start = start;
  p.waypoints = std::move(waypoints);
  p.speed_mps = speed_mps;
  return p;
}

void step_crowd(World& world, Crowd& crowd, Mt19937_64& rng) {
  const std::vector<Vec2> v = crowd.update(world, kDt, rng);
  for (int i = 0; i < world.person_count(); ++i) world.command_person(i, v[static_cast<std::size_t>(i)]);
  world.command_robot(0.0, 0.0);
  world.command_partner({0.0, 0.0});
  world.step(kDt);
}

bool people_touched(const World& world) {
  for (const CollisionEvent& e : world.collisions())
    if (e.a.kind == BodyKind::person && e.b.kind == BodyKind::person) return true;
  return false;
}

TEST(DoorWalls, TheCornersOfA1mDoorNoLongerHoldBackASlowWalker) {
  // 0.2 m before the door plane (x = 9.92), on its centre line: each corner (9.92, 5.5) and
  // (9.92, 6.5) is d = sqrt(0.2^2 + 0.5^2) = 0.5385 m away and pushes 25 exp((0.25 - d)/0.08)
  // = 0.679 m/s^2 along (corner -> person); the y parts cancel, the x parts add up to
  // -2 x 0.679 x 0.2/0.5385 = -0.504 m/s^2. The goal term of a walker starting at 0.5 m/s is
  // v0 / tau = 1.0 m/s^2, so he gets through. (With the former 10 m/s^2 and 0.2 m it was
  // -1.755 m/s^2: the door held anyone slower than 0.88 m/s.)
  const Scenario s = hall_with_door();
  const Vec2 a = wall_repulsion(s, {9.72, 6.0}, 0.25, PedestrianModel{});
  EXPECT_NEAR(a.x(), -0.504, 0.002);
  EXPECT_NEAR(a.y(), 0.0, 1e-9);

  Scenario one = s;
  one.people.push_back(walker({7.0, 6.0}, {{13.0, 6.0}}, 0.5));
  World world(one);
  Crowd crowd(one);
  Mt19937_64 rng(1);
  // 6 m at 0.5 m/s is 12 s; allow a third more for the start and the slow-down in the door.
  while (world.time_s() < 16.0 && crowd.waypoint_index(0) == 0) step_crowd(world, crowd, rng);
  EXPECT_EQ(crowd.waypoint_index(0), 1) << "held at x = " << world.person(0).position.x();
}

TEST(GiveWay, TwoWalkersMeetingHeadOnInA1mDoorBothGetThrough) {
  // Both walk 8 m at 1 m/s through the door from opposite sides: alone each takes about 8 s.
  // They meet in the door; the second (the higher index) gives way after 1.5 s held, backs
  // off for 2.5 s, and then follows. So both are through well within 25 s, neither face-off
  // lasts more than a few seconds, and they never touch.
  Scenario s = hall_with_door();
  s.people.push_back(walker({6.0, 6.0}, {{14.0, 6.0}}, 1.0));
  s.people.push_back(walker({14.0, 6.0}, {{6.0, 6.0}}, 1.0));
  World world(s);
  Crowd crowd(s);
  Mt19937_64 rng(2);
  double face_off_s = 0.0, longest_face_off_s = 0.0;
  while (world.time_s() < 25.0 && (crowd.waypoint_index(0) == 0 || crowd.waypoint_index(1) == 0)) {
    step_crowd(world, crowd, rng);
    const bool both_held = world.person(0).velocity.norm() < 0.2 && world.person(1).velocity.norm() < 0.2 &&
                           (world.person(0).position - world.person(1).position).norm() < 1.5;
    face_off_s = both_held ? face_off_s + kDt : 0.0;
    longest_face_off_s = std::max(longest_face_off_s, face_off_s);
  }
  EXPECT_EQ(crowd.waypoint_index(0), 1);
  EXPECT_EQ(crowd.waypoint_index(1), 1);
  EXPECT_LT(world.time_s(), 25.0);
  EXPECT_LT(longest_face_off_s, 4.0);
  EXPECT_FALSE(people_touched(world));
}

TEST(GiveWay, AWalkerHeldByThePartnerInADoorBacksOffToHisRight) {
  // The partner stands just past the door wanting to come through (the robot is on the
  // walker's side, so the partner's way points at the walker); the walker, going east, is
  // held. People give the guided partner the right of way: after 1.5 s held he backs off
  // along (right - way)/|.| = (-1, -1)/sqrt(2) at 0.5 m/s for 2.5 s, so he ends up about
  // 0.8 m back (x) and to his right (y down), clear of the door.
  Scenario s = hall_with_door();
  s.robot_start = {{2.0, 11.0}, 0.0};
  s.partner.start = {10.55, 6.0};
  s.people.push_back(walker({8.0, 6.0}, {{14.0, 6.0}}, 1.0));
  World world(s);
  Crowd crowd(s);
  Mt19937_64 rng(3);
  double lowest_y = 6.0, farthest_x = 0.0;
  bool backed_off = false;
  while (world.time_s() < 12.0) {
    step_crowd(world, crowd, rng);
    const Vec2 p = world.person(0).position;
    farthest_x = std::max(farthest_x, p.x());
    if (farthest_x - p.x() > 0.5 && p.y() < 5.6) backed_off = true;
    lowest_y = std::min(lowest_y, p.y());
  }
  EXPECT_TRUE(backed_off) << "farthest x " << farthest_x << ", lowest y " << lowest_y;
  EXPECT_LT(farthest_x, 10.55 - 0.5) << "never reached the partner";
  for (const CollisionEvent& e : world.collisions())
    EXPECT_FALSE(e.a.kind == BodyKind::partner || e.b.kind == BodyKind::partner);
}

TEST(GiveWay, AWalkerStandingAtTheEndOfHisRouteStepsAsideInACorridor) {
  // Walker 0 has finished his route in the middle of a 1.8 m corridor; walker 1 comes along
  // it and cannot pass (0.65 m each side, less than his 0.5 m width plus clearance). Once he
  // has been held 1.5 s in front of him, walker 0 steps 0.8 m aside (to walker 1's left; the
  // wall holds him 0.25 m off it), which leaves 1.2 m: walker 1 gets through.
  Scenario s = corridor();
  s.people.push_back(walker({10.0, 6.0}, {{10.0, 6.0}}, 1.0));
  s.people.push_back(walker({4.0, 6.0}, {{16.0, 6.0}}, 1.0));
  World world(s);
  Crowd crowd(s);
  Mt19937_64 rng(4);
  // 12 m at 1 m/s, plus being held for 1.5 s and the stepping aside.
  while (world.time_s() < 25.0 && crowd.waypoint_index(1) == 0) step_crowd(world, crowd, rng);
  EXPECT_EQ(crowd.waypoint_index(1), 1) << "held at x = " << world.person(1).position.x();
  EXPECT_GT(world.person(0).position.y(), 6.3) << "stepped to walker 1's left";
  EXPECT_FALSE(people_touched(world));
}

TEST(Planning, TheGlobalPathGoesRoundAStandingPerson) {
  // A person of kind static stands on the straight line from start to goal: the planned path
  // keeps the P3DX's half diagonal (0.3 m) beyond his 0.25 m radius at every point.
  Scenario s = hall_with_door();
  s.obstacles.clear();
  s.robot_start = {{3.0, 6.0}, 0.0};
  s.partner.start = {1.5, 6.0};
  s.goal.position = {15.0, 6.0};
  PersonSpec p;
  p.name = "standing";
  p.kind = PersonKind::static_person;
  p.start = {9.0, 6.0};
  s.people.push_back(p);
  const Episode episode(s, 1);
  const std::vector<Vec2>& path = episode.planned_path().points;
  ASSERT_GE(path.size(), 3u);
  double closest = 1e9;
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    const Vec2 ab = path[i + 1] - path[i];
    const double t = std::clamp((p.start - path[i]).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
    closest = std::min(closest, (path[i] + t * ab - p.start).norm());
  }
  EXPECT_GT(closest, 0.25 + 0.3 - 0.05);
}

}  // namespace
}  // namespace sfgm
