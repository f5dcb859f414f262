// World: Box2D bodies, differential drive, contacts, and the Hokuyo LRF against known geometry.
#include <gtest/gtest.h>

#include <cmath>

#include "core/io/scenario_io.hpp"
#include "core/sim/box2d_exact.hpp"
#include "core/sim/episode.hpp"
#include "core/sim/lrf_scan.hpp"
#include "core/sim/world.hpp"
#include "tests/support/scenarios.hpp"

namespace sfgm {
namespace {

Scenario wall_ahead(double wall_x) {
  Scenario s = test::corridor();
  s.obstacles.clear();
  s.obstacles.push_back(WallObstacle{{{wall_x, -10.0}, {wall_x, 10.0}}, false});
  s.robot_start = {{0.0, 0.0}, 0.0};
  s.partner.start = {-3.0, 0.0};
  s.bounds = {{-10.0, -10.0}, {10.0, 10.0}};
  return s;
}

TEST(Lrf, PresetsMatchTheDatasheets) {
  const LrfModel urg = lrf_model(LrfPreset::urg_04lx);
  EXPECT_EQ(urg.beam_count, 683);
  EXPECT_NEAR(urg.field_of_view_rad, 240.0 * kPi / 180.0, 1e-12);
  EXPECT_DOUBLE_EQ(urg.max_range_m, 5.6);
  EXPECT_DOUBLE_EQ(urg.rate_hz, 10.0);
  const LrfModel utm = lrf_model(LrfPreset::utm_30lx);
  EXPECT_EQ(utm.beam_count, 1081);
  EXPECT_NEAR(utm.field_of_view_rad, 270.0 * kPi / 180.0, 1e-12);
  EXPECT_DOUBLE_EQ(utm.max_range_m, 30.0);
  EXPECT_NEAR(urg.beam_angle_rad(341), 0.0, 1e-12);  // the middle beam looks straight ahead
}

TEST(Lrf, WallAtKnownDistance) {
  const World world(wall_ahead(3.0));
  const LrfModel m = lrf_model(LrfPreset::urg_04lx);
  const LrfScan scan = LrfScanner(world, m).scan(world, 0.0, nullptr);
  ASSERT_EQ(scan.ranges_m.size(), 683u);
  // The sensor sits 0.17 m ahead of the centre: the centre beam reads 3 - 0.17 = 2.83 m.
  EXPECT_NEAR(scan.ranges_m[341], 2.83, 1e-4);
  EXPECT_EQ(scan.hit_kinds[341], HitKind::obstacle);
  // A beam at angle a reads 2.83 / cos(a) while that is inside the range.
  for (int i = 200; i < 480; i += 20) {
    const double a = m.beam_angle_rad(i);
    const double expected = 2.83 / std::cos(a);
    if (expected < m.max_range_m) {
      EXPECT_NEAR(scan.ranges_m[static_cast<std::size_t>(i)], expected, 2e-4) << "beam " << i;
      // On the wall, 2.83 tan(a) to the side of the sensor (which sits at y = 0).
      EXPECT_NEAR(scan.hit_point(i).x(), 3.0, 2e-4) << "beam " << i;
      EXPECT_NEAR(scan.hit_point(i).y(), 2.83 * std::tan(a), 2e-4) << "beam " << i;
    }
  }
}

TEST(Lrf, BeamThatMissesReadsMaxRange) {
  const World world(wall_ahead(3.0));
  const LrfScan scan = LrfScanner(world, lrf_model(LrfPreset::urg_04lx)).scan(world, 0.0, nullptr);
  // Beam 0 looks 120 deg to the right, away from the wall: nothing within 5.6 m.
  EXPECT_EQ(scan.hit_kinds[0], HitKind::none);
  EXPECT_FLOAT_EQ(scan.ranges_m[0], 5.6f);
  // The wall beyond range is not seen either.
  const World far(wall_ahead(7.0));
  const LrfScan far_scan = LrfScanner(far, lrf_model(LrfPreset::urg_04lx)).scan(far, 0.0, nullptr);
  EXPECT_EQ(far_scan.hit_kinds[341], HitKind::none);
  // ...but the UTM-30LX reaches it: 7 - 0.17 m.
  const LrfScan utm = LrfScanner(far, lrf_model(LrfPreset::utm_30lx)).scan(far, 0.0, nullptr);
  EXPECT_NEAR(utm.ranges_m[540], 6.83, 2e-4);
}

TEST(Lrf, AgreesWithBox2DWorldRayCastOnEveryBeam) {
  Scenario s = wall_ahead(2.5);
  s.obstacles.push_back(CircleObstacle{{1.0, 1.5}, 0.4});
  s.obstacles.push_back(BoxObstacle{{0.5, -1.5}, {0.3, 0.6}, 0.3});
  s.obstacles.push_back(PolygonObstacle{{{-1.0, 1.0}, {-0.5, 2.0}, {-1.5, 2.5}, {-2.0, 1.2}}});
  s.people.push_back(PersonSpec{"p", PersonKind::static_person, {1.6, -0.4}, {}, 1.0, false, 0.25});
  const World world(s);
  const LrfModel m = lrf_model(LrfPreset::urg_04lx);
  const LrfScan scan = LrfScanner(world, m).scan(world, 0.0, nullptr);
  for (int i = 0; i < m.beam_count; ++i) {
    const Vec2 dir = unit_from_angle(scan.sensor.heading_rad + m.beam_angle_rad(i));
    const RayHit hit = world.ray_cast(scan.sensor.position, scan.sensor.position + m.max_range_m * dir);
    EXPECT_EQ(hit.kind, scan.hit_kinds[static_cast<std::size_t>(i)]) << "beam " << i;
    EXPECT_NEAR(hit.fraction * m.max_range_m, scan.ranges_m[static_cast<std::size_t>(i)], 1e-4) << "beam " << i;
  }
}

TEST(Lrf, NoiseComesFromTheSeededEngine) {
  const World world(wall_ahead(3.0));
  const LrfModel m = lrf_model(LrfPreset::urg_04lx);
  Mt19937_64 a(5), b(5), c(6);
  const LrfScan s1 = LrfScanner(world, m).scan(world, 0.01, &a), s2 = LrfScanner(world, m).scan(world, 0.01, &b);
  EXPECT_EQ(s1.ranges_m, s2.ranges_m);
  EXPECT_NE(s1.ranges_m, LrfScanner(world, m).scan(world, 0.01, &c).ranges_m);  // and only from it
  double sum_sq = 0;
  int hits = 0;
  for (std::size_t k = 0; k < s1.ranges_m.size(); ++k) {
    if (s1.hit_kinds[k] != HitKind::obstacle) continue;
    const double clean = 2.83 / std::cos(m.beam_angle_rad(static_cast<int>(k)));
    sum_sq += (s1.ranges_m[k] - clean) * (s1.ranges_m[k] - clean);
    ++hits;
  }
  ASSERT_GT(hits, 100);
  EXPECT_NEAR(std::sqrt(sum_sq / hits), 0.01, 0.003);
}

TEST(World, DifferentialDriveRespectsTheP3dxLimits) {
  World world(wall_ahead(50.0));
  world.command_robot(5.0, 20.0);  // far beyond the limits
  world.step(0.1);
  const AgentState r = world.robot();
  EXPECT_NEAR(r.heading_rad, 0.1 * 300.0 * kPi / 180.0, 1e-4);
  EXPECT_NEAR(r.velocity.norm(), 1.2, 1e-6);  // 5 m/s asked: clamped at 1.2 m/s (Box2D floats)
}

TEST(World, DrivingIntoAWallRecordsACollision) {
  World world(wall_ahead(1.0));
  const double dt = EpisodeConfig{}.physics_step_s;  // the step episodes take
  for (int i = 0; i < 40 && world.collisions().empty(); ++i) {
    world.command_robot(1.0, 0.0);
    world.step(dt);
  }
  ASSERT_FALSE(world.collisions().empty());
  const CollisionEvent& e = world.collisions().front();
  EXPECT_EQ(e.a.kind, BodyKind::robot);
  EXPECT_EQ(e.b.kind, BodyKind::obstacle);
  // The P3DX front (0.2275 m ahead of the centre) reaches x = 1 after (1 - 0.2275) / 1 m/s =
  // 0.7725 s; the contact is reported at the end of a 0.05 s step, within one step of that.
  EXPECT_NEAR(e.time_s, 0.7725, dt);
  EXPECT_NEAR(e.point.x(), 1.0, 0.02);
}

TEST(World, ExactDistanceToObstacles) {
  const World world(wall_ahead(3.0));
  Vec2 closest;
  EXPECT_NEAR(world.distance_to_obstacles({0.5, 2.0}, &closest), 2.5, 1e-12);
  EXPECT_NEAR(closest.x(), 3.0, 1e-12);
  EXPECT_NEAR(closest.y(), 2.0, 1e-12);
}

// Sub-steps that keep the headings: the same bodies, the headings stale until refreshed, then
// those of the world that refreshed them on every step.
TEST(World, StepsThatKeepTheHeadingsCatchUpOnRefresh) {
  Scenario s = wall_ahead(50.0);
  s.people.push_back(PersonSpec{});
  s.people.back().start = {2.0, 1.0};
  World every(s), kept(s);
  for (int i = 0; i < 6; ++i) {
    for (World* w : {&every, &kept}) {
      w->command_robot(1.0, 0.5);
      w->command_partner(Vec2(0.3 * std::cos(i), 0.3 * std::sin(i)));
      w->command_person(0, Vec2(-0.5 * std::sin(i), 0.5 * std::cos(i)));
    }
    every.step(0.05);
    kept.step(0.05, World::Headings::keep);
    EXPECT_EQ(kept.person(0).position, every.person(0).position);
    EXPECT_EQ(kept.partner().velocity, every.partner().velocity);
    EXPECT_NE(kept.person(0).heading_rad, every.person(0).heading_rad);  // stale
    kept.refresh_headings();
    EXPECT_EQ(kept.person(0).heading_rad, every.person(0).heading_rad);
    EXPECT_EQ(kept.partner().heading_rad, every.partner().heading_rad);
  }
}

// Box2D's profiling clock is World's no-op (world.cpp): the library's own would read the
// time of day seven times per island and step, for a profile nothing reads.
TEST(World, StepsWithoutReadingBox2DsProfilingClock) {
  World world(wall_ahead(50.0));
  // Each step takes microseconds: the library's clock (1 us resolution) would add up to more
  // than 0 over these.
  float clocked_ms = 0.0f;
  for (int i = 0; i < 50; ++i) {
    world.command_robot(1.0, 0.5);
    world.step(EpisodeConfig{}.physics_step_s);
    const b2Profile& profile = world.physics().GetProfile();
    clocked_ms += profile.step + profile.solve + profile.solvePosition;
  }
  EXPECT_EQ(clocked_ms, 0.0f);
}

// A triangle that is one in double but flat in float (0.0001 m is under half the float
// spacing at 4,000 m): b2PolygonShape::Set would assert (hull of 2 points); World builds it
// as a chain loop instead, and it still blocks the robot.
TEST(World, PolygonsBox2DWouldRefuseBecomeChainLoops) {
  const std::vector<Vec2> flat = {{4000.0, 4000.0}, {4000.5, 4000.0001}, {4001.0, 4000.0}};
  EXPECT_FALSE(box2d_polygon_as_given(flat));
  EXPECT_TRUE(box2d_polygon_as_given({{0.0, 0.0}, {1.0, 0.0}, {1.0, 1.0}, {0.0, 1.0}}));
  EXPECT_FALSE(box2d_polygon_as_given({{0.0, 0.0}, {1.0, 0.0}, {1.002, 0.0}, {1.0, 1.0}}));  // welded
  Scenario s = test::corridor();
  s.bounds = {{3990.0, 3990.0}, {4010.0, 4010.0}};
  s.obstacles = {PolygonObstacle{flat}};
  s.robot_start = {{3995.0, 3995.0}, 0.0};
  s.goal = {{4005.0, 4005.0}, 0.5};
  s.partner.start = {3994.0, 3994.0};
  ASSERT_TRUE(check_scenario(s, "flat").empty()) << check_scenario(s, "flat").front().str();
  World world(s);
  world.command_robot(0.5, 0.0);
  for (int i = 0; i < 20; ++i) world.step(0.05);
  EXPECT_TRUE(std::isfinite(world.robot().position.x()));
  EXPECT_GT(world.robot().position.x(), 3995.4);
}

// Box2D sees its float vertices: 0.005 m in double may be under the slop in float.
TEST(World, EdgesAreCheckedAgainstTheSlopInFloat) {
  EXPECT_FALSE(box2d_points_apart({0.5, 1.4}, {0.505, 1.4}));
  EXPECT_TRUE(box2d_points_apart({0.5, 1.4}, {0.5051, 1.4}));
  EXPECT_FALSE(box2d_points_apart({4000.0, 0.0}, {4000.0049, 0.0}));
}

}  // namespace
}  // namespace sfgm
