// The benchmark's measures (core/learn/measures.hpp) on hand-made trajectories whose values
// are worked out by hand in each test, and the people's side (giving way, their route ends
// alone) in small worlds.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "core/learn/measures.hpp"
#include "core/learn/metrics.hpp"
#include "core/sim/crowd_alone.hpp"
#include "core/sim/episode.hpp"
#include "core/sim/pedestrians.hpp"
#include "core/sim/world.hpp"

namespace sfgm {
namespace {

constexpr double kDt = 0.1;
constexpr double kInf = std::numeric_limits<double>::infinity();

Trajectory make_trajectory(std::size_t frames) {
  Trajectory t;
  t.decision_period_s = kDt;
  t.frames.resize(frames);
  for (std::size_t i = 0; i < frames; ++i) {
    t.frames[i].index = static_cast<int>(i);
    t.frames[i].time_s = kDt * static_cast<double>(i);
    t.frames[i].partner.position = {0.0, -2.0};
  }
  return t;
}

AgentState person_at(const Vec2& p, const Vec2& v = {0.0, 0.0}, double radius_m = 0.25) {
  AgentState a;
  a.position = p;
  a.velocity = v;
  a.radius_m = radius_m;
  return a;
}

TEST(Spl, PlannedOverTheLongerOfPathAndPlanTimesSuccess) {
  EXPECT_NEAR(spl(true, 12.0, 10.0), 10.0 / 12.0, 1e-15);
  EXPECT_DOUBLE_EQ(spl(true, 9.5, 10.0), 1.0);  // stopped inside the goal's radius: no bonus
  EXPECT_DOUBLE_EQ(spl(false, 10.0, 10.0), 0.0);
  EXPECT_DOUBLE_EQ(spl(true, 0.0, 0.0), 0.0);

  // Through compute_metrics: 5 m driven in 0.1 m steps on a 4 m plan.
  Trajectory t = make_trajectory(51);
  for (std::size_t i = 0; i < 51; ++i) t.frames[i].robot.position = {0.1 * static_cast<double>(i), 0.0};
  t.status = EpisodeStatus::success;
  t.end_time_s = 5.0;
  t.planned_path_m = 4.0;
  t.partner_top_speed_mps = 0.5;
  const EpisodeMetrics m = compute_metrics(t);
  EXPECT_NEAR(m.spl, 0.8, 1e-12);
  // time_ratio: 5 s against 4 m at the partner's 0.5 m/s, 8 s.
  EXPECT_NEAR(m.time_ratio, 5.0 / 8.0, 1e-12);
  EXPECT_DOUBLE_EQ(m.planned_path_m, 4.0);
}

TEST(TimeRatio, TimeOverThePlannedPathAtThePartnersTopSpeed) {
  EXPECT_NEAR(time_ratio(20.0, 10.0, 0.75), 20.0 / (10.0 / 0.75), 1e-12);  // 1.5
  EXPECT_DOUBLE_EQ(time_ratio(20.0, 0.0, 0.75), 0.0);
  EXPECT_DOUBLE_EQ(time_ratio(20.0, 10.0, 0.0), 0.0);
}

TEST(TimeToCollision, DiscsAtConstantVelocities) {
  // Head on: a 0.5 m sum of radii, 5 m apart at 1 m/s: 4.5 s.
  EXPECT_NEAR(time_to_collision_s({5.0, 0.0}, {-1.0, 0.0}, 0.5), 4.5, 1e-12);
  // 0.4 m to the side: they touch when x = sqrt(0.5^2 - 0.4^2) = 0.3, after 4.7 s.
  EXPECT_NEAR(time_to_collision_s({5.0, 0.4}, {-1.0, 0.0}, 0.5), 4.7, 1e-12);
  // 0.6 m to the side passes clear; moving apart or at rest never meets; overlapping is 0.
  EXPECT_TRUE(std::isinf(time_to_collision_s({5.0, 0.6}, {-1.0, 0.0}, 0.5)));
  EXPECT_TRUE(std::isinf(time_to_collision_s({5.0, 0.0}, {1.0, 0.0}, 0.5)));
  EXPECT_TRUE(std::isinf(time_to_collision_s({5.0, 0.0}, {0.0, 0.0}, 0.5)));
  EXPECT_DOUBLE_EQ(time_to_collision_s({0.3, 0.0}, {1.0, 0.0}, 0.5), 0.0);
}

TEST(TimeToCollision, TheLeastOverFramesAndPeopleCappedAtTenSeconds) {
  Trajectory t = make_trajectory(3);
  for (Frame& f : t.frames) f.robot.radius_m = 0.3;
  EXPECT_DOUBLE_EQ(min_ttc_s(t), 10.0);  // no people: the cap
  // Frame 0: a walker 5 m ahead coming at 1 m/s (radii 0.3 + 0.2): 4.5 s; one walking away.
  t.frames[0].people = {person_at({5.0, 0.0}, {-1.0, 0.0}, 0.2), person_at({2.0, 0.0}, {1.0, 0.0})};
  EXPECT_NEAR(min_ttc_s(t), 4.5, 1e-12);
  // Frame 2: the robot drives at 1 m/s at a standing person 3 m ahead: 2.5 s, the least.
  t.frames[2].robot.velocity = {1.0, 0.0};
  t.frames[2].people = {person_at({3.0, 0.0}, {0.0, 0.0}, 0.2), person_at({0.0, 30.0}, {0.0, -1.0})};
  EXPECT_NEAR(min_ttc_s(t), 2.5, 1e-12);
  EXPECT_NEAR(compute_metrics(t).min_ttc_s, 2.5, 1e-12);
  // Far approaches count only up to the cap: 29.45 s away is reported as 10.
  t.frames[0].people.clear();
  t.frames[2].people = {person_at({0.0, 30.0}, {0.0, -1.0})};
  EXPECT_DOUBLE_EQ(min_ttc_s(t), 10.0);
}

// The robot (heading 0, box 0.455 x 0.381 m) at the origin; one person walks past along
// y = 0.6 from x = -2 to 2 in 0.1 m steps, then back. His edge is within 0.2 m of the box when
// hypot(max(0, |x| - 0.2275), 0.6 - 0.1905) - 0.25 < 0.2, i.e. |x| < 0.2275 + sqrt(0.45^2 -
// 0.4095^2) = 0.414: frames x = -0.4 .. 0.4 of each pass. Another person stays 1 m off.
Trajectory passes_along_y(double y, int passes) {
  std::vector<double> xs;
  for (int p = 0; p < passes; ++p)
    for (int i = 0; i <= 40; ++i) xs.push_back(p % 2 == 0 ? -2.0 + 0.1 * i : 2.0 - 0.1 * i);
  Trajectory t = make_trajectory(xs.size());
  for (std::size_t i = 0; i < xs.size(); ++i) t.frames[i].people = {person_at({xs[i], y}), person_at({0.0, -1.5})};
  return t;
}

TEST(NearMisses, OneForEveryEntryIntoTheBandNotOneForEveryFrame) {
  EXPECT_EQ(near_misses(passes_along_y(0.6, 1)), 1);
  EXPECT_EQ(near_misses(passes_along_y(0.6, 2)), 2);
  EXPECT_EQ(near_misses(passes_along_y(0.9, 2)), 0);  // 0.9 - 0.1905 - 0.25 = 0.46 m: never
  // Rotated a quarter turn, the box's long side faces him: 0.6 - 0.2275 - 0.25 = 0.1225 m.
  Trajectory turned = passes_along_y(0.6, 1);
  for (Frame& f : turned.frames) f.robot.heading_rad = kPi / 2.0;
  EXPECT_EQ(near_misses(turned), 1);
}

TEST(NearMisses, AnApproachThatEndsInContactIsACollisionNotANearMiss) {
  // A first pass, then he comes back and walks into the robot: the episode ends in a
  // collision with him while he is in the band.
  Trajectory t = passes_along_y(0.6, 2);
  t.frames.resize(41 + 21);  // the second pass stops at x = 0 (in the band)
  t.status = EpisodeStatus::collision;
  CollisionEvent hit;
  hit.a = {BodyKind::robot, 0};
  hit.b = {BodyKind::person, 0};
  t.frames.back().collisions = {hit};
  EXPECT_EQ(near_misses(t), 1);
  // Contact with the other person (not in the band) takes nothing off.
  t.frames.back().collisions[0].b.index = 1;
  EXPECT_EQ(near_misses(t), 2);
}

TEST(PartnerLag, LargestDistanceBeyondTheComfortBandsFarEdge) {
  Trajectory t = make_trajectory(4);
  const double d[] = {2.0, 3.5, 4.2, 2.1};
  for (std::size_t i = 0; i < 4; ++i) t.frames[i].partner.position = {0.0, -d[i]};
  EXPECT_NEAR(partner_max_lag_m(t), 4.2 - 2.7, 1e-12);
  EXPECT_NEAR(compute_metrics(t).partner_max_lag_m, 1.5, 1e-12);
  t.frames[2].partner.position = {0.0, -2.6};
  t.frames[1].partner.position = {0.0, -2.7};
  EXPECT_DOUBLE_EQ(partner_max_lag_m(t), 0.0);
}

TEST(WaitTime, IntervalsSlowerThanFiveCentimetresASecond) {
  // x = 0, 0, 0.1, 0.2, 0.2, 0.2: intervals 0-1, 3-4 and 4-5 stand (0.3 s); 1-2 and 2-3 move.
  Trajectory t = make_trajectory(6);
  const double x[] = {0.0, 0.0, 0.1, 0.2, 0.2, 0.2};
  for (std::size_t i = 0; i < 6; ++i) t.frames[i].robot.position = {x[i], 0.0};
  EXPECT_NEAR(wait_time_s(t), 0.3, 1e-12);
  // 4 mm in 0.1 s (0.04 m/s) is waiting, 6 mm (0.06 m/s) is not.
  t.frames[5].robot.position = {0.204, 0.0};
  EXPECT_NEAR(wait_time_s(t), 0.3, 1e-12);
  t.frames[5].robot.position = {0.206, 0.0};
  EXPECT_NEAR(wait_time_s(t), 0.2, 1e-12);
  // A finished episode's last frame is the end of its last interval: the same count.
  t.status = EpisodeStatus::success;
  EXPECT_NEAR(compute_metrics(t).wait_time_s, 0.2, 1e-12);
}

PersonSpec route_walker(const Vec2& start, std::vector<Vec2> waypoints, double speed_mps = 1.0) {
  PersonSpec p;
  p.kind = PersonKind::route;
  p.start = start;
  p.waypoints = std::move(waypoints);
  p.speed_mps = speed_mps;
  return p;
}

TEST(PedExtraTime, RouteWalkersDelayCountedUpToTheEpisodesEnd) {
  Scenario s;
  s.people = {route_walker({0, 0}, {{5, 0}}), route_walker({0, 1}, {{5, 1}}), PersonSpec{}};
  s.people[2].kind = PersonKind::free;  // free walkers and standing people take no part
  s.people.push_back(PersonSpec{});
  Trajectory t;
  t.end_time_s = 30.0;
  // Walker 0: 20 s with the robot, 15 s alone: 5 s. Walker 1: not there by the end (30 s),
  // 25 s alone: at least 5 s. Mean 5 s.
  t.route_end_s = {20.0, kInf, 3.0, kInf};
  EXPECT_NEAR(ped_extra_time_s(s, t, {15.0, 25.0, 1.0, kInf}), 5.0, 1e-12);
  // Neither there by the end: 0 for walker 1; walker 0 never arrives: 30 - 15 = 15. Mean 7.5.
  t.route_end_s = {kInf, kInf, kInf, kInf};
  EXPECT_NEAR(ped_extra_time_s(s, t, {15.0, kInf, 1.0, kInf}), 7.5, 1e-12);
  // Faster with the robot than alone (made room for): negative.
  t.route_end_s = {12.0, kInf, kInf, kInf};
  EXPECT_NEAR(ped_extra_time_s(s, t, {15.0, kInf, kInf, kInf}), -1.5, 1e-12);
  // No route walker at all: 0.
  Scenario none;
  none.people = {PersonSpec{}};
  EXPECT_DOUBLE_EQ(ped_extra_time_s(none, t, {kInf}), 0.0);
}

Scenario hall() {
  Scenario s;
  s.name = "hall";
  s.bounds = {{0.0, 0.0}, {20.0, 12.0}};
  s.robot_start = {{19.0, 11.0}, 0.0};
  s.goal.position = {1.0, 1.0};
  s.partner.start = {17.5, 11.0};
  return s;
}

TEST(PeopleAlone, ARouteWalkersEndAloneAndTheRobotOutOfHisWay) {
  // 5 m at 1 m/s from rest with tau = 0.5 s: x(t) = t - 0.5 (1 - exp(-2 t)), so he is within
  // the 0.3 m tolerance of (6, 6) (x = 4.7 m from his start) at t = 5.2 s. A loop walker's end
  // is his first lap's last waypoint.
  Scenario s = hall();
  s.people = {route_walker({1.0, 6.0}, {{6.0, 6.0}}), route_walker({1.0, 9.0}, {{3.0, 9.0}, {3.0, 11.0}})};
  s.people[1].loop = true;
  const std::vector<double> alone = route_end_times_alone(s, 1, 60.0);
  ASSERT_EQ(alone.size(), 2u);
  EXPECT_NEAR(alone[0], 5.2, 0.06);
  EXPECT_GT(alone[1], 4.0);  // 4 m of route
  EXPECT_LT(alone[1], 6.5);
  // The robot and the partner standing on his line change nothing alone: they are taken out.
  Scenario blocked = s;
  blocked.robot_start = {{4.0, 6.0}, kPi};
  blocked.partner.start = {3.0, 6.0};
  EXPECT_EQ(route_end_times_alone(blocked, 1, 60.0), alone);
  // Not reached within the time given: +infinity.
  EXPECT_TRUE(std::isinf(route_end_times_alone(s, 1, 3.0)[0]));
}

const double kPhysicsDt = EpisodeConfig{}.physics_step_s;

void step_crowd(World& world, Crowd& crowd, Mt19937_64& rng) {
  const std::vector<Vec2> v = crowd.update(world, kPhysicsDt, rng);
  for (int i = 0; i < world.person_count(); ++i) world.command_person(i, v[static_cast<std::size_t>(i)]);
  world.command_robot(0.0, 0.0);
  world.command_partner({0.0, 0.0});
  world.step(kPhysicsDt);
}

// The hall split at x = 10 by a wall with a 1.0 m door at y = 5.5..6.5 (test_passing.cpp).
Scenario hall_with_door() {
  Scenario s = hall();
  s.obstacles.push_back(BoxObstacle{{10.0, 2.75}, {0.08, 2.75}, 0.0});
  s.obstacles.push_back(BoxObstacle{{10.0, 9.25}, {0.08, 2.75}, 0.0});
  return s;
}

TEST(GiveWays, CountsTheRuleFiringForThePartnerOnceAndNotForAnotherPerson) {
  // The partner stands just past the door facing the walker: held 1.5 s after reaching it
  // (2 m, about 2.5 s), he backs off for 2.5 s; coming back and being held again takes at
  // least 1.5 s more, so by 7 s the rule has fired exactly once.
  Scenario s = hall_with_door();
  s.robot_start = {{2.0, 11.0}, 0.0};
  s.partner.start = {10.55, 6.0};
  s.people = {route_walker({8.0, 6.0}, {{14.0, 6.0}})};
  World world(s);
  Crowd crowd(s);
  Mt19937_64 rng(3);
  while (world.time_s() < 3.0) step_crowd(world, crowd, rng);
  EXPECT_EQ(crowd.give_ways_to_guide(), 0);
  while (world.time_s() < 7.0) step_crowd(world, crowd, rng);
  EXPECT_EQ(crowd.give_ways_to_guide(), 1);

  // Two walkers head on in the door: the second gives way to the first, a person: none counted.
  Scenario two = hall_with_door();
  two.people = {route_walker({6.0, 6.0}, {{14.0, 6.0}}), route_walker({14.0, 6.0}, {{6.0, 6.0}})};
  World w2(two);
  Crowd c2(two);
  double farthest_x = 14.0, backed_off_m = 0.0;
  while (w2.time_s() < 25.0 && c2.waypoint_index(1) == 0) {
    step_crowd(w2, c2, rng);
    farthest_x = std::min(farthest_x, w2.person(1).position.x());
    backed_off_m = std::max(backed_off_m, w2.person(1).position.x() - farthest_x);
  }
  EXPECT_GT(backed_off_m, 0.5) << "walker 1 gave way";
  EXPECT_EQ(c2.give_ways_to_guide(), 0);
}

TEST(GiveWays, AWalkerAtHisRoutesEndStepsAsideForTheStandingRobot) {
  // In a 1.8 m corridor a walker has finished his route 1.0 m in front of the robot, which
  // faces him standing still: after 1.5 s in its way he steps aside, once by 2.9 s (a second
  // time would need another 1.5 s).
  Scenario s = hall();
  s.obstacles.push_back(BoxObstacle{{10.0, 5.0}, {10.0, 0.1}, 0.0});
  s.obstacles.push_back(BoxObstacle{{10.0, 7.0}, {10.0, 0.1}, 0.0});
  s.robot_start = {{9.0, 6.0}, 0.0};
  s.people = {route_walker({10.0, 6.0}, {{10.0, 6.0}})};
  World world(s);
  Crowd crowd(s);
  Mt19937_64 rng(4);
  while (world.time_s() < 1.4) step_crowd(world, crowd, rng);
  EXPECT_EQ(crowd.give_ways_to_guide(), 0);
  while (world.time_s() < 2.9) step_crowd(world, crowd, rng);
  EXPECT_EQ(crowd.give_ways_to_guide(), 1);
  EXPECT_DOUBLE_EQ(crowd.route_end_time_s(0), 0.0);  // his route ended at once
}

TEST(Measures, AnEpisodeLeavesTheTrajectoryWhatTheyRead) {
  // The planned path of an empty hall is the straight line, 10 m, less the goal's 0.5 m
  // radius; the partner's top speed is the scenario's.
  Scenario s = hall();
  s.robot_start = {{2.0, 2.0}, 0.0};
  s.partner.start = {1.0, 2.0};
  s.goal.position = {12.0, 2.0};
  s.partner.max_speed_mps = 0.6;
  s.time_limit_s = 3.0;
  s.people = {route_walker({5.0, 8.0}, {{6.0, 8.0}})};
  Episode e(s, 1);
  while (!e.done()) e.step(Decision::of_parameters(default_parameters()));
  const Trajectory& t = e.trajectory();
  EXPECT_NEAR(t.planned_path_m, 9.5, 0.05);
  EXPECT_DOUBLE_EQ(t.partner_top_speed_mps, 0.6);
  ASSERT_EQ(t.route_end_s.size(), 1u);
  EXPECT_NEAR(t.route_end_s[0], route_end_times_alone(s, 1, 3.0)[0], 0.2);  // far from the robot
}

}  // namespace
}  // namespace sfgm
