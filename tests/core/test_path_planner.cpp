// Global path on the static map: e0's direction and the editor's reachability check.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <type_traits>
#include <variant>

#include "core/base/source_dir.hpp"
#include "core/io/scenario_io.hpp"
#include "core/model/decision.hpp"
#include "core/sim/episode.hpp"
#include "core/sim/obstacle_geometry.hpp"
#include "core/sim/path_planner.hpp"
#include "core/sim/plan_cache.hpp"
#include "core/sim/trajectory.hpp"
#include "tests/support/scenarios.hpp"

namespace sfgm {
namespace {

// An L-shaped corridor, 2.4 m wide: up along x = 0..2.4, then right along y = 7.6..10.
Scenario l_corridor() {
  Scenario s = test::corridor();
  s.bounds = {{0.0, 0.0}, {12.0, 10.0}};
  s.obstacles = {WallObstacle{{{0.0, 0.0}, {0.0, 10.0}, {12.0, 10.0}, {12.0, 7.6}}, false},
                 PolygonObstacle{{{2.4, 0.0}, {12.0, 0.0}, {12.0, 7.6}, {2.4, 7.6}}},
                 WallObstacle{{{0.0, 0.0}, {2.4, 0.0}}, false}};
  s.robot_start = {{1.2, 1.0}, kPi / 2};
  s.goal = {{11.0, 8.8}, 0.5};
  return s;
}

TEST(PathPlanner, StraightLineInFreeSpace) {
  const Scenario s = test::corridor();
  const auto path = plan_path(s, s.robot_start.position, s.goal.position);
  ASSERT_TRUE(path);
  EXPECT_EQ(path->points.size(), 2u);  // string pulling leaves start and goal only
  EXPECT_NEAR(path->length_m(), 14.0, 1e-9);
}

TEST(PathPlanner, GoesRoundTheCornerWithClearance) {
  const Scenario s = l_corridor();
  const auto path = plan_path(s, s.robot_start.position, s.goal.position);
  ASSERT_TRUE(path);
  // Longer than the straight line (which crosses the block), shorter than the corridor's outer edge.
  EXPECT_GT(path->length_m(), (s.goal.position - s.robot_start.position).norm() + 1.0);
  EXPECT_LT(path->length_m(), 7.6 + 11.0);
  // Every point of the path keeps the robot's clearance from every obstacle.
  for (std::size_t i = 1; i < path->points.size(); ++i) {
    for (int k = 0; k <= 20; ++k) {
      const Vec2 p = path->points[i - 1] + (path->points[i] - path->points[i - 1]) * (k / 20.0);
      for (const Obstacle& o : s.obstacles) EXPECT_GE(distance_to_obstacle(o, p), 0.25) << p.transpose();
    }
  }
}

TEST(PathPlanner, UnreachableGoalGivesNoPath) {
  Scenario s = l_corridor();
  s.obstacles.push_back(WallObstacle{{{0.0, 4.0}, {2.4, 4.0}}, false});  // block the corridor
  EXPECT_FALSE(plan_path(s, s.robot_start.position, s.goal.position));
  // A gap narrower than the P3DX (0.6 m < 2 x 0.3 m clearance) blocks it too.
  Scenario narrow = l_corridor();
  narrow.obstacles.push_back(WallObstacle{{{0.0, 4.0}, {1.8, 4.0}}, false});
  EXPECT_FALSE(plan_path(narrow, narrow.robot_start.position, narrow.goal.position));
}

TEST(PathFollower, LooksAheadAlongThePath) {
  Path path;
  path.points = {{0.0, 0.0}, {4.0, 0.0}, {4.0, 4.0}};
  PathFollower follower(path, 1.0);
  EXPECT_NEAR((follower.local_goal({0.0, 0.3}) - Vec2(1.0, 0.0)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((follower.local_goal({3.5, 0.0}) - Vec2(4.0, 0.5)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((follower.local_goal({4.0, 3.8}) - Vec2(4.0, 4.0)).norm(), 0.0, 1e-12);  // clamps at the goal
}

}  // namespace
}  // namespace sfgm

namespace sfgm {
namespace {

// Bounds that once overflowed the int grid size (6,554 m) or asked for more memory than
// exists: the grid now coarsens to its cell budget, so planning is bounded and succeeds.
TEST(PathPlanner, HugeBoundsGetACoarserGridNotAnOverflow) {
  for (const double side : {1000.0, 6554.0, 1e5}) {
    Scenario s;
    s.bounds = {Vec2(0, 0), Vec2(side, side)};
    s.robot_start.position = Vec2(1.0, 1.0);
    s.goal.position = Vec2(side - 5.0, side - 5.0);
    const auto path = plan_path(s, s.robot_start.position, s.goal.position);
    ASSERT_TRUE(path) << side;
    // Nothing in the way: string pulling leaves the straight line, however coarse the grid.
    EXPECT_EQ(path->points.size(), 2u) << side;
    EXPECT_NEAR(path->length_m(), std::hypot(side - 6.0, side - 6.0), 1e-9 * side) << side;
  }
}

TEST(PathPlanner, NonFiniteBoundsGiveNoPath) {
  Scenario s;
  s.bounds = {Vec2(0, 0), Vec2(INFINITY, 10.0)};
  EXPECT_FALSE(plan_path(s, Vec2(1, 1), Vec2(5, 5)));
}

}  // namespace
}  // namespace sfgm

namespace sfgm {
namespace {

// Planned once per scenario: episodes sharing a cache build one grid, and their
// trajectories are bit for bit those of episodes that each plan their own path.
TEST(PlanCache, EpisodesOfOneScenarioPlanOnceAndRunTheSame) {
  const Scenario s = load_scenario(source_dir() / "scenarios" / "test_narrow.json");
  EpisodeConfig cached, uncached;
  cached.record_scans = uncached.record_scans = false;
  cached.plan_cache = std::make_shared<PlanCache>();
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    Episode a(s, seed, cached), b(s, seed, uncached);
    while (!a.done()) a.step(Decision::of_levels(mid_levels()));
    while (!b.done()) b.step(Decision::of_levels(mid_levels()));
    EXPECT_EQ(trajectory_hash(a.trajectory()), trajectory_hash(b.trajectory())) << seed;
  }
  // Two plans: e0's path and the measures' shortest path (docs/RECORDING.md, "Metrics").
  EXPECT_EQ(cached.plan_cache->plans_made(), 2u);
  EXPECT_EQ(cached.plan_cache->grids_built(), 1u);  // on one grid
  // The guide rules' sight lines and narrow passages (of e0's path) are built once too.
  EXPECT_EQ(cached.plan_cache->sight_lines_built(), 1u);
  EXPECT_EQ(cached.plan_cache->layouts_measured(), 1u);
  // Another map (an obstacle moved by one bit's worth) is another plan, not the cached one.
  Scenario moved = s;
  ASSERT_FALSE(moved.obstacles.empty());
  std::visit(
      [](auto& o) {
        if constexpr (std::is_same_v<std::decay_t<decltype(o)>, CircleObstacle> ||
                      std::is_same_v<std::decay_t<decltype(o)>, BoxObstacle>)
          o.center.x() = std::nextafter(o.center.x(), 1e9);
        else if constexpr (std::is_same_v<std::decay_t<decltype(o)>, WallObstacle>)
          o.points[0].x() = std::nextafter(o.points[0].x(), 1e9);
        else
          o.vertices[0].x() = std::nextafter(o.vertices[0].x(), 1e9);
      },
      moved.obstacles[0]);
  PlanCache& cache = *cached.plan_cache;
  cache.plan(moved, moved.robot_start.position, moved.goal.position, {});
  EXPECT_EQ(cache.plans_made(), 3u);
  cache.plan(s, s.robot_start.position, s.goal.position, {});
  EXPECT_EQ(cache.plans_made(), 3u);
}

}  // namespace
}  // namespace sfgm
