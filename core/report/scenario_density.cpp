#include "core/report/scenario_density.hpp"

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "core/sim/obstacle_geometry.hpp"

namespace sfgm {
namespace {

constexpr double kCell_m = 0.1;

double clearance_m(const Scenario& s, const Vec2& p) {
  double least = 1e300;
  for (const Obstacle& o : s.obstacles) {
    if (point_inside_obstacle(o, p)) return 0.0;
    least = std::min(least, distance_to_obstacle(o, p));
  }
  return least;
}

}  // namespace

double free_area_m2(const Scenario& s) {
  const Vec2 size = s.bounds.max - s.bounds.min;
  const int nx = std::max(1, static_cast<int>(size.x() / kCell_m));
  const int ny = std::max(1, static_cast<int>(size.y() / kCell_m));
  auto index = [nx](int i, int j) { return static_cast<std::size_t>(j) * static_cast<std::size_t>(nx) + i; };
  std::vector<signed char> state(static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny), -1);  // -1 unseen
  auto open = [&](int i, int j) {
    signed char& c = state[index(i, j)];
    if (c < 0) {
      const Vec2 centre(s.bounds.min.x() + (i + 0.5) * kCell_m, s.bounds.min.y() + (j + 0.5) * kCell_m);
      c = clearance_m(s, centre) > 0.5 * kCell_m ? 1 : 0;
    }
    return c == 1;
  };
  const Vec2 start = (s.robot_start.position - s.bounds.min) / kCell_m;
  const int si = std::clamp(static_cast<int>(start.x()), 0, nx - 1);
  const int sj = std::clamp(static_cast<int>(start.y()), 0, ny - 1);
  if (!open(si, sj)) return 0.0;
  std::vector<std::pair<int, int>> stack{{si, sj}};
  state[index(si, sj)] = 2;  // reached
  std::size_t reached = 0;
  while (!stack.empty()) {
    const auto [i, j] = stack.back();
    stack.pop_back();
    ++reached;
    const int di[] = {1, -1, 0, 0}, dj[] = {0, 0, 1, -1};
    for (int k = 0; k < 4; ++k) {
      const int a = i + di[k], b = j + dj[k];
      if (a < 0 || b < 0 || a >= nx || b >= ny || state[index(a, b)] == 2 || !open(a, b)) continue;
      state[index(a, b)] = 2;
      stack.emplace_back(a, b);
    }
  }
  return kCell_m * kCell_m * static_cast<double>(reached);
}

double crowd_density_per_m2(const Scenario& s) {
  const double area = free_area_m2(s);
  return area > 0.0 ? static_cast<double>(s.people.size()) / area : 0.0;
}

}  // namespace sfgm
