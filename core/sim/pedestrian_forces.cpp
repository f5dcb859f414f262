// The wall term of the crowd and the partner (Helbing, Farkas & Vicsek 2000): the static
// obstacles as segments and circles, prepared once, and the repulsion from them. The
// pairwise terms between agents are in social_terms.hpp.
#include <algorithm>
#include <cmath>
#include <numeric>
#include <variant>

#include "core/sim/obstacle_geometry.hpp"
#include "core/sim/pedestrians.hpp"

namespace sfgm {
namespace {

Vec2 repulsion_from_point(const Vec2& position, const Vec2& surface_point, double distance_m, double radius_m,
                          const PedestrianModel& m) {
  if (distance_m < 1e-9 || distance_m > m.wall_cutoff_m) return {0.0, 0.0};
  const Vec2 n = (position - surface_point) / distance_m;  // n_iW: wall -> person
  return m.wall_strength_mps2 * std::exp((radius_m - distance_m) / m.wall_range_m) * n;
}

}  // namespace

namespace {

// Every part's bounding box widened by the reach, put into each cell it covers (a counting
// sort, parts in ascending order within each cell).
void fill_part_cells(const WallGeometry& g, const std::vector<std::pair<Vec2, Vec2>>& boxes, std::vector<int>& begin,
                     std::vector<int>& entries) {
  const std::size_t cells = static_cast<std::size_t>(g.grid_columns) * static_cast<std::size_t>(g.grid_rows);
  begin.assign(cells + 1, 0);
  auto range = [&g](const std::pair<Vec2, Vec2>& box, int& c0, int& c1, int& r0, int& r1) {
    const double w = g.grid_reach_m;
    // The query's own expression (WallGeometry::near), monotone in the coordinate: a point
    // within the widened box falls in one of these cells.
    const double k = g.grid_inverse_cell;
    c0 = std::max(0, static_cast<int>(std::floor((box.first.x() - w - g.grid_origin.x()) * k)));
    r0 = std::max(0, static_cast<int>(std::floor((box.first.y() - w - g.grid_origin.y()) * k)));
    c1 = std::min(g.grid_columns - 1, static_cast<int>(std::floor((box.second.x() + w - g.grid_origin.x()) * k)));
    r1 = std::min(g.grid_rows - 1, static_cast<int>(std::floor((box.second.y() + w - g.grid_origin.y()) * k)));
  };
  for (const auto& box : boxes) {
    int c0, c1, r0, r1;
    range(box, c0, c1, r0, r1);
    for (int r = r0; r <= r1; ++r)
      for (int c = c0; c <= c1; ++c) ++begin[static_cast<std::size_t>(r * g.grid_columns + c) + 1];
  }
  for (std::size_t c = 1; c < begin.size(); ++c) begin[c] += begin[c - 1];
  entries.resize(static_cast<std::size_t>(begin.back()));
  std::vector<int> cursor(begin.begin(), begin.end() - 1);
  for (std::size_t k = 0; k < boxes.size(); ++k) {
    int c0, c1, r0, r1;
    range(boxes[k], c0, c1, r0, r1);
    for (int r = r0; r <= r1; ++r)
      for (int c = c0; c <= c1; ++c)
        entries[static_cast<std::size_t>(cursor[static_cast<std::size_t>(r * g.grid_columns + c)]++)] =
            static_cast<int>(k);
  }
}

void build_part_grid(WallGeometry& g, double reach_m) {
  g.all_segments.resize(g.segments.size());
  g.all_circles.resize(g.circles.size());
  std::iota(g.all_segments.begin(), g.all_segments.end(), 0);
  std::iota(g.all_circles.begin(), g.all_circles.end(), 0);
  std::vector<std::pair<Vec2, Vec2>> segment_boxes, circle_boxes;
  for (const WallGeometry::Segment& s : g.segments) segment_boxes.emplace_back(s.low, s.high);
  for (const CircleObstacle& c : g.circles)
    circle_boxes.emplace_back(c.center - Vec2(c.radius_m, c.radius_m), c.center + Vec2(c.radius_m, c.radius_m));
  if (segment_boxes.empty() && circle_boxes.empty()) return;  // no cells: every query is empty
  // A margin far above the rounding of the widened boxes and of the distances tested.
  g.grid_reach_m = reach_m + g.far_margin_m + 1e-6;
  Vec2 low = (segment_boxes.empty() ? circle_boxes : segment_boxes).front().first, high = low;
  for (const auto* boxes : {&segment_boxes, &circle_boxes})
    for (const auto& [a, b] : *boxes) low = low.cwiseMin(a), high = high.cwiseMax(b);
  g.grid_origin = low - Vec2(g.grid_reach_m, g.grid_reach_m);
  const Vec2 size = high - low + Vec2(2.0 * g.grid_reach_m, 2.0 * g.grid_reach_m);
  // Cells as wide as the reach, at most 2^16 of them (a larger site gets coarser cells).
  g.grid_cell_m = std::max({g.grid_reach_m, std::sqrt(size.x() * size.y() / 65536.0), 1e-3});
  g.grid_inverse_cell = 1.0 / g.grid_cell_m;
  g.grid_columns = std::max(1, static_cast<int>(std::ceil(size.x() / g.grid_cell_m)));
  g.grid_rows = std::max(1, static_cast<int>(std::ceil(size.y() / g.grid_cell_m)));
  fill_part_cells(g, segment_boxes, g.cell_segments_begin, g.cell_segments);
  fill_part_cells(g, circle_boxes, g.cell_circles_begin, g.cell_circles);
}

}  // namespace

WallGeometry wall_geometry(const Scenario& scenario, double reach_m) {
  WallGeometry g;
  for (std::size_t index = 0; index < scenario.obstacles.size(); ++index) {
    const Obstacle& obstacle = scenario.obstacles[index];
    if (const auto* circle = std::get_if<CircleObstacle>(&obstacle)) {
      g.circles.push_back(*circle);
      g.circle_obstacles.push_back(static_cast<int>(index));
      continue;
    }
    const std::vector<Vec2> outline = obstacle_outline(obstacle);
    const std::size_t n = outline.size();
    const std::size_t first = g.segments.size();
    if (n == 1) g.segments.push_back({outline[0], outline[0], false, false, {0.0, 0.0}, outline[0], outline[0]});
    const bool closed = obstacle_is_closed(obstacle) && n >= 3;
    const std::size_t edges = n < 2 ? 0 : closed ? n : n - 1;
    double twice_area = 0.0;  // > 0: counter-clockwise
    for (std::size_t i = 0; closed && i < n; ++i) {
      const Vec2& p = outline[i];
      const Vec2& q = outline[(i + 1) % n];
      twice_area += p.x() * q.y() - q.x() * p.y();
    }
    for (std::size_t i = 0; i < edges; ++i) {
      WallGeometry::Segment seg{outline[i], outline[(i + 1) % n], i > 0, closed && i + 1 == edges, {0.0, 0.0}};
      seg.low = seg.a.cwiseMin(seg.b);
      seg.high = seg.a.cwiseMax(seg.b);
      if (closed && obstacle_is_solid(obstacle)) {  // a closed wall (a room) pushes from both sides
        const Vec2 along = seg.b - seg.a;
        const Vec2 right(along.y(), -along.x());  // outward of a counter-clockwise outline
        seg.outward = unit_or_zero(twice_area > 0.0 ? right : Vec2(-right));
      }
      g.segments.push_back(seg);
    }
    if (g.segments.size() == first) continue;
    WallGeometry::Outline box{g.segments[first].low, g.segments[first].high, first, g.segments.size(),
                              static_cast<int>(index)};
    for (std::size_t k = first; k < box.end; ++k) {
      box.low = box.low.cwiseMin(g.segments[k].low);
      box.high = box.high.cwiseMax(g.segments[k].high);
    }
    for (std::size_t k = first; k < box.end; ++k) g.segments[k].outline = static_cast<int>(g.outlines.size());
    g.outlines.push_back(box);
  }
  // The exact distances round by a few units in the last place of the coordinates.
  double largest_m = 0.0;
  for (const WallGeometry::Segment& seg : g.segments)
    largest_m = std::max({largest_m, seg.a.cwiseAbs().maxCoeff(), seg.b.cwiseAbs().maxCoeff()});
  for (const CircleObstacle& c : g.circles)
    largest_m = std::max(largest_m, c.center.cwiseAbs().maxCoeff() + c.radius_m);
  g.far_margin_m = 1e-6 + 1e-9 * largest_m;
  build_part_grid(g, reach_m);
  return g;
}

Vec2 wall_repulsion(const WallGeometry& walls, const Vec2& position, double radius_m, const PedestrianModel& m) {
  // Obstacles whose bounding box is beyond the cut-off (with a margin far above the rounding
  // of the exact distance) are skipped unmeasured: they add nothing below either. Adding a
  // zero would not change `total`, which starts at +0 and so is never -0.
  const double far2 = (m.wall_cutoff_m + walls.far_margin_m) * (m.wall_cutoff_m + walls.far_margin_m);
  auto beyond = [&](const Vec2& low, const Vec2& high) {
    return (low - position).cwiseMax(position - high).cwiseMax(0.0).squaredNorm() > far2;
  };
  Vec2 total(0.0, 0.0);
  // The grid's parts near him, in the order of all of them (the parts it leaves out are beyond
  // the cut-off, skipped below too).
  const WallGeometry::Near near = walls.near(position, m.wall_cutoff_m + walls.far_margin_m);
  for (const int* k = near.segments_first; k != near.segments_last; ++k) {
    const WallGeometry::Segment& s = walls.segments[static_cast<std::size_t>(*k)];
    if (beyond(s.low, s.high)) continue;
    Vec2 closest;
    const double d = distance_to_segment(s.a, s.b, position, &closest);
    if (d > m.wall_cutoff_m) continue;
    if (s.skip_a && closest == s.a) continue;  // the corner pushes once
    if (s.skip_b && closest == s.b) continue;
    if ((position - s.a).dot(s.outward) < 0.0) continue;  // behind a solid's face
    total += repulsion_from_point(position, closest, d, radius_m, m);
  }
  for (const int* k = near.circles_first; k != near.circles_last; ++k) {
    const CircleObstacle& c = walls.circles[static_cast<std::size_t>(*k)];
    const Vec2 offset = position - c.center;
    const double far_m = c.radius_m + m.wall_cutoff_m + walls.far_margin_m;
    if (offset.squaredNorm() > far_m * far_m) continue;
    const double r = offset.norm();
    if (r < 1e-9) continue;
    const double d = std::max(0.0, r - c.radius_m);
    total += repulsion_from_point(position, c.center + offset * (c.radius_m / r), d, radius_m, m);
  }
  return total;
}

Vec2 wall_repulsion(const Scenario& scenario, const Vec2& position, double radius_m, const PedestrianModel& m) {
  return wall_repulsion(wall_geometry(scenario), position, radius_m, m);
}

}  // namespace sfgm
