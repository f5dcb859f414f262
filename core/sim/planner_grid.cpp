#include "core/sim/planner_grid.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/sim/obstacle_geometry.hpp"

namespace sfgm {
namespace {

// The grid's cell size: the configured one, or coarser where the bounds would need more than
// kMaxPlannerCells cells at it (sizes computed in 64-bit floating point, never in int).
double grid_cell_m(const Bounds& b, double cell_m) {
  const double w = b.max.x() - b.min.x(), h = b.max.y() - b.min.y();
  if (!(w > 0.0) || !(h > 0.0) || !std::isfinite(w) || !std::isfinite(h)) return 0.0;
  double cell = cell_m;
  while (std::ceil(w / cell) * std::ceil(h / cell) > static_cast<double>(kMaxPlannerCells))
    cell *=
        std::max(1.01, std::sqrt(std::ceil(w / cell) * std::ceil(h / cell) / static_cast<double>(kMaxPlannerCells)));
  return cell;
}

void mark_edges(const std::vector<Vec2>& outline, bool closed, const OccupancyGrid& g, std::vector<std::uint8_t>& out) {
  const std::size_t n = outline.size();
  const std::size_t edges = closed ? n : (n == 0 ? 0 : n - 1);
  for (std::size_t e = 0; e < edges && n >= 2; ++e) {
    const Vec2 a = outline[e], b = outline[(e + 1) % n];
    const double wanted = std::ceil((b - a).norm() / (0.3 * g.cell));
    const int samples = wanted >= 1.0 && wanted < 1e7 ? static_cast<int>(wanted) : wanted >= 1e7 ? 10'000'000 : 1;
    for (int i = 0; i <= samples; ++i) {
      const auto [x, y] = g.cell_of(a + (b - a) * (static_cast<double>(i) / samples));
      if (g.inside(x, y)) out[static_cast<std::size_t>(g.index(x, y))] = 1;
    }
  }
}

// The first index in [0, size] whose centre coordinate is >= v; centre(i) is the exact
// expression OccupancyGrid::centre evaluates, so the answer agrees with it bit for bit.
template <class Centre>
int first_at_or_above(double v, double origin, double cell, int size, const Centre& centre) {
  const double guess = std::ceil((v - origin) / cell - 0.5);
  int i = !(guess > 0.0) ? 0 : guess >= static_cast<double>(size) ? size : static_cast<int>(guess);
  while (i > 0 && centre(i - 1) >= v) --i;
  while (i < size && centre(i) < v) ++i;
  return i;
}

// A cell centre p is inside when an odd number of edges cross its row to the right of p
// (point_in_polygon). A row crosses an even number of edges, so that is an odd number of
// crossings at or left of p: each crossing toggles the parity from the first centre at or right
// of it, and one pass along the row from the leftmost toggle to the rightmost fills the cells.
void fill_inside(const std::vector<Vec2>& v, const OccupancyGrid& g, std::vector<std::uint8_t>& toggles,
                 std::vector<std::uint8_t>& out) {
  const auto centre_x = [&g](int x) { return g.origin.x() + (x + 0.5) * g.cell; };
  const auto centre_y = [&g](int y) { return g.origin.y() + (y + 0.5) * g.cell; };
  double lo_y = v.front().y(), hi_y = v.front().y();
  for (const Vec2& p : v) {
    lo_y = std::min(lo_y, p.y());
    hi_y = std::max(hi_y, p.y());
  }
  const int row0 = first_at_or_above(lo_y, g.origin.y(), g.cell, g.height, centre_y);
  const int row1 = first_at_or_above(hi_y, g.origin.y(), g.cell, g.height, centre_y);  // past the last row
  if (row1 <= row0) return;
  const std::size_t w = static_cast<std::size_t>(g.width) + 1;
  // All zero between calls: the pass below clears every toggle it reads.
  if (toggles.size() < w * static_cast<std::size_t>(row1 - row0))
    toggles.resize(w * static_cast<std::size_t>(row1 - row0), 0);
  std::vector<int> first(static_cast<std::size_t>(row1 - row0), g.width), last(first.size(), 0);
  for (std::size_t i = 0, j = v.size() - 1; i < v.size(); j = i++) {
    // Rows whose centre y satisfies (v[i].y > y) != (v[j].y > y): y in [min, max).
    const double a = std::min(v[i].y(), v[j].y()), b = std::max(v[i].y(), v[j].y());
    const int r0 = first_at_or_above(a, g.origin.y(), g.cell, g.height, centre_y);
    const int r1 = first_at_or_above(b, g.origin.y(), g.cell, g.height, centre_y);
    for (int r = r0; r < r1; ++r) {
      const double y = centre_y(r);
      const double x = v[j].x() + (y - v[j].y()) * (v[i].x() - v[j].x()) / (v[i].y() - v[j].y());
      const int c = first_at_or_above(x, g.origin.x(), g.cell, g.width, centre_x);
      const std::size_t row = static_cast<std::size_t>(r - row0);
      toggles[row * w + static_cast<std::size_t>(c)] ^= 1;
      first[row] = std::min(first[row], c);
      last[row] = std::max(last[row], c);
    }
  }
  for (int r = row0; r < row1; ++r) {
    const std::size_t row = static_cast<std::size_t>(r - row0);
    std::uint8_t parity = 0;
    for (int c = first[row]; c <= last[row]; ++c) {
      std::uint8_t& toggle = toggles[row * w + static_cast<std::size_t>(c)];
      parity ^= toggle;
      toggle = 0;
      if (parity && c < g.width) out[static_cast<std::size_t>(g.index(c, r))] = 1;
    }
  }
}

// A two-pass chamfer distance transform (weights 1 and sqrt 2) gives every cell's clearance in
// O(cells): a few milliseconds less per episode than exact geometry per cell, at an error below
// one cell.
void distance_transform(OccupancyGrid& g) {
  const float diagonal = std::sqrt(2.0f);
  auto relax = [&](int x, int y, int dx, int dy, float w) {
    const int nx = x + dx, ny = y + dy;
    if (!g.inside(nx, ny)) return;
    float& here = g.clearance[static_cast<std::size_t>(g.index(x, y))];
    here = std::min(here, g.clearance[static_cast<std::size_t>(g.index(nx, ny))] + w);
  };
  for (int y = 0; y < g.height; ++y)
    for (int x = 0; x < g.width; ++x) {
      relax(x, y, -1, 0, 1.0f);
      relax(x, y, 0, -1, 1.0f);
      relax(x, y, -1, -1, diagonal);
      relax(x, y, 1, -1, diagonal);
    }
  for (int y = g.height - 1; y >= 0; --y)
    for (int x = g.width - 1; x >= 0; --x) {
      relax(x, y, 1, 0, 1.0f);
      relax(x, y, 0, 1, 1.0f);
      relax(x, y, 1, 1, diagonal);
      relax(x, y, -1, 1, diagonal);
    }
}

}  // namespace

std::vector<std::uint8_t> obstacle_cells(const Scenario& s, const OccupancyGrid& g) {
  std::vector<std::uint8_t> cells(static_cast<std::size_t>(g.width) * static_cast<std::size_t>(g.height), 0);
  std::vector<std::uint8_t> toggles;
  for (const Obstacle& o : s.obstacles) {
    const std::vector<Vec2> outline = obstacle_outline(o);
    mark_edges(outline, obstacle_is_closed(o), g, cells);
    if (obstacle_is_solid(o) && outline.size() >= 3)
      fill_inside(outline, g, toggles, cells);  // walls, even closed, are thin
  }
  return cells;
}

OccupancyGrid occupancy_frame(const Bounds& bounds, double cell_m) {
  OccupancyGrid g;
  g.origin = bounds.min;
  cell_m = grid_cell_m(bounds, cell_m);
  if (cell_m <= 0.0) return g;  // no area: an empty grid, every cell outside
  g.cell = cell_m;
  g.width = std::max(1, static_cast<int>(std::ceil((bounds.max.x() - bounds.min.x()) / cell_m)));
  g.height = std::max(1, static_cast<int>(std::ceil((bounds.max.y() - bounds.min.y()) / cell_m)));
  return g;
}

std::uint64_t rasterising_work(const Obstacle& o, const OccupancyGrid& g) {
  if (g.width == 0) return 0;
  const std::vector<Vec2> v = obstacle_outline(o);
  const std::size_t n = v.size(), edges = obstacle_is_closed(o) ? n : (n == 0 ? 0 : n - 1);
  const bool solid = obstacle_is_solid(o) && n >= 3;
  double work = 0.0;
  for (std::size_t e = 0; e < edges && n >= 2; ++e) {
    const Vec2 d = v[(e + 1) % n] - v[e];
    work += std::ceil(d.norm() / (0.3 * g.cell)) + 1.0;
    if (solid) work += std::min(std::abs(d.y()) / g.cell + 1.0, static_cast<double>(g.height));
  }
  return work < 1e18 ? static_cast<std::uint64_t>(work) : std::uint64_t{1'000'000'000'000'000'000};
}

OccupancyGrid build_occupancy_grid(const Scenario& s, double cell_m) {
  OccupancyGrid g = occupancy_frame(s.bounds, cell_m);
  if (g.width == 0) return g;
  const float inf = std::numeric_limits<float>::infinity();
  cell_m = g.cell;
  const std::vector<std::uint8_t> cells = obstacle_cells(s, g);
  g.clearance.resize(cells.size());
  for (std::size_t i = 0; i < cells.size(); ++i) g.clearance[i] = cells[i] ? 0.0f : inf;
  distance_transform(g);
  // Cells to metres; an obstacle cell's own centre may lie up to half a cell from the surface.
  for (float& c : g.clearance) c = c == inf ? inf : std::max(0.0f, (c - 0.5f) * static_cast<float>(cell_m));
  return g;
}

}  // namespace sfgm
