#include "core/sim/sight_lines.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/sim/obstacle_geometry.hpp"

namespace sfgm {
namespace {

// At most this many cells (4 MB of offsets): a larger world gets coarser cells.
constexpr double kMaxCells = 1'000'000.0;
constexpr double kMinCell_m = 1.0;

}  // namespace

SightLines::SightLines(const std::vector<Obstacle>& obstacles, const Bounds& bounds) {
  for (const Obstacle& o : obstacles) {
    const std::vector<Vec2> outline = obstacle_outline(o);
    const std::size_t n = outline.size();
    const std::size_t count = n < 2 ? 0 : (obstacle_is_closed(o) ? n : n - 1);
    for (std::size_t k = 0; k < count; ++k) edges_.push_back({outline[k], outline[(k + 1) % n]});
  }
  origin_ = bounds.min;
  const Vec2 size = (bounds.max - bounds.min).cwiseMax(Vec2(1e-6, 1e-6));
  cell_m_ = std::max(kMinCell_m, std::sqrt(size.x() * size.y() / kMaxCells));
  columns_ = std::max(1, static_cast<int>(std::ceil(size.x() / cell_m_)));
  rows_ = std::max(1, static_cast<int>(std::ceil(size.y() / cell_m_)));
  const std::size_t cells = static_cast<std::size_t>(columns_) * static_cast<std::size_t>(rows_);
  // Two passes over the edges' cells (count, then fill): the CSR layout needs no per-cell vectors.
  std::vector<std::uint32_t> counts(cells + 1, 0);
  for (const Edge& e : edges_) cells_along(e.from, e.to, [&](std::size_t c) { return ++counts[c], true; });
  cell_start_.assign(cells + 1, 0);
  for (std::size_t c = 0; c < cells; ++c) cell_start_[c + 1] = cell_start_[c] + counts[c];
  cell_edges_.resize(cell_start_[cells]);
  std::vector<std::uint32_t> fill(cell_start_.begin(), cell_start_.end() - 1);
  for (std::size_t i = 0; i < edges_.size(); ++i)
    cells_along(edges_[i].from, edges_[i].to, [&](std::size_t c) {
      cell_edges_[fill[c]++] = static_cast<std::uint32_t>(i);
      return true;
    });
}

template <class Visit>
void SightLines::cells_along(const Vec2& a, const Vec2& b, Visit visit) const {
  // Amanatides & Woo's grid walk, clamped to the grid: a point outside it (a ray past the
  // bounds) counts in the border cell, where no edge outside the bounds can be anyway.
  auto column = [&](double x) {
    return std::clamp(static_cast<int>(std::floor((x - origin_.x()) / cell_m_)), 0, columns_ - 1);
  };
  auto row = [&](double y) {
    return std::clamp(static_cast<int>(std::floor((y - origin_.y()) / cell_m_)), 0, rows_ - 1);
  };
  int cx = column(a.x()), cy = row(a.y());
  const int ex = column(b.x()), ey = row(b.y());
  const Vec2 d = b - a;
  const int step_x = d.x() > 0 ? 1 : -1, step_y = d.y() > 0 ? 1 : -1;
  const double inf = std::numeric_limits<double>::infinity();
  auto first_boundary = [&](double from, double delta, int cell, int step, double origin) {
    if (delta == 0.0) return inf;
    const double boundary = origin + (cell + (step > 0 ? 1 : 0)) * cell_m_;
    return std::max(0.0, (boundary - from) / delta);
  };
  double t_x = first_boundary(a.x(), d.x(), cx, step_x, origin_.x());
  double t_y = first_boundary(a.y(), d.y(), cy, step_y, origin_.y());
  const double dt_x = d.x() != 0.0 ? cell_m_ / std::abs(d.x()) : inf;
  const double dt_y = d.y() != 0.0 ? cell_m_ / std::abs(d.y()) : inf;
  auto index = [&](int x, int y) { return static_cast<std::size_t>(y) * static_cast<std::size_t>(columns_) + x; };
  if (!visit(index(cx, cy))) return;
  for (int guard = columns_ + rows_ + 2; guard > 0 && (cx != ex || cy != ey); --guard) {
    if (t_x < t_y) {
      cx += step_x;
      t_x += dt_x;
    } else {
      cy += step_y;
      t_y += dt_y;
    }
    if (cx < 0 || cx >= columns_ || cy < 0 || cy >= rows_) return;
    if (!visit(index(cx, cy))) return;
  }
}

double SightLines::first_crossing(const Vec2& a, const Vec2& b, bool any) const {
  double best = kNoCrossing;
  cells_along(a, b, [&](std::size_t c) {
    for (std::uint32_t k = cell_start_[c]; k < cell_start_[c + 1]; ++k) {
      const Edge& e = edges_[cell_edges_[k]];
      best = std::min(best, segment_crossing(a, b, e.from, e.to));
    }
    // An edge of this cell may cross ab in a later cell, behind a crossing of that cell's
    // own edges: the first crossing needs the whole walk; any crossing needs only one.
    return !any || best > 1.0;
  });
  return best;
}

bool SightLines::clear(const Vec2& a, const Vec2& b) const { return first_crossing(a, b, true) > 1.0; }

double SightLines::free_distance(const Vec2& from, const Vec2& direction, double max_m) const {
  const double t = first_crossing(from, from + direction * max_m, false);
  return t > 1.0 ? max_m : t * max_m;
}

}  // namespace sfgm
