// A tier's crowd, reactions, partner and sensor noise on top of a family's draw.
#include "core/gen/tier_layer.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/sim/path_planner.hpp"

namespace sfgm::generation {
namespace {

constexpr double kCell_m = 0.1;

// A walker going back and forth between a and b along the planned path (the planner keeps
// 0.3 m off the walls, more than a person's radius, so no leg grazes an obstacle).
bool add_planned_walker(Scenario& s, Draw& d, const Vec2& a, const Vec2& b) {
  const std::optional<Path> path = plan_path(s, a, b);
  if (!path || path->points.size() < 2) return false;
  std::vector<Vec2> there(path->points.begin() + 1, path->points.end());
  add_back_and_forth(s, person(s, PersonKind::route, a, d.uniform(0.7, 1.3)), there);
  return true;
}

// Walkers up to the tier's density: in open ground half of them free, half back and forth;
// in corridors and rooms (closed walls) all back and forth along planned paths, since free
// persons draw their goals anywhere in the bounds.
void add_crowd(Scenario& s, Draw& d, const TierSpec& tier) {
  const FreeFloor floor = free_floor(s);
  if (floor.cells.empty()) return;
  const double density = d.uniform(tier.density_per_m2.lo, tier.density_per_m2.hi);
  const std::size_t target = static_cast<std::size_t>(std::lround(density * floor.area_m2()));
  bool walled = false;
  for (const Obstacle& o : s.obstacles)
    if (const auto* w = std::get_if<WallObstacle>(&o); w && w->closed) walled = true;
  for (int tries = 0; s.people.size() < target && tries < 400; ++tries) {
    const Vec2 a = floor.cells[static_cast<std::size_t>(d.integer(0, static_cast<int>(floor.cells.size()) - 1))];
    const Vec2 b = floor.cells[static_cast<std::size_t>(d.integer(0, static_cast<int>(floor.cells.size()) - 1))];
    if (!free_for_person(s, a) || (a - s.robot_start.position).norm() < 2.0) continue;
    if (!walled && d.chance(tier.free_share)) {
      s.people.push_back(person(s, PersonKind::free, a, d.uniform(0.7, 1.3)));
      continue;
    }
    // A crossing walker goes to a's mirror image across the line from the robot to the goal
    // (shifted along it by up to 2 m): his way crosses the robot's.
    const Vec2 along = unit_or_zero(s.goal.position - s.robot_start.position);
    const Vec2 normal = left_normal(along);
    const Vec2 mirror = a - 2.0 * (a - s.robot_start.position).dot(normal) * normal + d.uniform(-2.0, 2.0) * along;
    const Vec2 end = d.chance(tier.crossing_share) ? mirror : b;
    if ((a - end).norm() < 3.0 || clearance(s, end) < 0.6) continue;
    add_planned_walker(s, d, cm(a), cm(end));
  }
}

}  // namespace

FreeFloor free_floor(const Scenario& s) {
  const Vec2 size = s.bounds.max - s.bounds.min;
  const int nx = std::max(1, static_cast<int>(size.x() / kCell_m)),
            ny = std::max(1, static_cast<int>(size.y() / kCell_m));
  auto centre = [&](int i, int j) {
    return Vec2(s.bounds.min.x() + (i + 0.5) * kCell_m, s.bounds.min.y() + (j + 0.5) * kCell_m);
  };
  std::vector<signed char> state(static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny), -1);  // -1 unseen
  auto index = [nx](int i, int j) {
    return static_cast<std::size_t>(j) * static_cast<std::size_t>(nx) + static_cast<std::size_t>(i);
  };
  auto open = [&](int i, int j) {
    signed char& c = state[index(i, j)];
    if (c < 0) c = clearance(s, centre(i, j)) > 0.5 * kCell_m ? 1 : 0;
    return c == 1;
  };
  FreeFloor floor;
  const Vec2 start = (s.robot_start.position - s.bounds.min) / kCell_m;
  const int si = std::clamp(static_cast<int>(start.x()), 0, nx - 1),
            sj = std::clamp(static_cast<int>(start.y()), 0, ny - 1);
  if (!open(si, sj)) return floor;
  std::vector<std::pair<int, int>> stack{{si, sj}};
  state[index(si, sj)] = 2;  // 2: reached
  while (!stack.empty()) {
    const auto [i, j] = stack.back();
    stack.pop_back();
    floor.cells.push_back(centre(i, j));
    const int di[] = {1, -1, 0, 0}, dj[] = {0, 0, 1, -1};
    for (int k = 0; k < 4; ++k) {
      const int a = i + di[k], b = j + dj[k];
      if (a < 0 || b < 0 || a >= nx || b >= ny || state[index(a, b)] == 2 || !open(a, b)) continue;
      state[index(a, b)] = 2;
      stack.emplace_back(a, b);
    }
  }
  std::sort(floor.cells.begin(), floor.cells.end(),
            [](const Vec2& p, const Vec2& q) { return p.y() < q.y() || (p.y() == q.y() && p.x() < q.x()); });
  return floor;
}

void apply_tier(Scenario& s, Draw& d, const TierSpec& tier) {
  if (tier.tier == Tier::easy) return;
  s.tier = std::string(tier_name(tier.tier));
  add_crowd(s, d, tier);
  for (PersonSpec& p : s.people) {
    p.speed_mps = cm(d.uniform(tier.walking_speed_mps.lo, tier.walking_speed_mps.hi));
    const double r = d.uniform(0.0, 1.0);
    p.reacts_to_robot = r >= tier.impassive_share;
    p.gives_way = r >= tier.impassive_share + tier.stubborn_share;
  }
  PartnerBehaviourSpec& b = s.partner.behaviour;
  if (d.chance(tier.slow_partner_share)) {
    s.partner.max_speed_mps = 0.5;
    b.min_speed_mps = 0.3;
  }
  if (d.chance(tier.pausing_partner_share)) {
    b.pause_every_min_s = 5.0;
    b.pause_every_max_s = 12.0;
    b.pause_duration_min_s = 1.0;
    b.pause_duration_max_s = 3.0;
  }
  b.right_of_way = !d.chance(tier.no_right_of_way_share);
  s.lrf.noise_stddev_m = cm(d.uniform(tier.lrf_noise_m.lo, tier.lrf_noise_m.hi) * 100.0) / 100.0;
}

}  // namespace sfgm::generation
