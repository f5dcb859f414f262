// The other people: social force terms against hand-computed values, and whole walks in a
// small World built here (route, static, free, head-on passing, the standing robot).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "core/sim/episode.hpp"
#include "core/sim/pedestrians.hpp"
#include "core/sim/world.hpp"

namespace sfgm {
namespace {

// The episode's physics step, so the tests see the motion the episodes see.
const double kDt = sfgm::EpisodeConfig{}.physics_step_s;

// An empty 20 m x 12 m hall; the robot and the partner stand far off in a corner unless a
// test moves them.
Scenario hall() {
  Scenario s;
  s.name = "hall";
  s.bounds.min = {0.0, 0.0};
  s.bounds.max = {20.0, 12.0};
  s.robot_start.position = {19.0, 11.0};
  s.robot_start.heading_rad = 0.0;
  s.goal.position = {1.0, 1.0};
  s.partner.start = {17.5, 11.0};
  return s;
}

PersonSpec route_person(const Vec2& start, std::vector<Vec2> waypoints, double speed_mps, bool loop = false) {
  PersonSpec p;
  p.name = "route";
  p.kind = PersonKind::route;
  p.start = start;
  p.waypoints = std::move(waypoints);
  p.speed_mps = speed_mps;
  p.loop = loop;
  return p;
}

// One physics step of the crowd alone (robot and partner stand still).
std::vector<Vec2> step_crowd(World& world, Crowd& crowd, Mt19937_64& rng) {
  const std::vector<Vec2> v = crowd.update(world, kDt, rng);
  for (int i = 0; i < world.person_count(); ++i) world.command_person(i, v[static_cast<std::size_t>(i)]);
  world.command_robot(0.0, 0.0);
  world.command_partner({0.0, 0.0});
  world.step(kDt);
  return v;
}

double path_length(const Vec2& start, const std::vector<Vec2>& waypoints) {
  double length = 0.0;
  Vec2 from = start;
  for (const Vec2& w : waypoints) {
    length += (w - from).norm();
    from = w;
  }
  return length;
}

bool collided(const World& world, BodyKind a, BodyKind b) {
  for (const CollisionEvent& e : world.collisions())
    if ((e.a.kind == a && e.b.kind == b) || (e.a.kind == b && e.b.kind == a)) return true;
  return false;
}

// ---- The force terms, by hand ----------------------------------------------------------

TEST(SocialForceTerms, PersonRepulsionMatchesHelbingMolnarWithAnisotropy) {
  const SocialAgent self{{0.0, 0.0}, {0.0, 0.0}, 0.25};
  const SocialAgent other{{1.0, 0.0}, {0.0, 0.0}, 0.25};
  // A exp((r_ij - d_ij)/B) = 2.1 exp((0.5 - 1)/0.3) = 0.39725..., pointing from other to self.
  const double magnitude = 2.1 * std::exp(-0.5 / 0.3);
  const Vec2 facing = agent_repulsion(self, {1.0, 0.0}, other, 2.1, 0.3, 0.35);  // phi = 0: w = 1
  EXPECT_NEAR(facing.x(), -magnitude, 1e-12);
  EXPECT_NEAR(facing.y(), 0.0, 1e-12);
  const Vec2 behind = agent_repulsion(self, {-1.0, 0.0}, other, 2.1, 0.3, 0.35);  // phi = pi: w = lambda
  EXPECT_NEAR(behind.x(), -0.35 * magnitude, 1e-12);
  const Vec2 side = agent_repulsion(self, {0.0, 1.0}, other, 2.1, 0.3, 0.35);  // phi = pi/2
  EXPECT_NEAR(side.x(), -(0.35 + 0.5 * 0.65) * magnitude, 1e-12);
}

TEST(SocialForceTerms, WallRepulsionFromNearestPointOfEachObstacle) {
  Scenario s = hall();
  s.obstacles.push_back(WallObstacle{{{0.0, -5.0}, {0.0, 5.0}}, false});
  PedestrianModel m;
  // Person of radius 0.25 at x = 0.5: W exp((r - d)/B) = 25 exp(-0.25/0.08) along +x.
  const Vec2 f = wall_repulsion(s, {0.5, 0.0}, 0.25, m);
  EXPECT_NEAR(f.x(), 25.0 * std::exp(-0.25 / 0.08), 1e-12);
  EXPECT_NEAR(f.y(), 0.0, 1e-12);
  // A corridor: the second wall at x = 1.5 pushes back; at the middle (x = 0.75) they cancel.
  s.obstacles.push_back(BoxObstacle{{2.0, 0.0}, {0.5, 5.0}, 0.0});
  EXPECT_NEAR(wall_repulsion(s, {0.75, 0.0}, 0.25, m).x(), 0.0, 1e-12);
  // Beyond the cutoff (2 m) nothing acts.
  Scenario far = hall();
  far.obstacles.push_back(CircleObstacle{{0.0, 0.0}, 1.0});
  EXPECT_EQ(wall_repulsion(far, {3.01, 0.0}, 0.25, m), Vec2(0.0, 0.0));
  EXPECT_GT(wall_repulsion(far, {2.9, 0.0}, 0.25, m).x(), 0.0);
}

TEST(SocialForceTerms, AnticipationPushesSidewaysByMissingClearanceOverTimeSquared) {
  PedestrianModel m;
  const SocialAgent self{{0.0, 0.0}, {1.0, 0.0}, 0.25};
  const SocialAgent standing{{3.0, 0.2}, {0.0, 0.0}, 0.25};
  // Closest approach after t = 3 s at offset q = (0, -0.2): missing = 0.25 + 0.25 + 0.3 - 0.2
  // = 0.6 m; a = 4 * 0.6 / 9 along -y, times the anisotropy towards the other.
  const double cos_phi = 3.0 / std::hypot(3.0, 0.2);
  const double w = 0.35 + 0.5 * 0.65 * (1.0 + cos_phi);
  const Vec2 f = collision_anticipation(self, {1.0, 0.0}, standing, 0.3, m);
  EXPECT_NEAR(f.x(), 0.0, 1e-12);
  EXPECT_NEAR(f.y(), -4.0 * 0.6 / 9.0 * w, 1e-12);
  // Exactly head-on: to the right of the relative motion (-y when walking +x).
  const SocialAgent ahead{{3.0, 0.0}, {0.0, 0.0}, 0.25};
  EXPECT_LT(collision_anticipation(self, {1.0, 0.0}, ahead, 0.3, m).y(), 0.0);
  // Moving apart, or a conflict beyond the 4 s horizon: nothing.
  const SocialAgent behind{{-3.0, 0.0}, {0.0, 0.0}, 0.25};
  EXPECT_EQ(collision_anticipation(self, {1.0, 0.0}, behind, 0.3, m), Vec2(0.0, 0.0));
  const SocialAgent far_ahead{{4.5, 0.0}, {0.0, 0.0}, 0.25};
  EXPECT_EQ(collision_anticipation(self, {1.0, 0.0}, far_ahead, 0.3, m), Vec2(0.0, 0.0));
  // Passing wide enough: nothing.
  const SocialAgent wide{{3.0, 0.9}, {0.0, 0.0}, 0.25};
  EXPECT_EQ(collision_anticipation(self, {1.0, 0.0}, wide, 0.3, m), Vec2(0.0, 0.0));
}

TEST(SocialForceTerms, HeadwayKeepsATimeGapToSomeoneOnTheWalkingLine) {
  PedestrianModel m;
  const SocialAgent self{{0.0, 0.0}, {1.2, 0.0}, 0.25};
  const Vec2 heading(1.0, 0.0);
  // On the line (lateral 0.1 < 0.5 + 0.1): gap |(1, 0.1)| - 0.5 over v0 T = 1.2 m.
  const SocialAgent ahead{{1.0, 0.1}, {0.0, 0.0}, 0.25};
  EXPECT_NEAR(headway_factor(self, heading, 1.2, ahead, m), (std::hypot(1.0, 0.1) - 0.5) / 1.2, 1e-12);
  // Very close: the floor, 0.25.
  const SocialAgent touching{{0.55, 0.0}, {0.0, 0.0}, 0.25};
  EXPECT_EQ(headway_factor(self, heading, 1.2, touching, m), 0.25);
  // Off the line, behind, or far: no slowing.
  const SocialAgent aside{{1.0, 0.61}, {0.0, 0.0}, 0.25};
  const SocialAgent behind{{-1.0, 0.0}, {0.0, 0.0}, 0.25};
  const SocialAgent far{{2.0, 0.0}, {0.0, 0.0}, 0.25};
  EXPECT_EQ(headway_factor(self, heading, 1.2, aside, m), 1.0);
  EXPECT_EQ(headway_factor(self, heading, 1.2, behind, m), 1.0);
  EXPECT_EQ(headway_factor(self, heading, 1.2, far, m), 1.0);
}

TEST(Crowd, FirstStepIsTheGoalTermIntegratedOnce) {
  Scenario s = hall();
  s.people.push_back(route_person({2.0, 5.0}, {{8.0, 5.0}}, 1.2));
  World world(s);
  Crowd crowd(s);
  Mt19937_64 rng(1);
  // At rest, nothing near: v = dt * (v0 e - 0) / tau = 0.05 * 1.2 / 0.5 = 0.12 m/s along +x.
  const std::vector<Vec2> v = crowd.update(world, kDt, rng);
  ASSERT_EQ(v.size(), 1u);
  EXPECT_NEAR(v[0].x(), 0.12, 1e-9);
  EXPECT_NEAR(v[0].y(), 0.0, 1e-9);
}

// ---- Kinds ------------------------------------------------------------------------------

TEST(Crowd, RoutePersonReachesEveryWaypointInOrderAndStopsAtTheLast) {
  Scenario s = hall();
  const std::vector<Vec2> route = {{8.0, 2.0}, {8.0, 8.0}, {3.0, 8.0}};
  s.people.push_back(route_person({2.0, 2.0}, route, 1.0));
  World world(s);
  Crowd crowd(s);
  Mt19937_64 rng(7);
  // 17 m at 1 m/s; allow for the turns and the start-up.
  const double bound_s = 1.3 * path_length({2.0, 2.0}, route) / 1.0 + 3.0;
  std::vector<double> reached_at;
  int index = crowd.waypoint_index(0);
  ASSERT_EQ(index, 0);
  EXPECT_EQ(crowd.current_goal(0), route[0]);
  while (world.time_s() < bound_s && index < 3) {
    step_crowd(world, crowd, rng);
    const int now = crowd.waypoint_index(0);
    if (now != index) {
      ASSERT_EQ(now, index + 1) << "waypoints are visited in order";
      EXPECT_LT((world.person(0).position - route[static_cast<std::size_t>(index)]).norm(),
                crowd.model().waypoint_tolerance_m + 0.05);
      reached_at.push_back(world.time_s());
      index = now;
    }
  }
  ASSERT_EQ(reached_at.size(), 3u) << "route not finished within " << bound_s << " s";
  // Each leg takes at least its length over the top speed (1.3 x 1 m/s).
  EXPECT_GT(reached_at[0], (6.0 - 0.3) / 1.3);
  EXPECT_GT(reached_at[1] - reached_at[0], (6.0 - 0.6) / 1.3);
  // Then he stands on the last waypoint.
  for (int i = 0; i < 200; ++i) step_crowd(world, crowd, rng);
  EXPECT_EQ(crowd.waypoint_index(0), 3);
  EXPECT_LT((world.person(0).position - route.back()).norm(), 0.35);
  EXPECT_LT(world.person(0).velocity.norm(), 0.05);
}

TEST(Crowd, LoopingRouteStartsAgainFromTheFirstWaypoint) {
  Scenario s = hall();
  const std::vector<Vec2> route = {{8.0, 3.0}, {8.0, 7.0}};
  s.people.push_back(route_person({3.0, 3.0}, route, 1.2, true));
  World world(s);
  Crowd crowd(s);
  Mt19937_64 rng(7);
  // Start -> w0 (5 m), w0 -> w1 (4 m), w1 -> w0 (4 m), w0 -> w1 (4 m): 17 m at 1.2 m/s.
  const double bound_s = 1.3 * 17.0 / 1.2 + 4.0;
  std::vector<int> sequence = {crowd.waypoint_index(0)};
  while (world.time_s() < bound_s && sequence.size() < 5) {
    step_crowd(world, crowd, rng);
    if (crowd.waypoint_index(0) != sequence.back()) sequence.push_back(crowd.waypoint_index(0));
  }
  EXPECT_EQ(sequence, (std::vector<int>{0, 1, 0, 1, 0}));
}

TEST(Crowd, StaticPersonStandsStillEvenWhenSomeonePassesClose) {
  Scenario s = hall();
  PersonSpec standing;
  standing.kind = PersonKind::static_person;
  standing.start = {10.0, 6.0};
  s.people.push_back(standing);
  s.people.push_back(route_person({4.0, 6.9}, {{16.0, 6.9}}, 1.2));
  World world(s);
  Crowd crowd(s);
  Mt19937_64 rng(3);
  double closest = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 600; ++i) {
    const std::vector<Vec2> v = step_crowd(world, crowd, rng);
    EXPECT_EQ(v[0], Vec2(0.0, 0.0));
    closest = std::min(closest, (world.person(1).position - world.person(0).position).norm());
  }
  EXPECT_LT(closest, 1.2) << "the walker did pass close by";
  EXPECT_LT((world.person(0).position - standing.start).norm(), 1e-6);
  EXPECT_EQ(crowd.current_goal(0), standing.start);
}

TEST(Crowd, FreePersonWandersThroughFreeSpaceAndNeverEntersAnObstacle) {
  Scenario s = hall();
  s.obstacles.push_back(BoxObstacle{{6.0, 6.0}, {1.5, 3.0}, 0.3});
  s.obstacles.push_back(CircleObstacle{{14.0, 4.0}, 1.5});
  s.obstacles.push_back(PolygonObstacle{{{12.0, 8.0}, {16.0, 8.0}, {14.0, 10.5}}});
  // The hall's outline as one open polyline (a closed wall would be a solid block).
  s.obstacles.push_back(WallObstacle{{{0.0, 0.0}, {20.0, 0.0}, {20.0, 12.0}, {0.0, 12.0}, {0.0, 0.0}}, false});
  PersonSpec wanderer;
  wanderer.kind = PersonKind::free;
  wanderer.start = {2.0, 2.0};
  wanderer.speed_mps = 1.0;
  s.people.push_back(wanderer);
  World world(s);
  Crowd crowd(s);
  Mt19937_64 rng(11);
  const PedestrianModel& m = crowd.model();
  int goals = 0;
  Vec2 goal(-1.0, -1.0);
  double travelled_m = 0.0;
  double closest_to_obstacle_m = std::numeric_limits<double>::infinity();
  Vec2 previous = wanderer.start;
  for (int i = 0; i < static_cast<int>(90.0 / kDt); ++i) {
    step_crowd(world, crowd, rng);
    if (crowd.current_goal(0) != goal) {
      goal = crowd.current_goal(0);
      ++goals;
      EXPECT_FALSE(world.point_in_obstacle(goal, wanderer.radius_m + m.free_goal_clearance_m - 1e-9));
      EXPECT_GE(goal.x(), s.bounds.min.x() + m.free_goal_margin_m + wanderer.radius_m);
      EXPECT_LE(goal.x(), s.bounds.max.x() - m.free_goal_margin_m - wanderer.radius_m);
      EXPECT_GE(goal.y(), s.bounds.min.y() + m.free_goal_margin_m + wanderer.radius_m);
      EXPECT_LE(goal.y(), s.bounds.max.y() - m.free_goal_margin_m - wanderer.radius_m);
    }
    const Vec2 p = world.person(0).position;
    travelled_m += (p - previous).norm();
    previous = p;
    closest_to_obstacle_m = std::min(closest_to_obstacle_m, world.distance_to_obstacles(p));
    ASSERT_FALSE(world.point_in_obstacle(p)) << "at t = " << world.time_s();
  }
  EXPECT_GE(goals, 4);
  EXPECT_GT(travelled_m, 40.0);  // 90 s at up to 1.3 m/s, minus turns and the odd detour
  EXPECT_GT(closest_to_obstacle_m, wanderer.radius_m);
  EXPECT_FALSE(collided(world, BodyKind::person, BodyKind::obstacle));
}

// ---- Interactions -------------------------------------------------------------------------

TEST(Crowd, TwoPeopleWalkingHeadOnPassEachOtherWithoutTouching) {
  Scenario s = hall();
  s.people.push_back(route_person({2.0, 6.0}, {{18.0, 6.0}}, 1.2));
  s.people.push_back(route_person({18.0, 6.0}, {{2.0, 6.0}}, 1.2));
  World world(s);
  Crowd crowd(s);
  Mt19937_64 rng(5);
  double closest = std::numeric_limits<double>::infinity();
  double widest_detour_m = 0.0;
  for (int i = 0; i < static_cast<int>(25.0 / kDt); ++i) {
    step_crowd(world, crowd, rng);
    closest = std::min(closest, (world.person(0).position - world.person(1).position).norm());
    widest_detour_m = std::max(widest_detour_m, std::abs(world.person(0).position.y() - 6.0));
  }
  EXPECT_GT(closest, 0.5 + 0.1) << "sum of radii is 0.5 m";
  EXPECT_GT(widest_detour_m, 0.15);
  EXPECT_FALSE(collided(world, BodyKind::person, BodyKind::person));
  EXPECT_EQ(crowd.waypoint_index(0), 1);
  EXPECT_EQ(crowd.waypoint_index(1), 1);
}

TEST(Crowd, AFastWalkerOvertakesASlowOneWithoutBumpingIntoHim) {
  Scenario s = hall();
  s.people.push_back(route_person({5.0, 6.0}, {{18.0, 6.0}}, 0.5));  // slow, ahead
  s.people.push_back(route_person({2.0, 6.0}, {{18.0, 6.0}}, 1.3));  // fast, behind
  World world(s);
  Crowd crowd(s);
  Mt19937_64 rng(5);
  double closest = std::numeric_limits<double>::infinity();
  bool overtaken = false;
  for (int i = 0; i < static_cast<int>(20.0 / kDt); ++i) {
    step_crowd(world, crowd, rng);
    closest = std::min(closest, (world.person(0).position - world.person(1).position).norm());
    overtaken = overtaken || world.person(1).position.x() > world.person(0).position.x() + 1.0;
  }
  EXPECT_TRUE(overtaken);
  EXPECT_GT(closest, 0.5 + 0.1);
  EXPECT_FALSE(collided(world, BodyKind::person, BodyKind::person));
}

TEST(Crowd, PersonWalkingAtAStandingRobotStepsAsideAndKeepsADistance) {
  Scenario s = hall();
  s.robot_start.position = {10.0, 6.0};
  s.people.push_back(route_person({2.0, 6.0}, {{18.0, 6.0}}, 1.3));
  World world(s);
  Crowd crowd(s);
  Mt19937_64 rng(5);
  double closest = std::numeric_limits<double>::infinity();
  double detour_at_robot_m = 0.0;
  for (int i = 0; i < static_cast<int>(20.0 / kDt); ++i) {
    step_crowd(world, crowd, rng);
    const Vec2 p = world.person(0).position;
    closest = std::min(closest, (p - world.robot().position).norm());
    if (std::abs(p.x() - 10.0) < 0.3) detour_at_robot_m = std::max(detour_at_robot_m, std::abs(p.y() - 6.0));
  }
  const double touching = world.robot().radius_m + 0.25;  // 0.547 m
  EXPECT_GT(closest, touching + 0.3);
  EXPECT_GT(detour_at_robot_m, touching + 0.3);
  EXPECT_FALSE(collided(world, BodyKind::robot, BodyKind::person));
  EXPECT_EQ(crowd.waypoint_index(0), 1) << "and still gets where he was going";
}

TEST(Crowd, PersonCrossingTheRobotsPathLetsItPass) {
  // The robot drives +x at 0.8 m/s; a person walks +y across its path, timed to meet it.
  Scenario s = hall();
  s.robot_start.position = {2.0, 6.0};
  s.people.push_back(route_person({10.0, 1.0}, {{10.0, 11.0}}, 1.0));
  World world(s);
  Crowd crowd(s);
  Mt19937_64 rng(9);
  double closest = std::numeric_limits<double>::infinity();
  for (int i = 0; i < static_cast<int>(16.0 / kDt); ++i) {
    const std::vector<Vec2> v = crowd.update(world, kDt, rng);
    world.command_person(0, v[0]);
    world.command_robot(world.robot().position.x() < 17.0 ? 0.8 : 0.0, 0.0);
    world.command_partner({0.0, 0.0});
    world.step(kDt);
    closest = std::min(closest, (world.person(0).position - world.robot().position).norm());
  }
  EXPECT_GT(closest, world.robot().radius_m + 0.25 + 0.2);
  EXPECT_FALSE(collided(world, BodyKind::robot, BodyKind::person));
  EXPECT_EQ(crowd.waypoint_index(0), 1);
}

// ---- Determinism --------------------------------------------------------------------------

std::vector<Vec2> run_free_crowd(std::uint64_t seed) {
  Scenario s = hall();
  s.robot_start.position = {3.0, 6.0};
  s.obstacles.push_back(BoxObstacle{{10.0, 6.0}, {1.0, 1.0}, 0.0});
  for (int i = 0; i < 5; ++i) {
    PersonSpec p;
    p.kind = PersonKind::free;
    p.start = {4.0 + 3.0 * i, i % 2 == 0 ? 2.0 : 10.0};
    p.speed_mps = 0.8 + 0.1 * i;
    s.people.push_back(p);
  }
  World world(s);
  Crowd crowd(s);
  Mt19937_64 rng(seed);
  std::vector<Vec2> all;
  for (int k = 0; k < 800; ++k) {
    const std::vector<Vec2> v = crowd.update(world, kDt, rng);
    for (int i = 0; i < world.person_count(); ++i) world.command_person(i, v[static_cast<std::size_t>(i)]);
    world.command_robot(0.5, 0.2);
    world.command_partner({0.0, 0.0});
    world.step(kDt);
    all.insert(all.end(), v.begin(), v.end());
  }
  return all;
}

TEST(Crowd, SameSeedGivesBitIdenticalVelocities) {
  const std::vector<Vec2> a = run_free_crowd(42);
  const std::vector<Vec2> b = run_free_crowd(42);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a[i].x(), b[i].x()) << i;
    ASSERT_EQ(a[i].y(), b[i].y()) << i;
  }
  const std::vector<Vec2> c = run_free_crowd(43);
  EXPECT_NE(a.back(), c.back()) << "another seed draws other goals";
}

}  // namespace
}  // namespace sfgm

namespace sfgm {
namespace {

// The terms the studio's people-forces layer draws are the model's: at rest, one step's new
// velocity is dt times their sum (goal, people, robot, anticipation, walls), for two people
// walking at each other beside a wall; a standing person has none.
TEST(PeopleForces, TheTermsSumToTheAccelerationTheModelApplies) {
  Scenario s = hall();
  s.obstacles.push_back(WallObstacle{{{2.0, 5.2}, {18.0, 5.2}}});
  s.people.push_back(route_person({8.0, 5.6}, {{14.0, 5.6}}, 1.0));
  s.people.push_back(route_person({9.0, 5.7}, {{2.0, 5.7}}, 1.2));
  PersonSpec standing;
  standing.name = "standing";
  standing.kind = PersonKind::static_person;
  standing.start = {12.0, 8.0};
  s.people.push_back(standing);
  World world(s);
  Crowd crowd(s);
  const std::vector<PersonForces> terms = crowd.forces_now(world);
  ASSERT_EQ(terms.size(), 3u);
  Mt19937_64 rng(3);
  const std::vector<Vec2> v = crowd.update(world, kDt, rng);
  for (std::size_t i = 0; i < 2; ++i) {
    const PersonForces& t = terms[i];
    const Vec2 sum = t.goal + t.people + t.robot + t.anticipation + t.walls;
    EXPECT_NEAR((v[i] - kDt * sum).norm(), 0.0, 1e-12) << i;
    EXPECT_GT(t.goal.norm(), 1.0) << i;    // v0 / tau from rest
    EXPECT_GT(t.people.norm(), 0.1) << i;  // 1 m apart
    EXPECT_GT(t.walls.norm(), 0.01) << i;  // 0.4 m from the wall
  }
  EXPECT_GT(terms[0].walls.y(), 0.0);  // the wall below pushes up
  EXPECT_EQ(terms[2].goal.norm() + terms[2].people.norm() + terms[2].walls.norm(), 0.0);
}

// Frames carry the terms only when asked (the studio): the CLI's episodes stay as they were.
TEST(PeopleForces, FramesCarryThemOnlyWhenAsked) {
  Scenario s = hall();
  s.people.push_back(route_person({8.0, 5.6}, {{14.0, 5.6}}, 1.0));
  Episode plain(s, 1);
  plain.step(Decision::of_levels(mid_levels()));
  EXPECT_TRUE(plain.trajectory().frames[0].people_forces.empty());
  EpisodeConfig config;
  config.record_people_forces = true;
  Episode asked(s, 1, config);
  asked.step(Decision::of_levels(mid_levels()));
  ASSERT_EQ(asked.trajectory().frames[0].people_forces.size(), 1u);
  EXPECT_GT(asked.trajectory().frames[0].people_forces[0].goal.norm(), 1.0);
  EXPECT_EQ(trajectory_hash(asked.trajectory()), trajectory_hash(plain.trajectory()));
}

}  // namespace
}  // namespace sfgm
