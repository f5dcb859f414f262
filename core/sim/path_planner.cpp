#include "core/sim/path_planner.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>

#include "core/sim/obstacle_geometry.hpp"
#include "core/sim/planner_grid.hpp"

namespace sfgm {
namespace {

bool line_of_sight(const OccupancyGrid& g, const Vec2& a, const Vec2& b, double clearance_m) {
  const double length = (b - a).norm();
  const double wanted = std::ceil(length / (0.5 * g.cell));
  const int samples = wanted >= 1.0 && wanted < 1e7 ? static_cast<int>(wanted) : wanted >= 1e7 ? 10'000'000 : 1;
  for (int i = 0; i <= samples; ++i) {
    const auto [x, y] = g.cell_of(a + (b - a) * (static_cast<double>(i) / samples));
    if (!g.inside(x, y) || g.clearance[static_cast<std::size_t>(g.index(x, y))] < clearance_m) return false;
  }
  return true;
}

}  // namespace

double Path::length_m() const {
  double total = 0.0;
  for (std::size_t i = 1; i < points.size(); ++i) total += (points[i] - points[i - 1]).norm();
  return total;
}

std::optional<Path> plan_path(const Scenario& scenario, const Vec2& from, const Vec2& to, const PlannerConfig& c) {
  return plan_path(build_occupancy_grid(scenario, c.cell_m), from, to, c);
}

std::optional<Path> plan_path(const OccupancyGrid& g, const Vec2& from, const Vec2& to, const PlannerConfig& c) {
  // Plain ints, not structured bindings: lambdas below capture them (C++17 forbids capturing bindings).
  const std::pair<int, int> start_cell = g.cell_of(from), goal_cell = g.cell_of(to);
  const int sx = start_cell.first, sy = start_cell.second, gx = goal_cell.first, gy = goal_cell.second;
  if (!g.inside(sx, sy) || !g.inside(gx, gy)) return std::nullopt;
  auto blocked = [&](int x, int y) { return g.clearance[static_cast<std::size_t>(g.index(x, y))] < c.clearance_m; };
  // The start and goal cells are allowed even when close to a wall; their neighbours are not.
  auto extra_cost = [&](int x, int y) {
    const double d = g.clearance[static_cast<std::size_t>(g.index(x, y))];
    if (d >= c.comfort_m) return 0.0;
    return c.wall_cost * (c.comfort_m - d) / (c.comfort_m - c.clearance_m);
  };

  const std::size_t n = static_cast<std::size_t>(g.width) * static_cast<std::size_t>(g.height);
  std::vector<double> cost(n, std::numeric_limits<double>::infinity());
  std::vector<int> parent(n, -1);
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  const int start = g.index(sx, sy), goal = g.index(gx, gy);
  cost[static_cast<std::size_t>(start)] = 0.0;
  auto heuristic = [&](int x, int y) { return std::hypot(x - gx, y - gy); };
  open.push({heuristic(sx, sy), start});
  while (!open.empty()) {
    const auto [f, current] = open.top();
    open.pop();
    if (current == goal) break;
    const int cx = current % g.width, cy = current / g.width;
    const double here = cost[static_cast<std::size_t>(current)];
    if (f - heuristic(cx, cy) > here + 1e-9) continue;  // stale entry
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        if (dx == 0 && dy == 0) continue;
        const int nx = cx + dx, ny = cy + dy;
        if (!g.inside(nx, ny)) continue;
        const int next = g.index(nx, ny);
        if (next != goal && blocked(nx, ny)) continue;
        if (dx != 0 && dy != 0 && (blocked(cx + dx, cy) || blocked(cx, cy + dy))) continue;  // no corner cutting
        const double step = (dx != 0 && dy != 0 ? std::sqrt(2.0) : 1.0) * (1.0 + extra_cost(nx, ny));
        if (here + step < cost[static_cast<std::size_t>(next)]) {
          cost[static_cast<std::size_t>(next)] = here + step;
          parent[static_cast<std::size_t>(next)] = current;
          open.push({here + step + heuristic(nx, ny), next});
        }
      }
    }
  }
  if (parent[static_cast<std::size_t>(goal)] < 0 && goal != start) return std::nullopt;

  std::vector<Vec2> cells;
  for (int i = goal; i != -1; i = parent[static_cast<std::size_t>(i)])
    cells.push_back(g.centre(i % g.width, i / g.width));
  std::reverse(cells.begin(), cells.end());
  cells.front() = from;
  cells.back() = to;

  // String pulling: keep a point only where the straight line would pass closer to a wall
  // than the comfort distance allows, so the path stays in the middle of corridors.
  Path path;
  path.points.push_back(from);
  const double smooth_clearance = std::min(c.comfort_m, c.clearance_m + 0.25);
  std::size_t anchor = 0;
  for (std::size_t i = 2; i < cells.size(); ++i) {
    if (!line_of_sight(g, cells[anchor], cells[i], smooth_clearance)) {
      path.points.push_back(cells[i - 1]);
      anchor = i - 1;
    }
  }
  if (cells.size() >= 2) path.points.push_back(to);
  return path;
}

PathFollower::PathFollower(Path path, double lookahead_m) : path_(std::move(path)), lookahead_m_(lookahead_m) {
  double total = 0.0;
  arc_m_.push_back(0.0);
  for (std::size_t i = 1; i < path_.points.size(); ++i) {
    total += (path_.points[i] - path_.points[i - 1]).norm();
    arc_m_.push_back(total);
  }
}

Vec2 PathFollower::local_goal(const Vec2& position) {
  const std::vector<Vec2>& p = path_.points;
  if (p.size() < 2) return p.empty() ? position : p.back();
  // Closest point on the segments from the current progress on (a few segments ahead).
  double best = std::numeric_limits<double>::infinity();
  double best_arc = arc_m_[progress_];
  std::size_t best_segment = progress_;
  for (std::size_t i = progress_; i + 1 < p.size() && i < progress_ + 4; ++i) {
    Vec2 c;
    const double d = distance_to_segment(p[i], p[i + 1], position, &c);
    if (d < best) {
      best = d;
      best_segment = i;
      best_arc = arc_m_[i] + (c - p[i]).norm();
    }
  }
  progress_ = best_segment;
  const double target = best_arc + lookahead_m_;
  if (target >= arc_m_.back()) return p.back();
  std::size_t i = progress_;
  while (i + 1 < p.size() && arc_m_[i + 1] < target) ++i;
  const double t = (target - arc_m_[i]) / std::max(1e-12, arc_m_[i + 1] - arc_m_[i]);
  return p[i] + t * (p[i + 1] - p[i]);
}

bool has_standing_people(const Scenario& scenario) {
  for (const PersonSpec& p : scenario.people)
    if (p.kind == PersonKind::static_person) return true;
  return false;
}

Scenario with_standing_people(const Scenario& scenario) {
  Scenario planning = scenario;
  for (const PersonSpec& p : scenario.people)
    if (p.kind == PersonKind::static_person) planning.obstacles.push_back(CircleObstacle{p.start, p.radius_m});
  return planning;
}

}  // namespace sfgm
