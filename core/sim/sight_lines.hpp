#pragma once
// The obstacles' outline edges in a uniform grid, for straight-line queries along a run:
// whether a line between two points crosses an outline (the robot's view of its partner), and
// how far a ray goes before it meets one (the free width of a passage). Built once per
// episode; a query visits only the cells its line passes through, so its cost does not grow
// with the number of obstacles elsewhere (docs/MODEL.md, "Waiting where the partner would go
// out of sight", "Giving way before a narrow passage").
#include <cstdint>
#include <vector>

#include "core/base/scenario.hpp"

namespace sfgm {

class SightLines {
 public:
  SightLines(const std::vector<Obstacle>& obstacles, const Bounds& bounds);

  // True when no outline edge crosses the segment ab (a line that only grazes an edge along
  // its own direction is clear), the same answer as line_of_sight() for two points outside
  // every solid obstacle.
  bool clear(const Vec2& a, const Vec2& b) const;
  // How far the ray from `from` along the unit vector `direction` goes before it meets an
  // outline edge, at most max_m.
  double free_distance(const Vec2& from, const Vec2& direction, double max_m) const;

 private:
  struct Edge {
    Vec2 from, to;
  };
  // Calls visit(cell index) for each grid cell the segment ab passes through, from a's end;
  // stops early when visit returns false.
  template <class Visit>
  void cells_along(const Vec2& a, const Vec2& b, Visit visit) const;
  // The segment ab's first crossing with an edge, as the fraction of ab (kNoCrossing when none); with
  // `any`, the first one found instead.
  double first_crossing(const Vec2& a, const Vec2& b, bool any) const;

  std::vector<Edge> edges_;
  Vec2 origin_{0.0, 0.0};
  double cell_m_ = 1.0;
  int columns_ = 1, rows_ = 1;
  std::vector<std::uint32_t> cell_start_;  // per cell, into cell_edges_ (CSR), size cells + 1
  std::vector<std::uint32_t> cell_edges_;
};

}  // namespace sfgm
