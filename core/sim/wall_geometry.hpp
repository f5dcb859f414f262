#pragma once
// The static obstacles as the people see them: for the wall term of the social force
// (pedestrian_forces.cpp) and for their bodies' contacts (people_bodies.hpp).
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
};
WallGeometry wall_geometry(const Scenario& scenario);
// Sum over the wall segments and circles within the cutoff of W exp((r_i - d_iW)/B_W) n_iW,
// each from its nearest point (so both sides of a corridor act).
Vec2 wall_repulsion(const WallGeometry& walls, const Vec2& position, double radius_m, const PedestrianModel& model);
Vec2 wall_repulsion(const Scenario& scenario, const Vec2& position, double radius_m, const PedestrianModel& model);

}  // namespace sfgm
