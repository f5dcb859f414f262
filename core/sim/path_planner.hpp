#pragma once
// Global path on the static map: the desired direction e0 of eq. (1) points along it, and the
// editor's reachability check uses it. A* over an occupancy grid of the scenario's obstacles,
// inflated by the robot's clearance, with a cost that keeps the path off the walls.
#include <optional>
#include <vector>

#include "core/base/scenario.hpp"
#include "core/sim/planner_grid.hpp"

namespace sfgm {

struct PlannerConfig {
  double cell_m = 0.1;
  double clearance_m = 0.3;  // the P3DX's half diagonal (0.296 m): closer cells are blocked
  double comfort_m = 1.0;    // cells closer than this to a wall cost extra
  double wall_cost = 4.0;    // extra cost per cell at the clearance, falling to 0 at comfort
};

struct Path {
  std::vector<Vec2> points;  // start ... goal, smoothed
  double length_m() const;
};

// Empty when the goal cannot be reached by a body of the clearance's size.
std::optional<Path> plan_path(const Scenario& scenario, const Vec2& from, const Vec2& to,
                              const PlannerConfig& config = {});
// The same on a grid already built (build_occupancy_grid at config.cell_m): the plans of one
// map share it.
std::optional<Path> plan_path(const OccupancyGrid& grid, const Vec2& from, const Vec2& to, const PlannerConfig& config);

// People who stand for the whole episode (kind static) are planned round like a cabinet: the
// scenario with each of them added as a circular obstacle, for planning only.
bool has_standing_people(const Scenario& scenario);
Scenario with_standing_people(const Scenario& scenario);

// Follows a path: the point `lookahead_m` further along the path than the closest point to
// `position`, searching forward from the last progress so the follower never skips back.
class PathFollower {
 public:
  PathFollower() = default;
  explicit PathFollower(Path path, double lookahead_m = 1.2);
  Vec2 local_goal(const Vec2& position);
  const Path& path() const { return path_; }
  bool empty() const { return path_.points.empty(); }

 private:
  Path path_;
  std::vector<double> arc_m_;
  double lookahead_m_ = 1.2;
  std::size_t progress_ = 0;
};

}  // namespace sfgm
