#pragma once
// The LRF scan: a fan of beams from the sensor, each reading its nearest hit.
//
// LrfScanner is the fast, exact scan. The static geometry (polygons, edges, circles of the
// obstacles) is copied once out of the Box2D world into flat arrays; each scan projects every
// shape onto the interval of beam indices it can cover (an angular sweep) and intersects only
// those beams with it, analytically; people and the partner are circles. It evaluates Box2D
// 2.4.1's own intersection formulas in single precision, in the same operation order, so each
// beam reads what a b2World::RayCast of the same segment reads, bit for bit (ties between two
// shapes at exactly the same fraction aside). That includes Box2D's semantics for rays that
// start inside a shape: a polygon or a circle containing the sensor is not seen, an edge (or a
// concave obstacle's chain) is seen from both sides.
//
// reference_scan() is the plain reference: one b2World::RayCast closest-hit query per beam.
// Tests check the two agree on every beam; `--lrf-reference box2d` runs episodes with it.
#include <array>
#include <cstdint>
#include <random>
#include <tuple>
#include <vector>

#include "core/base/mt19937_64.hpp"
#include "core/model/lrf.hpp"
#include "core/sim/agents.hpp"

namespace sfgm {

class World;

enum class LrfMethod : std::uint8_t { analytic, box2d };

namespace lrf_detail {
// The accepted uniform pairs of the range noise of one scan and the normals made of them
// (finish_ranges_batched).
struct NoisePairs {
  std::vector<double> uniforms, x, y, r2, logs, normals;
  std::vector<int> hit_beams;  // the beams that hit, in order
};
}  // namespace lrf_detail

class LrfScanner {
 public:
  // Prepares the world's static geometry (it never moves) for this model's beams.
  LrfScanner(const World& world, const LrfModel& model);

  // Scans into `out`, reusing its buffers: no allocation once `out` has held one scan.
  // Noise is added per hit beam in beam order from `rng` (none when rng is null or stddev 0).
  void scan(const World& world, double noise_stddev_m, Mt19937_64* rng, LrfScan& out);
  LrfScan scan(const World& world, double noise_stddev_m, Mt19937_64* rng);

  struct Polygon {  // convex, as Box2D keeps it (up to 8 vertices with outward normals)
    int count = 0;
    std::array<float, 8> vx{}, vy{}, nx{}, ny{};
  };
  struct Edge {  // two-sided segment: walls, and each side of a concave or large polygon
    float v1x = 0, v1y = 0, v2x = 0, v2y = 0, nx = 0, ny = 0, rx = 0, ry = 0, rr = 0;
  };
  struct Circle {
    float x = 0, y = 0, radius = 0;
    HitKind kind = HitKind::obstacle;
  };

 private:
  void begin_fan(const World& world, LrfScan& out);
  void add_ranges(double centre_rel_rad, double low_rad, double high_rad);
  void sweep_polygon(const Polygon& polygon);
  // Beams first..last against one polygon or edge (lrf_beams.cpp); numerator[i] is face i's
  // n . (v - p1), and beams nearer than `occluded` are skipped.
  void polygon_beams(const Polygon& polygon, const std::array<float, 8>& numerator, float occluded, int first,
                     int last);
  void edge_beams(const Edge& edge, float numerator, float occluded, int first, int last);
  // (sx, sy) = p1 - centre and b = |p1 - centre|^2 - radius^2, as b2CircleShape::RayCast has them.
  void circle_beams(const Circle& circle, float sx, float sy, float b, float occluded, int first, int last);
  void sweep_edge(const Edge& edge, double distance_m);  // distance_m: from the sensor
  void sweep_circle(const Circle& circle);

  LrfModel model_;
  std::vector<Polygon> polygons_;
  std::vector<Edge> edges_;
  std::vector<Circle> static_circles_;
  // Per scan (kept to avoid allocating): the ray start, each beam's p2 - p1 and |p2 - p1|^2,
  // the closest fraction and what it hit, and the beam ranges of the shape being swept.
  float p1x_ = 0, p1y_ = 0;
  double heading_rad_ = 0;
  std::vector<float> dx_, dy_, dd_, fraction_;
  std::vector<HitKind> kind_;
  // Edges by distance from the sensor (as a float, then index), with that distance.
  std::vector<std::tuple<float, int, double>> edge_order_;
  lrf_detail::NoisePairs noise_pairs_;
  std::array<std::pair<int, int>, 3> ranges_{};
  int range_count_ = 0;
};

// One b2World::RayCast closest-hit cast per beam (the robot's own body ignored). Engine: the
// episode's Mt19937_64 or, for the naive program of `sfgm bench`, the plain std::mt19937_64
// (the same numbers; lrf_reference.cpp instantiates both).
template <class Engine>
void reference_scan(const World& world, const LrfModel& model, double noise_stddev_m, Engine* rng, LrfScan& out);
template <class Engine>
LrfScan reference_scan(const World& world, const LrfModel& model, double noise_stddev_m, Engine* rng);

namespace lrf_detail {
// Shared by both scans so they cast exactly the same segments and draw the same noise.
// Sets the sensor pose (on `robot`) and sizes `out`; writes each beam's segment end p2 (float,
// as Box2D takes it) into p2x/p2y and the start into p1x/p1y.
void beam_fan(const AgentState& robot, const LrfModel& model, LrfScan& out, float& p1x, float& p1y,
              std::vector<float>& p2x, std::vector<float>& p2y);
// Fraction -> range, with noise on the beams that hit: one std::normal_distribution draw per hit
// beam, in beam order (the plain way, as the naive program and the reference scan draw it).
template <class Engine>
void finish_ranges(const LrfModel& model, const std::vector<float>& fraction, double noise_stddev_m, Engine* rng,
                   LrfScan& out);
// The same ranges and the same random stream, drawn faster: std::normal_distribution's polar
// method (libstdc++) replayed in three passes - the accepted uniform pairs, then their
// logarithms and roots, then the ranges - so the independent pairs overlap in the pipeline.
// `pairs` is scratch, kept to avoid allocating.
void finish_ranges_batched(const LrfModel& model, const std::vector<float>& fraction, double noise_stddev_m,
                           Mt19937_64* rng, LrfScan& out, NoisePairs& pairs);
// std::generate_canonical<double, 53> of one std::mt19937_64 output `bits`, bit for bit (libstdc++:
// (double)bits / 2^64, and the largest double below 1 where that rounds to 1), branch-free.
double canonical_from_bits(std::uint64_t bits);
}  // namespace lrf_detail

}  // namespace sfgm
