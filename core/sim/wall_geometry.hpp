#pragma once
// The static obstacles as the people see them: for the wall term of the social force
// (pedestrian_forces.cpp) and for their bodies' contacts (people_bodies.hpp).
#include <cmath>
#include <cstddef>
#include <vector>

#include "core/base/scenario.hpp"
#include "core/sim/pedestrian_model.hpp"

namespace sfgm {

// The static obstacles as the wall term sees them: segments of every outline (a shared
// corner belongs to one segment only, so it pushes once; the far faces of a solid shape do
// not push through it) and exact circles. Built once.
struct WallGeometry {
  struct Segment {
    Vec2 a{0, 0}, b{0, 0};
    bool skip_a = false;         // a is the previous segment's b
    bool skip_b = false;         // b is the first segment's a (closing edge)
    Vec2 outward{0, 0};          // solid outlines: faces push only to their outer side; zero for walls
    Vec2 low{0, 0}, high{0, 0};  // the bounding box of a-b: far from it, far from the segment
    int outline = 0;             // the index of its outline
  };
  std::vector<Segment> segments;
  // Each obstacle's segments [begin, end), in order, and their bounding box.
  struct Outline {
    Vec2 low{0, 0}, high{0, 0};
    std::size_t begin = 0, end = 0;
    int obstacle = 0;  // its index in the scenario's obstacles
  };
  std::vector<Outline> outlines;
  std::vector<CircleObstacle> circles;
  std::vector<int> circle_obstacles;  // each circle's index in the scenario's obstacles
  // Beyond the cut-off by this much from a bounding box, an obstacle is surely beyond it
  // (far above the rounding of the exact distance).
  double far_margin_m = 1e-6;

  // Which parts lie near each cell of a grid over the obstacles (built once): a cell lists, in
  // ascending order, the segments and circles whose bounding box comes within reach_m of any of
  // its points. So a query of up to reach_m visits the parts near it only, in the order of a
  // visit of all (the sums keep their bits); a point outside the grid is beyond reach_m of all.
  struct Near {
    const int *segments_first = nullptr, *segments_last = nullptr;
    const int *circles_first = nullptr, *circles_last = nullptr;
  };
  double grid_reach_m = 0.0;
  Vec2 grid_origin{0, 0};
  double grid_cell_m = 1.0, grid_inverse_cell = 1.0;
  int grid_columns = 0, grid_rows = 0;
  std::vector<int> cell_segments_begin, cell_segments, cell_circles_begin, cell_circles;
  std::vector<int> all_segments, all_circles;  // 0, 1, 2, ...: a query beyond the grid's reach
  // The parts that may lie within `reach` of p: those of p's cell, or every part for a reach
  // beyond the grid's. Inline: every person asks it for his wall term and his contacts at every
  // sub-step.
  Near near(const Vec2& p, double reach) const {
    if (!(reach <= grid_reach_m))
      return {all_segments.data(), all_segments.data() + all_segments.size(), all_circles.data(),
              all_circles.data() + all_circles.size()};
    const double fx = std::floor((p.x() - grid_origin.x()) * grid_inverse_cell);
    const double fy = std::floor((p.y() - grid_origin.y()) * grid_inverse_cell);
    if (!(fx >= 0.0 && fx < grid_columns && fy >= 0.0 && fy < grid_rows)) return {};
    const auto cell = static_cast<std::size_t>(static_cast<int>(fy) * grid_columns + static_cast<int>(fx));
    const int* listed_segments = cell_segments.data();
    const int* listed_circles = cell_circles.data();
    return {listed_segments + cell_segments_begin[cell], listed_segments + cell_segments_begin[cell + 1],
            listed_circles + cell_circles_begin[cell], listed_circles + cell_circles_begin[cell + 1]};
  }
};
// The obstacles of a scenario; the grid answers queries of up to `reach_m` (the wall term's
// cut-off and its margin by default).
WallGeometry wall_geometry(const Scenario& scenario, double reach_m = PedestrianModel{}.wall_cutoff_m);
// Sum over the wall segments and circles within the cutoff of W exp((r_i - d_iW)/B_W) n_iW,
// each from its nearest point (so both sides of a corridor act).
Vec2 wall_repulsion(const WallGeometry& walls, const Vec2& position, double radius_m, const PedestrianModel& model);
Vec2 wall_repulsion(const Scenario& scenario, const Vec2& position, double radius_m, const PedestrianModel& model);

}  // namespace sfgm
