// The grid of obstacle_index.hpp. Two grids over the obstacles' extent: a fine one holding
// every outline edge in each cell it passes through, so that an edge within r of a point or
// segment is in a cell within r of it; and a coarse one holding each solid shape and circle
// by its bounding box, for containment and circles.
#include "core/io/obstacle_index.hpp"

#include <algorithm>
#include <cmath>
#include <variant>

#include "core/io/segment_geometry.hpp"
#include "core/sim/obstacle_geometry.hpp"

namespace sfgm::scenario_detail {
namespace {

constexpr int kMaxFineCells = 1024;  // a side: at most about a million cells
constexpr double kMinFineCell_m = 0.5;
constexpr double kMaxFineEntries = 4e7;  // edge-in-cell entries (160 MB at most)
constexpr int kCoarseCells = 64;

struct Box {
  Vec2 low{INFINITY, INFINITY}, high{-INFINITY, -INFINITY};
  void add(const Vec2& p) {
    low = low.cwiseMin(p);
    high = high.cwiseMax(p);
  }
};

Box box_of(const Obstacle& o, double circle_margin_m) {
  Box box;
  if (const auto* circle = std::get_if<CircleObstacle>(&o)) {
    const double r = circle->radius_m + circle_margin_m;
    box.add(circle->center - Vec2(r, r));
    box.add(circle->center + Vec2(r, r));
  } else {
    for (const Vec2& p : obstacle_outline(o)) box.add(p);
  }
  return box;
}

}  // namespace

namespace {

// The cell of grid coordinate t among n, clamped (NaN to the first).
int cell_of(double t, int n) {
  if (!(t >= 1.0)) return 0;
  if (t >= n - 1) return n - 1;
  return static_cast<int>(t);
}

}  // namespace

int ObstacleIndex::Grid::column(double x) const { return cell_of((x - origin.x()) / cell_m, columns); }

int ObstacleIndex::Grid::row(double y) const { return cell_of((y - origin.y()) / cell_m, rows); }

// Every cell with a point within `reach` (in each axis) of the segment, row by row: in each
// row the columns between the segment's leftmost and rightmost points over the row's y range
// widened by reach, widened by reach again. visit(row, first column, last column): the cells
// of a row are contiguous in the grid's lists, so a span costs one step however long it is.
template <class Visit>
void ObstacleIndex::cells_of_segment(const Grid& g, const Vec2& a, const Vec2& b, double reach, Visit visit) {
  const Vec2& low = a.y() <= b.y() ? a : b;
  const Vec2& high = a.y() <= b.y() ? b : a;
  const int r0 = g.row(low.y() - reach), r1 = g.row(high.y() + reach);
  const double dy = high.y() - low.y();
  const auto x_at = [&](double y) {
    return dy > 0.0 ? low.x() + (high.x() - low.x()) * std::clamp((y - low.y()) / dy, 0.0, 1.0) : low.x();
  };
  // From a's end to b's: a caller that stops at its first find finds what is nearest a.
  const bool upward = a.y() <= b.y();
  for (int k = 0; k <= r1 - r0; ++k) {
    const int r = upward ? r0 + k : r1 - k;
    const double y0 = r == r0 ? -INFINITY : g.origin.y() + r * g.cell_m - reach;
    const double y1 = r == r1 ? INFINITY : g.origin.y() + (r + 1) * g.cell_m + reach;
    double x0 = x_at(std::max(y0, low.y())), x1 = x_at(std::min(y1, high.y()));
    if (dy <= 0.0) x0 = low.x(), x1 = high.x();
    visit(r, g.column(std::min(x0, x1) - reach), g.column(std::max(x0, x1) + reach));
  }
}

template <class Visit>
void ObstacleIndex::cells_of_box(const Grid& g, const Vec2& low, const Vec2& high, Visit visit) {
  for (int c = g.column(low.x()); c <= g.column(high.x()); ++c)
    for (int r = g.row(low.y()); r <= g.row(high.y()); ++r) visit(c, r);
}

// Fills the grid's compressed lists from `each(item, visit)`, which visits an item's cells.
template <class Each>
void ObstacleIndex::fill(Grid& g, std::size_t count, Each each) {
  const std::size_t cells = static_cast<std::size_t>(g.columns) * static_cast<std::size_t>(g.rows);
  g.start.assign(cells + 1, 0);
  for (std::size_t i = 0; i < count; ++i)
    each(i, [&g](int c, int r) { ++g.start[static_cast<std::size_t>(r) * g.columns + c + 1]; });
  for (std::size_t k = 0; k < cells; ++k) g.start[k + 1] += g.start[k];
  g.items.resize(g.start[cells]);
  std::vector<std::uint32_t> next(g.start.begin(), g.start.end() - 1);
  for (std::size_t i = 0; i < count; ++i)
    each(i, [&](int c, int r) { g.items[next[static_cast<std::size_t>(r) * g.columns + c]++] = i; });
}

ObstacleIndex::ObstacleIndex(const std::vector<Obstacle>& obstacles, const std::vector<bool>& use, double max_radius_m)
    : obstacles_(obstacles) {
  Box extent;
  std::vector<Box> wide_boxes;
  for (std::size_t i = 0; i < obstacles.size(); ++i) {
    if (!use[i]) continue;
    const Obstacle& o = obstacles[i];
    // A circle is found by its box grown by twice the largest radius and a metre, so that no
    // rounding of a query's cells can miss it.
    const Box box = box_of(o, 2.0 * max_radius_m + 1.0);
    extent.add(box.low);
    extent.add(box.high);
    if (std::holds_alternative<CircleObstacle>(o) || obstacle_is_solid(o)) {
      wide_.push_back(i);
      wide_boxes.push_back(box);
    }
    if (std::holds_alternative<CircleObstacle>(o)) continue;
    const std::vector<Vec2> outline = obstacle_outline(o);
    const std::size_t n = outline.size();
    const std::size_t count = n < 2 ? 0 : obstacle_is_closed(o) ? n : n - 1;
    for (std::size_t k = 0; k < count; ++k) edges_.push_back({outline[k], outline[(k + 1) % n], i});
  }
  if (!(extent.low.x() <= extent.high.x())) extent = Box{{0.0, 0.0}, {1.0, 1.0}};
  const Vec2 size = extent.high - extent.low;
  const double side = std::max({size.x(), size.y(), 1.0});
  fine_.origin = coarse_.origin = extent.low;
  // Cells as small as the world allows, coarser when the edges would fill too many of them.
  fine_.cell_m = std::max(kMinFineCell_m, side / kMaxFineCells);
  double entries = 0.0;
  for (const Edge& e : edges_)
    entries += (std::abs(e.b.x() - e.a.x()) + std::abs(e.b.y() - e.a.y())) / fine_.cell_m + 2.0;
  if (entries > kMaxFineEntries) fine_.cell_m *= entries / kMaxFineEntries;
  coarse_.cell_m = std::max(fine_.cell_m, side / kCoarseCells);
  for (Grid* g : {&fine_, &coarse_}) {
    g->columns = std::max(1, static_cast<int>(std::ceil(size.x() / g->cell_m)) + 1);
    g->rows = std::max(1, static_cast<int>(std::ceil(size.y() / g->cell_m)) + 1);
  }
  fill(fine_, edges_.size(), [this](std::size_t e, auto visit) {
    cells_of_segment(fine_, edges_[e].a, edges_[e].b, 0.0, [&](int r, int c0, int c1) {
      for (int c = c0; c <= c1; ++c) visit(c, r);
    });
  });
  fill(coarse_, wide_.size(),
       [&](std::size_t w, auto visit) { cells_of_box(coarse_, wide_boxes[w].low, wide_boxes[w].high, visit); });
  edge_stamp_.assign(edges_.size(), 0);
  wide_stamp_.assign(wide_.size(), 0);
}

bool ObstacleIndex::first_visit(std::vector<std::uint32_t>& stamps, std::uint32_t item) {
  if (stamps[item] == query_) return false;
  stamps[item] = query_;
  return true;
}

std::optional<std::size_t> ObstacleIndex::first_near_point(const Vec2& p, double radius_m) {
  ++query_;
  std::size_t best = obstacles_.size();
  for (int c = fine_.column(p.x() - radius_m); c <= fine_.column(p.x() + radius_m); ++c)
    for (int r = fine_.row(p.y() - radius_m); r <= fine_.row(p.y() + radius_m); ++r) {
      const std::size_t cell = static_cast<std::size_t>(r) * fine_.columns + c;
      ++work_;
      for (std::uint32_t k = fine_.start[cell]; k < fine_.start[cell + 1]; ++k) {
        const Edge& e = edges_[fine_.items[k]];
        if (e.obstacle >= best || !first_visit(edge_stamp_, fine_.items[k])) continue;
        work_ += 4;
        if (distance_to_segment(e.a, e.b, p) < radius_m) best = e.obstacle;
      }
    }
  const std::size_t cell = static_cast<std::size_t>(coarse_.row(p.y())) * coarse_.columns + coarse_.column(p.x());
  for (std::uint32_t k = coarse_.start[cell]; k < coarse_.start[cell + 1]; ++k) {
    const std::size_t i = wide_[coarse_.items[k]];
    if (i >= best) continue;
    const Obstacle& o = obstacles_[i];
    if (const auto* circle = std::get_if<CircleObstacle>(&o)) {
      ++work_;
      if ((p - circle->center).norm() - circle->radius_m < radius_m) best = i;
    } else {
      work_ += obstacle_outline(o).size();
      if (point_inside_obstacle(o, p)) best = i;
    }
  }
  return best < obstacles_.size() ? std::optional<std::size_t>(best) : std::nullopt;
}

std::optional<std::size_t> ObstacleIndex::first_near_segment(const Vec2& a, const Vec2& b, double radius_m) {
  ++query_;
  std::size_t best = obstacles_.size();
  bool found = false;
  const auto near_edges = [&](std::uint32_t from, std::uint32_t to) {
    ++work_;
    for (std::uint32_t k = from; k < to && !found; ++k) {
      const Edge& e = edges_[fine_.items[k]];
      if (!first_visit(edge_stamp_, fine_.items[k])) continue;
      ++work_;
      // The edge's midpoint first: farther than half the edge plus the radius, none of it is near.
      if (distance_to_segment(a, b, 0.5 * (e.a + e.b)) >= 0.5 * (e.b - e.a).norm() + radius_m) continue;
      work_ += 4;
      if (segment_segment_distance(a, b, e.a, e.b) < radius_m) best = e.obstacle, found = true;
    }
  };
  cells_of_segment(fine_, a, b, radius_m, [&](int r, int c0, int c1) {
    if (found) return;
    const std::size_t row = static_cast<std::size_t>(r) * fine_.columns;
    near_edges(fine_.start[row + c0], fine_.start[row + c1 + 1]);
  });
  const auto near_circles = [&](std::uint32_t from, std::uint32_t to) {
    for (std::uint32_t k = from; k < to; ++k) {
      const std::size_t i = wide_[coarse_.items[k]];
      const auto* circle = std::get_if<CircleObstacle>(&obstacles_[i]);
      if (!circle || i >= best || !first_visit(wide_stamp_, coarse_.items[k])) continue;
      ++work_;
      if (distance_to_segment(a, b, circle->center) - circle->radius_m < radius_m) best = i;
    }
  };
  cells_of_segment(coarse_, a, b, 0.0, [&](int r, int c0, int c1) {
    if (found) return;
    const std::size_t row = static_cast<std::size_t>(r) * coarse_.columns;
    near_circles(coarse_.start[row + c0], coarse_.start[row + c1 + 1]);
  });
  return best < obstacles_.size() ? std::optional<std::size_t>(best) : std::nullopt;
}

}  // namespace sfgm::scenario_detail
