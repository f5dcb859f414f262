#include "core/base/seed.hpp"

#include <variant>

#include "core/base/fnv1a.hpp"

namespace sfgm {
namespace {

std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

}  // namespace

std::uint64_t mix_seed(std::uint64_t seed, std::uint64_t a, std::uint64_t b) {
  return splitmix64(splitmix64(splitmix64(seed) ^ a) ^ b);
}

std::uint64_t scenario_fingerprint(const Scenario& s) {
  Fnv1a f;
  f.text(s.name);
  f.vec(s.bounds.min);
  f.vec(s.bounds.max);
  f.integer(s.obstacles.size());
  for (const Obstacle& o : s.obstacles) {
    f.integer(o.index());
    if (const auto* w = std::get_if<WallObstacle>(&o)) {
      f.points(w->points);
      f.integer(w->closed ? 1 : 0);
    } else if (const auto* b = std::get_if<BoxObstacle>(&o)) {
      f.vec(b->center);
      f.vec(b->half_extents_m);
      f.number(b->angle_rad);
    } else if (const auto* p = std::get_if<PolygonObstacle>(&o)) {
      f.points(p->vertices);
    } else if (const auto* c = std::get_if<CircleObstacle>(&o)) {
      f.vec(c->center);
      f.number(c->radius_m);
    }
  }
  f.vec(s.robot_start.position);
  f.number(s.robot_start.heading_rad);
  f.vec(s.goal.position);
  f.number(s.goal.radius_m);
  f.vec(s.partner.start);
  f.number(s.partner.radius_m);
  f.number(s.partner.max_speed_mps);
  f.integer(s.people.size());
  for (const PersonSpec& p : s.people) {
    f.text(p.name);
    f.integer(static_cast<std::uint64_t>(p.kind));
    f.vec(p.start);
    f.points(p.waypoints);
    f.number(p.speed_mps);
    f.integer(p.loop ? 1 : 0);
    f.number(p.radius_m);
  }
  f.integer(static_cast<std::uint64_t>(s.lrf.preset));
  f.number(s.lrf.noise_stddev_m);
  f.number(s.time_limit_s);
  f.integer(s.seed);
  return f.value();
}

}  // namespace sfgm
