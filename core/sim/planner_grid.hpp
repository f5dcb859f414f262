#pragma once
// The global path planner's occupancy grid: every cell's clearance (distance from its centre to
// the nearest obstacle), built once per map and shared by every plan on it (e0's path and the
// measures' shortest path, PlanCache). Obstacles are rasterised by their edges: a polygon's
// inside is filled row by row from the rows its edges cross, so the work grows with the edges
// and the cells they cover, not with a polygon's bounding box times its vertex count.
#include <cmath>
#include <cstdint>
#include <utility>
#include <vector>

#include "core/base/scenario.hpp"

namespace sfgm {

// The grid holds at most this many cells (16 MB of clearances): bounds that would need more
// at PlannerConfig::cell_m get a coarser grid instead (a 1000 m square: 0.5 m cells).
constexpr long long kMaxPlannerCells = 4'000'000;

struct OccupancyGrid {
  Vec2 origin;
  double cell = 0.1;
  int width = 0, height = 0;
  std::vector<float> clearance;  // distance from each cell centre to the nearest obstacle

  int index(int x, int y) const { return y * width + x; }
  Vec2 centre(int x, int y) const { return origin + Vec2((x + 0.5) * cell, (y + 0.5) * cell); }
  bool inside(int x, int y) const { return x >= 0 && y >= 0 && x < width && y < height; }
  // Points far outside (or not finite) map to -1, never to an int the cast cannot hold.
  std::pair<int, int> cell_of(const Vec2& p) const {
    const auto axis = [this](double offset, int size) {
      const double c = std::floor(offset / cell);
      return c >= 0.0 && c < static_cast<double>(size) ? static_cast<int>(c) : -1;
    };
    return {axis(p.x() - origin.x(), width), axis(p.y() - origin.y(), height)};
  }
};

// The cells an obstacle covers (1) on an empty grid of the given frame: each edge sampled every
// 0.3 cells, and a solid obstacle's cells whose centre lies inside it (point_in_polygon's
// crossing rule, evaluated row by row).
std::vector<std::uint8_t> obstacle_cells(const Scenario& scenario, const OccupancyGrid& frame);

// The grid's frame for these bounds (origin, cell, size; no clearances): where
// build_occupancy_grid puts its cells.
OccupancyGrid occupancy_frame(const Bounds& bounds, double cell_m);

// The steps rasterising the obstacle on that frame takes (edge samples, and the rows a solid
// obstacle's edges cross): what kMaxPlannerWork bounds (core/io/scenario_limits.hpp).
std::uint64_t rasterising_work(const Obstacle& obstacle, const OccupancyGrid& frame);

// The grid of the scenario's bounds at cell_m (or coarser, kMaxPlannerCells), with clearances
// from a chamfer distance transform. Empty (width 0) when the bounds have no area.
OccupancyGrid build_occupancy_grid(const Scenario& scenario, double cell_m);

}  // namespace sfgm
