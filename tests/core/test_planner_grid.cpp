// The planner's occupancy grid: obstacles rasterised by their edges (a polygon filled row by row)
// mark exactly the cells the per-cell test marks (edge samples and centres inside), and the plans
// of one map share one grid, also when threads ask for it at once.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <thread>
#include <vector>

#include "core/sim/obstacle_geometry.hpp"
#include "core/sim/path_planner.hpp"
#include "core/sim/plan_cache.hpp"
#include "core/sim/planner_grid.hpp"
#include "tests/support/scenarios.hpp"

namespace sfgm {
namespace {

// The cells by the definition: every edge sample, and every cell whose centre a solid
// obstacle's outline holds (point_in_polygon on each cell).
std::vector<std::uint8_t> reference_cells(const Scenario& s, const OccupancyGrid& g) {
  std::vector<std::uint8_t> cells(static_cast<std::size_t>(g.width) * static_cast<std::size_t>(g.height), 0);
  for (const Obstacle& o : s.obstacles) {
    const std::vector<Vec2> v = obstacle_outline(o);
    const std::size_t n = v.size(), edges = obstacle_is_closed(o) ? n : n - 1;
    for (std::size_t e = 0; e < edges; ++e) {
      const Vec2 a = v[e], b = v[(e + 1) % n];
      const int samples = std::max(1, static_cast<int>(std::ceil((b - a).norm() / (0.3 * g.cell))));
      for (int i = 0; i <= samples; ++i) {
        const auto [x, y] = g.cell_of(a + (b - a) * (static_cast<double>(i) / samples));
        if (g.inside(x, y)) cells[static_cast<std::size_t>(g.index(x, y))] = 1;
      }
    }
    if (!obstacle_is_solid(o)) continue;
    for (int y = 0; y < g.height; ++y)
      for (int x = 0; x < g.width; ++x)
        if (point_in_polygon(v, g.centre(x, y))) cells[static_cast<std::size_t>(g.index(x, y))] = 1;
  }
  return cells;
}

// A random star-shaped polygon (no crossing edges), some vertices exactly on cell centres' rows.
PolygonObstacle random_polygon(std::mt19937_64& rng, const Vec2& centre, int vertices) {
  std::uniform_real_distribution<double> radius(0.2, 3.0), jitter(-0.2, 0.2);
  PolygonObstacle p;
  for (int i = 0; i < vertices; ++i) {
    const double angle = 2.0 * kPi * (i + 0.5 + jitter(rng)) / vertices;
    Vec2 q = centre + radius(rng) * Vec2(std::cos(angle), std::sin(angle));
    if (i % 3 == 0) q.y() = std::round(q.y() * 10.0 - 0.5) / 10.0 + 0.05;  // on a row of centres
    p.vertices.push_back(q);
  }
  return p;
}

TEST(PlannerGrid, EdgeRasterisationMarksTheCellsOfTheCellByCellTest) {
  std::mt19937_64 rng(7);
  for (int round = 0; round < 20; ++round) {
    Scenario s = test::corridor();
    s.bounds = {{-1.0, -2.0}, {11.3, 9.7}};
    s.obstacles.clear();
    std::uniform_real_distribution<double> x(-2.0, 12.0), y(-3.0, 10.0), angle(-kPi, kPi);
    for (int i = 0; i < 6; ++i) s.obstacles.push_back(random_polygon(rng, Vec2(x(rng), y(rng)), 3 + i * 5));
    s.obstacles.push_back(BoxObstacle{Vec2(x(rng), y(rng)), Vec2(1.3, 0.4), angle(rng)});
    s.obstacles.push_back(CircleObstacle{Vec2(x(rng), y(rng)), 0.9});
    s.obstacles.push_back(WallObstacle{{{0.0, 0.0}, {5.0, 5.0}, {7.0, 1.0}}, true});  // closed walls stay thin
    const OccupancyGrid frame = build_occupancy_grid(s, 0.1);
    ASSERT_GT(frame.width, 100);
    const std::vector<std::uint8_t> expected = reference_cells(s, frame), got = obstacle_cells(s, frame);
    ASSERT_EQ(got.size(), expected.size());
    std::size_t differ = 0, inside = 0;
    for (std::size_t i = 0; i < got.size(); ++i) {
      differ += got[i] != expected[i] ? 1 : 0;
      inside += expected[i];
    }
    EXPECT_EQ(differ, 0u) << "round " << round;
    EXPECT_GT(inside, 1000u);  // the polygons do cover cells
  }
}

// e0's path and the measures' shortest path differ in their costs, not in their map: one grid.
TEST(PlannerGrid, PlansOfOneMapShareOneGrid) {
  Scenario s = test::corridor();
  PlanCache cache;
  PlannerConfig e0, shortest;
  shortest.wall_cost = 0.0;
  shortest.comfort_m = shortest.clearance_m + 0.01;
  const auto a = cache.plan(s, s.robot_start.position, s.goal.position, e0);
  const auto b = cache.plan(s, s.robot_start.position, s.goal.position, shortest);
  ASSERT_TRUE(a && b);
  EXPECT_EQ(cache.plans_made(), 2u);
  EXPECT_EQ(cache.grids_built(), 1u);
  // The same path as planning without the cache.
  const auto direct = plan_path(s, s.robot_start.position, s.goal.position, shortest);
  ASSERT_TRUE(direct);
  EXPECT_EQ(direct->points, b->points);
}

// Threads of an evaluation that start together wait for the one plan being made.
TEST(PlannerGrid, ThreadsAskingAtOnceMakeOnePlan) {
  Scenario s = test::corridor();
  s.bounds = {{0.0, 0.0}, {80.0, 80.0}};  // a larger grid, so the first plan takes a while
  s.goal.position = {75.0, 75.0};
  PlanCache cache;
  std::vector<std::thread> threads;
  std::vector<std::size_t> lengths(4, 0);
  for (std::size_t t = 0; t < lengths.size(); ++t)
    threads.emplace_back([&, t] {
      const auto p = cache.plan(s, s.robot_start.position, s.goal.position, {});
      lengths[t] = p ? p->points.size() : 0;
    });
  for (std::thread& t : threads) t.join();
  EXPECT_EQ(cache.plans_made(), 1u);
  EXPECT_EQ(cache.grids_built(), 1u);
  for (const std::size_t n : lengths) EXPECT_GT(n, 1u);
}

}  // namespace
}  // namespace sfgm
