// The obstacles' grid (core/sim/wall_geometry.hpp): the wall term through the grid's cells is
// the wall term over every part, bit for bit, on the shipped scenarios and drawn obstacles.
#include <gtest/gtest.h>

#include <random>

#include "core/base/source_dir.hpp"
#include "core/io/scenario_io.hpp"
#include "core/sim/pedestrians.hpp"

namespace sfgm {
namespace {

// A geometry whose grid answers nothing: every query visits all the parts.
WallGeometry without_grid(const Scenario& s) { return wall_geometry(s, -10.0); }

void expect_same_wall_term(const Scenario& s, int points, int min_pushed) {
  const WallGeometry grid = wall_geometry(s), all = without_grid(s);
  ASSERT_GT(grid.grid_columns, 0) << s.name;
  const PedestrianModel model;
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> x(s.bounds.min.x() - 3.0, s.bounds.max.x() + 3.0);
  std::uniform_real_distribution<double> y(s.bounds.min.y() - 3.0, s.bounds.max.y() + 3.0);
  int pushed = 0;
  for (int k = 0; k < points; ++k) {
    const Vec2 p(x(rng), y(rng));
    const Vec2 a = wall_repulsion(grid, p, 0.25, model), b = wall_repulsion(all, p, 0.25, model);
    ASSERT_EQ(a.x(), b.x()) << s.name << " at " << p.transpose();
    ASSERT_EQ(a.y(), b.y()) << s.name << " at " << p.transpose();
    pushed += a.squaredNorm() > 0.0;
  }
  EXPECT_GE(pushed, min_pushed) << s.name;  // the points do come near the obstacles
}

TEST(WallGrid, TheWallTermThroughTheGridIsTheTermOverEveryPart) {
  for (const char* name : {"test_indoor", "test_outdoor", "test_narrow", "train_indoor", "train_narrow"})
    expect_same_wall_term(load_scenario(source_dir() / "scenarios" / (std::string(name) + ".json")), 20000, 1000);
}

// Parts listed only in the cells near them: a cell far from a lone pillar lists nothing.
TEST(WallGrid, ACellListsOnlyThePartsNearIt) {
  Scenario s;
  s.bounds = {{0.0, 0.0}, {40.0, 40.0}};
  s.obstacles = {CircleObstacle{{5.0, 5.0}, 0.5}, CircleObstacle{{35.0, 35.0}, 0.5}};
  const WallGeometry g = wall_geometry(s);
  const WallGeometry::Near near = g.near({5.0, 7.0}, 2.0);
  ASSERT_EQ(near.circles_last - near.circles_first, 1);
  EXPECT_EQ(*near.circles_first, 0);
  const WallGeometry::Near far = g.near({20.0, 20.0}, 2.0);
  EXPECT_EQ(far.circles_last - far.circles_first, 0);
  EXPECT_EQ(g.near({-50.0, 5.0}, 2.0).circles_first, nullptr);                         // outside the grid: nothing
  const WallGeometry::Near beyond_reach = g.near({20.0, 20.0}, g.grid_reach_m + 1.0);  // every part
  EXPECT_EQ(beyond_reach.circles_last - beyond_reach.circles_first, 2);
  expect_same_wall_term(s, 5000, 20);
}

}  // namespace
}  // namespace sfgm
