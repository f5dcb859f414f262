#include "core/gen/crowd_plaza.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/gen/generator_parts.hpp"

namespace sfgm::generation {
namespace {

constexpr double kPillarRadius_m = 0.3;
constexpr double kPillarArea_m2 = 150.0;  // one pillar per this much ground
constexpr double kWalkerSpacing_m = 0.6;  // between two walkers' starts
constexpr int kTriesPerPerson = 200;

using Points = std::vector<Vec2>::const_iterator;
bool far_from_all(const Vec2& p, Points first, Points last, double distance_m) {
  return std::none_of(first, last, [&](const Vec2& q) { return (p - q).squaredNorm() < distance_m * distance_m; });
}

}  // namespace

Scenario crowd_plaza(const CrowdPlazaSpec& spec) {
  Draw d(spec.seed);
  const int people = std::max(0, spec.people);
  const double side = cm(std::max(12.0, std::sqrt(people / std::max(spec.density_per_m2, 1e-3))));
  Scenario s;
  s.name = "plaza_" + std::to_string(people);
  s.description = "Crowd sweep: an open " + std::to_string(static_cast<int>(side)) + " m square plaza with " +
                  std::to_string(people) + " free walkers and a few pillars.";
  s.bounds = {{0.0, 0.0}, {side, side}};
  const double mid = cm(side / 2.0);
  s.robot_start.position = {2.0, mid};
  s.robot_start.heading_rad = 0.0;
  s.partner.start = {0.8, mid};
  s.goal.position = {cm(std::min(side - 1.5, 16.0)), mid};
  s.lrf.preset = LrfPreset::urg_04lx;
  s.lrf.noise_stddev_m = 0.01;
  s.time_limit_s = 60.0;
  s.seed = spec.seed;
  std::vector<Vec2> taken = {s.robot_start.position, s.partner.start};
  const int pillars = std::max(1, static_cast<int>(side * side / kPillarArea_m2));
  for (int k = 0; k < pillars; ++k) {
    const Vec2 c = cm(d.point(4.0, side - 1.0, 1.0, side - 1.0));
    if (std::abs(c.y() - mid) < 1.5) continue;  // the robot's way stays open
    s.obstacles.push_back(CircleObstacle{c, kPillarRadius_m});
    taken.push_back(c);
  }
  const std::size_t fixed = taken.size();
  for (int tries = 0; static_cast<int>(s.people.size()) < people && tries < kTriesPerPerson * people; ++tries) {
    const Vec2 p = cm(d.point(0.5, side - 0.5, 0.5, side - 0.5));
    const Points walkers = taken.cbegin() + static_cast<std::ptrdiff_t>(fixed);
    const bool clear =
        far_from_all(p, taken.cbegin(), walkers, 1.5) && far_from_all(p, walkers, taken.cend(), kWalkerSpacing_m);
    if (!clear) continue;
    PersonSpec walker;
    walker.name = "p" + std::to_string(s.people.size());
    walker.kind = PersonKind::free;
    walker.start = p;
    walker.speed_mps = cm(d.uniform(1.0, 1.4));
    walker.radius_m = kPersonRadius_m;
    s.people.push_back(walker);
    taken.push_back(p);
  }
  return s;
}

}  // namespace sfgm::generation
