// The analytic LRF scan against the reference (one b2World::RayCast per beam): every beam of
// thousands of random poses in each shipped scenario and in generated ones, and hand-made hard
// cases (beams along edges, through vertices, tangent to circles, starting inside shapes).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <random>
#include <vector>

#include "core/base/source_dir.hpp"
#include "core/io/scenario_io.hpp"
#include "core/sim/lrf_scan.hpp"
#include "core/sim/world.hpp"
#include "tests/support/scenarios.hpp"

namespace sfgm {
namespace {

constexpr double kTolerance_m = 1e-6;

struct Agreement {
  long beams = 0, bit_identical = 0, hits = 0;
};

// Compares both scans of `world` and counts; every beam must agree to 1e-6 m and in kind.
void expect_agreement(const World& world, const LrfModel& model, Agreement& tally, const std::string& where) {
  LrfScanner scanner(world, model);
  const LrfScan fast = scanner.scan(world, 0.0, nullptr);
  const LrfScan reference = reference_scan(world, model, 0.0, static_cast<Mt19937_64*>(nullptr));
  ASSERT_EQ(fast.ranges_m.size(), reference.ranges_m.size());
  EXPECT_EQ(fast.sensor.position, reference.sensor.position);
  for (std::size_t k = 0; k < fast.ranges_m.size(); ++k) {
    ++tally.beams;
    tally.bit_identical += fast.ranges_m[k] == reference.ranges_m[k];
    tally.hits += reference.hit_kinds[k] != HitKind::none;
    ASSERT_NEAR(fast.ranges_m[k], reference.ranges_m[k], kTolerance_m) << where << " beam " << k;
    ASSERT_EQ(fast.hit_kinds[k], reference.hit_kinds[k]) << where << " beam " << k;
  }
}

Vec2 uniform_in(const Bounds& b, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  return {b.min.x() + u(rng) * (b.max.x() - b.min.x()), b.min.y() + u(rng) * (b.max.y() - b.min.y())};
}

// The scenario with the robot, the partner and every person at random places (inside
// obstacles too: the sensor then starts inside a shape).
Scenario shuffled(Scenario s, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> heading(-kPi, kPi);
  Bounds wide = s.bounds;
  wide.min -= Vec2(1.0, 1.0);
  wide.max += Vec2(1.0, 1.0);
  s.robot_start = {uniform_in(wide, rng), heading(rng)};
  s.partner.start = uniform_in(s.bounds, rng);
  for (PersonSpec& p : s.people) p.start = uniform_in(s.bounds, rng);
  // A few more people close to the robot, where the circles cover many beams.
  std::normal_distribution<double> near(0.0, 1.0);
  for (int i = 0; i < 3; ++i) {
    PersonSpec p;
    p.start = s.robot_start.position + Vec2(near(rng), near(rng));
    s.people.push_back(p);
  }
  return s;
}

std::vector<std::filesystem::path> shipped_scenarios() {
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(source_dir() / "scenarios"))
    if (entry.path().extension() == ".json") files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  return files;
}

TEST(LrfScan, AgreesWithBox2DOnEveryBeamOfRandomPosesInEachShippedScenario) {
  const std::vector<std::filesystem::path> files = shipped_scenarios();
  ASSERT_GE(files.size(), 6u);
  for (const auto& file : files) {
    const Scenario scenario = load_scenario(file);
    const LrfModel model = lrf_model(scenario.lrf.preset);
    std::mt19937_64 rng(11);
    Agreement tally;
    for (int pose = 0; pose < 500; ++pose) {
      const World world(shuffled(scenario, rng));
      expect_agreement(world, model, tally, file.stem().string() + " pose " + std::to_string(pose));
      if (HasFatalFailure()) return;
    }
    EXPECT_GT(tally.hits, tally.beams / 10) << file;  // the poses do see things
    // Box2D's formulas in the same order: the readings are the same floats, not merely close.
    EXPECT_EQ(tally.bit_identical, tally.beams) << file;
  }
}

TEST(LrfScan, AgreesWithBox2DOnTheGeneratedValidationScenarios) {
  // scenarios/validation/: `sfgm generate`'s families (corridors, doorways, plazas, ...).
  Agreement tally;
  int files = 0;
  std::mt19937_64 rng(17);
  for (const auto& entry : std::filesystem::directory_iterator(source_dir() / "scenarios" / "validation")) {
    if (entry.path().extension() != ".json") continue;
    ++files;
    const Scenario scenario = load_scenario(entry.path());
    for (int pose = 0; pose < 30; ++pose) {
      const World world(shuffled(scenario, rng));
      expect_agreement(world, lrf_model(scenario.lrf.preset), tally, entry.path().stem().string());
      if (HasFatalFailure()) return;
    }
  }
  EXPECT_GE(files, 10);
  EXPECT_EQ(tally.bit_identical, tally.beams);
}

// Random rooms: walls (segments and polylines), boxes, convex and concave polygons, circles.
Scenario generated(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Scenario s = test::corridor();
  s.obstacles.clear();
  s.bounds = {{0.0, 0.0}, {12.0, 12.0}};
  s.obstacles.push_back(WallObstacle{{{0, 0}, {12, 0}, {12, 12}, {0, 12}}, true});
  for (int i = 0; i < 14; ++i) {
    const Vec2 c = uniform_in(s.bounds, rng);
    switch (i % 5) {
      case 0:
        s.obstacles.push_back(BoxObstacle{c, {0.1 + u(rng), 0.1 + u(rng)}, kPi * u(rng)});
        break;
      case 1:
        s.obstacles.push_back(CircleObstacle{c, 0.1 + 0.8 * u(rng)});
        break;
      case 2:
        s.obstacles.push_back(WallObstacle{{c, c + Vec2(3 * u(rng) - 1.5, 3 * u(rng) - 1.5)}, false});
        break;
      case 3:  // a wall polyline (a Box2D chain)
        s.obstacles.push_back(WallObstacle{{c, c + Vec2(2, 0.3), c + Vec2(2.2, 2.5), c + Vec2(-0.5, 1.8)}, false});
        break;
      default:  // a concave arrow head (a Box2D loop) or a convex pentagon
        if (u(rng) < 0.5)
          s.obstacles.push_back(PolygonObstacle{{c, c + Vec2(1.5, 0.6), c + Vec2(0.4, 0.6), c + Vec2(0, 1.6)}});
        else
          s.obstacles.push_back(
              PolygonObstacle{{c, c + Vec2(1, -0.2), c + Vec2(1.4, 0.7), c + Vec2(0.6, 1.4), c + Vec2(-0.2, 0.8)}});
    }
  }
  s.people.assign(4, PersonSpec{});
  return s;
}

TEST(LrfScan, AgreesWithBox2DOnGeneratedScenariosForBothPresets) {
  std::mt19937_64 rng(23);
  for (LrfPreset preset : {LrfPreset::urg_04lx, LrfPreset::utm_30lx}) {
    Agreement tally;
    for (int room = 0; room < 20; ++room) {
      const Scenario scenario = generated(rng);
      for (int pose = 0; pose < 40; ++pose) {
        const World world(shuffled(scenario, rng));
        expect_agreement(world, lrf_model(preset), tally, "room " + std::to_string(room));
        if (HasFatalFailure()) return;
      }
    }
    EXPECT_GT(tally.hits, tally.beams / 4);
    EXPECT_EQ(tally.bit_identical, tally.beams);
  }
}

// The sensor (0.17 m ahead of the robot's centre) at the origin looking along +x: the middle
// beam of the URG-04LX (341) runs along the x axis.
Scenario at_origin(std::vector<Obstacle> obstacles) {
  Scenario s = test::corridor();
  s.obstacles = std::move(obstacles);
  s.robot_start = {{-0.17, 0.0}, 0.0};
  s.partner.start = {-3.0, -3.0};
  return s;
}

TEST(LrfScan, HardCasesAgreeWithBox2D) {
  const LrfModel urg = lrf_model(LrfPreset::urg_04lx);
  const double step = urg.field_of_view_rad / (urg.beam_count - 1);
  std::vector<std::pair<std::string, Scenario>> cases;
  // A beam along a box's edge, one through its vertex, walls ending on beams.
  cases.push_back({"beam along an edge", at_origin({PolygonObstacle{{{2, 0}, {3, 0}, {3, 1}, {2, 1}}}})});
  cases.push_back({"beam into a vertex", at_origin({PolygonObstacle{{{2, 0}, {3, 1}, {3, -1}}}})});
  cases.push_back({"wall ending on a beam", at_origin({WallObstacle{{{2, 0}, {2, 3}}, false}})});
  cases.push_back({"wall along a beam", at_origin({WallObstacle{{{1, 0}, {4, 0}}, false}})});
  cases.push_back({"tangent circle", at_origin({CircleObstacle{{3.0, 0.5}, 0.5}})});
  // Vertices placed exactly on beams off the axis.
  for (int beam : {0, 100, 341 + 17, 682}) {
    const double a = urg.beam_angle_rad(beam);
    const Vec2 v = 2.5 * unit_from_angle(a), side = unit_from_angle(a + 0.5 * kPi);
    cases.push_back({"vertex on beam " + std::to_string(beam),
                     at_origin({PolygonObstacle{
                         {v, v + 0.8 * unit_from_angle(a) + 0.5 * side, v + 0.8 * unit_from_angle(a) - 0.5 * side}}})});
    cases.push_back({"half a beam off " + std::to_string(beam),
                     at_origin({BoxObstacle{3.0 * unit_from_angle(a + 0.5 * step), {0.3, 0.3}, a}})});
  }
  // The sensor inside a box, a circle, a concave polygon (chain loop) and on a wall.
  cases.push_back({"inside a box", at_origin({BoxObstacle{{0.1, 0.0}, {0.5, 0.5}, 0.2}})});
  cases.push_back({"inside a circle", at_origin({CircleObstacle{{0.1, 0.1}, 0.6}})});
  cases.push_back(
      {"inside a concave polygon", at_origin({PolygonObstacle{{{-1, -1}, {1, -1}, {1, 1}, {0, 0.2}, {-1, 1}}}})});
  cases.push_back({"on a wall", at_origin({WallObstacle{{{0, -1}, {0, 1}}, false}})});
  cases.push_back({"inside a person", at_origin({})});
  cases.back().second.people.push_back(PersonSpec{"p", PersonKind::static_person, {0.05, 0.0}, {}, 1.0, false, 0.25});
  cases.push_back({"person tangent to a beam", at_origin({})});
  cases.back().second.people.push_back(PersonSpec{"p", PersonKind::static_person, {2.0, 0.25}, {}, 1.0, false, 0.25});
  for (const auto& [name, scenario] : cases) {
    Agreement tally;
    for (double turn : {0.0, 1e-7, -1e-7, step / 2}) {
      Scenario s = scenario;
      s.robot_start.heading_rad = turn;
      s.robot_start.position = -0.17 * unit_from_angle(turn);
      expect_agreement(World(s), urg, tally, name);
    }
    EXPECT_EQ(tally.bit_identical, tally.beams) << name;
  }
}

TEST(LrfScan, SemanticsOfRaysStartingInsideShapes) {
  // Box2D 2.4.1 semantics, matched: a convex shape or a circle holding the sensor is not
  // seen (the wall 3 m ahead is); a concave polygon is a loop of edges, seen from inside.
  const LrfModel urg = lrf_model(LrfPreset::urg_04lx);
  const World box(at_origin({BoxObstacle{{0.0, 0.0}, {0.5, 0.5}, 0.0}, WallObstacle{{{3, -9}, {3, 9}}, false}}));
  EXPECT_NEAR(LrfScanner(box, urg).scan(box, 0.0, nullptr).ranges_m[341], 3.0, 1e-5);
  const World circle(at_origin({CircleObstacle{{0.0, 0.0}, 0.5}, WallObstacle{{{3, -9}, {3, 9}}, false}}));
  EXPECT_NEAR(LrfScanner(circle, urg).scan(circle, 0.0, nullptr).ranges_m[341], 3.0, 1e-5);
  const World concave(at_origin(
      {PolygonObstacle{{{-1, -1}, {1, -1}, {1, 1}, {0, 0.2}, {-1, 1}}}, WallObstacle{{{3, -9}, {3, 9}}, false}}));
  EXPECT_NEAR(LrfScanner(concave, urg).scan(concave, 0.0, nullptr).ranges_m[341], 1.0, 1e-5);
}

TEST(LrfScan, ReusedScanDrawsTheSameNoiseAsTheReference) {
  Scenario s = at_origin({WallObstacle{{{3, -9}, {3, 9}}, false}, CircleObstacle{{1.0, 1.0}, 0.3}});
  const World world(s);
  const LrfModel urg = lrf_model(LrfPreset::urg_04lx);
  LrfScanner scanner(world, urg);
  Mt19937_64 a(5);       // the episode's engine
  std::mt19937_64 b(5);  // the naive program's: the same numbers
  LrfScan reused;
  for (int i = 0; i < 3; ++i) {
    scanner.scan(world, 0.01, &a, reused);
    const LrfScan reference = reference_scan(world, urg, 0.01, &b);
    EXPECT_EQ(reused.ranges_m, reference.ranges_m);
    EXPECT_EQ(reused.hit_kinds, reference.hit_kinds);
  }
  EXPECT_EQ(a(), b());  // the same number of draws
}

}  // namespace
}  // namespace sfgm

namespace sfgm {
namespace {

TEST(LrfScan, BatchedNoiseDrawsTheSameRangesAndLeavesTheSameRandomStream) {
  // finish_ranges_batched replays std::normal_distribution: every range the same float and the
  // generator in the same state after, for odd and even hit counts, none, and every beam a hit,
  // and the engine at any point of its block.
  const LrfModel model = lrf_model(LrfPreset::urg_04lx);
  std::mt19937_64 pattern(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  lrf_detail::NoisePairs pairs;
  for (int trial = 0; trial < 200; ++trial) {
    const double hit_share = trial == 0 ? 0.0 : trial == 1 ? 1.0 : u(pattern);
    LrfScan plain;
    plain.hit_kinds.resize(static_cast<std::size_t>(model.beam_count));
    std::vector<float> fraction(static_cast<std::size_t>(model.beam_count));
    for (std::size_t k = 0; k < fraction.size(); ++k) {
      fraction[k] = static_cast<float>(u(pattern));
      plain.hit_kinds[k] = u(pattern) < hit_share ? HitKind::obstacle : HitKind::none;
    }
    LrfScan batched = plain;
    const double stddev = trial % 3 == 0 ? 0.01 : trial % 3 == 1 ? 0.3 : 0.0;
    std::mt19937_64 a(100 + trial);  // the plain draw on the std engine
    Mt19937_64 b(100 + trial);
    // Earlier draws of any count, so that the noise's pairs start at every offset in the
    // engine's block of 312 words and some straddle its refresh.
    a.discard(static_cast<unsigned long long>(trial * 37 % 313));
    b.discard(static_cast<unsigned long long>(trial * 37 % 313));
    lrf_detail::finish_ranges(model, fraction, stddev, &a, plain);
    lrf_detail::finish_ranges_batched(model, fraction, stddev, &b, batched, pairs);
    ASSERT_EQ(plain.ranges_m.size(), batched.ranges_m.size());
    for (std::size_t k = 0; k < plain.ranges_m.size(); ++k)
      ASSERT_EQ(plain.ranges_m[k], batched.ranges_m[k]) << "trial " << trial << " beam " << k;
    ASSERT_EQ(a(), b()) << "trial " << trial;  // the same number of draws
  }
}

// One fixed output, so generate_canonical can be asked about the values that matter.
struct FixedBits {
  using result_type = std::uint64_t;
  static constexpr result_type min() { return 0; }
  static constexpr result_type max() { return ~result_type{0}; }
  result_type bits = 0;
  result_type operator()() const { return bits; }
};

TEST(LrfScan, CanonicalFromBitsIsGenerateCanonicalOfTheSameOutput) {
  // The top bit (the unsigned conversion's two paths), ties of the rounding to 53 bits, and the
  // outputs that round to 2^64 (generate_canonical returns the largest double below 1).
  std::vector<std::uint64_t> bits = {0,
                                     1,
                                     (1ULL << 53) + 1,
                                     (1ULL << 63) - 1,
                                     1ULL << 63,
                                     (1ULL << 63) + 1024,
                                     (1ULL << 63) + 1025,
                                     (1ULL << 63) + 3072,
                                     ~0ULL - 1024,
                                     ~0ULL - 1023,
                                     ~0ULL};
  std::mt19937_64 random(11);
  for (int i = 0; i < 100000; ++i) bits.push_back(random());
  for (std::uint64_t b : bits) {
    FixedBits engine{b};
    const double expected = std::generate_canonical<double, std::numeric_limits<double>::digits>(engine);
    ASSERT_EQ(lrf_detail::canonical_from_bits(b), expected) << b;
  }
  EXPECT_LT(lrf_detail::canonical_from_bits(~0ULL), 1.0);
}

}  // namespace
}  // namespace sfgm
