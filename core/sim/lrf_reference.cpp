// The reference LRF scan: one b2World::RayCast closest-hit query per beam, the way a plain
// Box2D program casts a laser, and Box2D's circle cast on each person's disc (the people are
// not Box2D bodies, people_bodies.hpp). LrfScanner must read the same on every beam (tests/core/test_lrf_scan.cpp).
#include "core/sim/box2d_bodies.hpp"
#include "core/sim/lrf_scan.hpp"
#include "core/sim/world.hpp"

namespace sfgm {

template <class Engine>
void reference_scan(const World& world, const LrfModel& model, double noise_stddev_m, Engine* rng, LrfScan& out) {
  float p1x = 0, p1y = 0;
  std::vector<float> p2x, p2y;
  lrf_detail::beam_fan(world.robot(), model, out, p1x, p1y, p2x, p2y);
  std::vector<float> fraction(p2x.size(), 1.0f);
  for (std::size_t k = 0; k < p2x.size(); ++k) {
    Box2dHit hit = closest_box2d_hit(world.physics(), b2Vec2(p1x, p1y), b2Vec2(p2x[k], p2y[k]));
    world.people_ray_cast(p1x, p1y, p2x[k], p2y[k], hit.fraction, hit.kind);  // their own discs
    fraction[k] = hit.fraction;
    out.hit_kinds[k] = hit.kind;
  }
  lrf_detail::finish_ranges(model, fraction, noise_stddev_m, rng, out);
}

template <class Engine>
LrfScan reference_scan(const World& world, const LrfModel& model, double noise_stddev_m, Engine* rng) {
  LrfScan out;
  reference_scan(world, model, noise_stddev_m, rng, out);
  return out;
}

template void reference_scan(const World&, const LrfModel&, double, Mt19937_64*, LrfScan&);
template void reference_scan(const World&, const LrfModel&, double, std::mt19937_64*, LrfScan&);
template LrfScan reference_scan(const World&, const LrfModel&, double, Mt19937_64*);
template LrfScan reference_scan(const World&, const LrfModel&, double, std::mt19937_64*);

}  // namespace sfgm
