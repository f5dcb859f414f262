#pragma once
// A uniform grid over the scenario's obstacles for the geometric checks, so that checking
// every route leg and waypoint against every obstacle costs what lies near them, not
// legs x obstacle edges (docs/SCENARIO.md, "Limits"). Internal to the scenario checks.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "core/base/scenario.hpp"

namespace sfgm::scenario_detail {

class ObstacleIndex {
 public:
  // Indexes the obstacles for which `use[i]` is true. Queries are exact for any radius up to
  // `max_radius_m`.
  ObstacleIndex(const std::vector<Obstacle>& obstacles, const std::vector<bool>& use, double max_radius_m);

  // The lowest index of an indexed obstacle that contains p or is closer than radius to it.
  std::optional<std::size_t> first_near_point(const Vec2& p, double radius_m);
  // An indexed obstacle closer than radius to the segment ab (the first edge found, going
  // from a's end; else the lowest index of a circle), for a segment whose ends are inside no
  // solid obstacle. Stopping at the first find keeps a route that crosses every wall cheap.
  std::optional<std::size_t> first_near_segment(const Vec2& a, const Vec2& b, double radius_m);

  // Work done so far (cells visited, edges looked at, 4 per exact distance test, one per
  // vertex of a containment test): what kMaxCheckWork bounds.
  std::uint64_t work() const { return work_; }

 private:
  struct Edge {
    Vec2 a, b;
    std::size_t obstacle;
  };
  struct Grid {
    Vec2 origin;
    double cell_m = 1.0;
    int columns = 1, rows = 1;
    std::vector<std::uint32_t> start;  // per cell, into items (CSR layout), size cells + 1
    std::vector<std::uint32_t> items;
    int column(double x) const;
    int row(double y) const;
  };
  template <class Visit>
  static void cells_of_segment(const Grid& g, const Vec2& a, const Vec2& b, double reach, Visit visit);
  template <class Visit>
  static void cells_of_box(const Grid& g, const Vec2& low, const Vec2& high, Visit visit);
  template <class Each>
  static void fill(Grid& g, std::size_t count, Each each);
  bool first_visit(std::vector<std::uint32_t>& stamps, std::uint32_t item);

  const std::vector<Obstacle>& obstacles_;
  std::vector<Edge> edges_;
  std::vector<std::size_t> wide_;  // solids and circles, registered by their box in coarse_
  Grid fine_, coarse_;
  std::vector<std::uint32_t> edge_stamp_, wide_stamp_;
  std::uint32_t query_ = 0;
  std::uint64_t work_ = 0;
};

}  // namespace sfgm::scenario_detail
