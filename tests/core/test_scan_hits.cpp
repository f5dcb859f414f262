// The bounded search over a scan's obstacle hits (core/model/scan_hits.hpp) against the plain loops
// over every exact hit point it replaces: the choice of h (eq. 5-7) and the static zones of the
// state (x5, Fig. 3e) must be the same bits on real scans of random poses and on synthetic scans
// built to put hits on the zone borders, the zone reaches and in exact ties.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <optional>
#include <random>
#include <vector>

#include "core/base/source_dir.hpp"
#include "core/io/scenario_io.hpp"
#include "core/model/scan_hits.hpp"
#include "core/model/state.hpp"
#include "core/model/static_zones.hpp"
#include "core/sim/lrf_scan.hpp"
#include "core/sim/motion_safety.hpp"
#include "core/sim/robot.hpp"
#include "core/sim/static_obstacle.hpp"
#include "core/sim/world.hpp"

namespace sfgm {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// The loops the bounded search replaces, as Episode::sense and classify_state had them.
std::optional<Vec2> plain_closest_static_point(const LrfScan& scan, const Pose& robot, const RobotConstants& c,
                                               double reach_range_m) {
  std::optional<Vec2> reaching, nearest;
  double best_reach = 0.0, best_distance = kInf;
  for (std::size_t k = 0; k < scan.ranges_m.size(); ++k) {
    if (scan.hit_kinds[k] != HitKind::obstacle) continue;
    const Vec2 p = scan.hit_point(static_cast<int>(k));
    const double d = (p - robot.position).squaredNorm();
    if (d < best_distance) {
      best_distance = d;
      nearest = p;
    }
    if (scan.ranges_m[k] > reach_range_m) continue;
    const Vec2 rel = p - robot.position;
    const double reach = interaction_radius(c, wrap_angle(angle_of(rel) - robot.heading_rad)) + 0.0 - rel.norm();
    if (reach > best_reach) {
      best_reach = reach;
      reaching = p;
    }
  }
  return reaching ? reaching : nearest;
}

std::array<double, 5> plain_static_zone_hits(const LrfScan& scan, const Pose& robot, const StateGeometry& g) {
  std::array<double, 5> hits{kInf, kInf, kInf, kInf, kInf};
  const double reach_m = std::max({g.static_front_m, g.static_front_side_m, g.static_side_m}) +
                         (scan.sensor.position - robot.position).norm();
  for (int i = 0; i < static_cast<int>(scan.ranges_m.size()); ++i) {
    if (scan.hit_kinds[static_cast<std::size_t>(i)] != HitKind::obstacle) continue;
    if (scan.ranges_m[static_cast<std::size_t>(i)] > reach_m) continue;
    const Vec2 rel = scan.hit_point(i) - robot.position;
    const double r = rel.norm();
    const int z = obstacle_zone(angle_of(rel) - robot.heading_rad, r, g, g.static_front_m, g.static_front_side_m,
                                g.static_side_m);
    if (z >= 0) hits[static_cast<std::size_t>(z)] = std::min(hits[static_cast<std::size_t>(z)], r);
  }
  return hits;
}

struct Tally {
  long scans = 0, with_h = 0, zones_seen = 0, near_points = 0;
  double worst_point_error_m = 0.0;
};

// Both searches on `scan` from `robot`, bit for bit; the approximate points within bounds.
// `near_m` below the searches' radii sends them through the full loop over the beams.
void expect_same_with(const LrfScan& scan, const Pose& robot, double near_m, Tally& tally, const std::string& where) {
  ScanHits hits;
  hits.assign(scan, robot, near_m);
  ASSERT_EQ(hits.size(), scan.ranges_m.size());
  const Vec2 heading = unit_from_angle(robot.heading_rad);
  for (std::size_t k = 0; k < hits.size(); ++k) {
    const Vec2 d = scan.hit_point(static_cast<int>(k)) - robot.position;
    const Vec2 exact(heading.dot(d), heading.x() * d.y() - heading.y() * d.x());  // forward, left
    const double error = (Vec2(hits.forward_m(k), hits.left_m(k)) - exact).norm();
    tally.worst_point_error_m = std::max(tally.worst_point_error_m, error);
    ASSERT_LE(error, hits.tolerance_m() + 1e-12) << where << " beam " << k;
  }
  const RobotConstants c;
  const double reach_range = c.ellipse_major_m + 2.0 * 0.17;
  const std::optional<Vec2> fast = closest_static_point(scan, hits, c, reach_range);
  const std::optional<Vec2> plain = plain_closest_static_point(scan, robot, c, reach_range);
  ASSERT_EQ(fast.has_value(), plain.has_value()) << where;
  if (plain) {
    ASSERT_EQ(fast->x(), plain->x()) << where;
    ASSERT_EQ(fast->y(), plain->y()) << where;
  }
  const StateGeometry g;
  const std::array<double, 5> zones = static_zone_hits(scan, hits, g);
  const std::array<double, 5> plain_zones = plain_static_zone_hits(scan, robot, g);
  for (std::size_t z = 0; z < 5; ++z) {
    ASSERT_EQ(zones[z], plain_zones[z]) << where << " zone " << z;
    tally.zones_seen += plain_zones[z] < kInf;
  }
  // The motion guard's points near the footprint: the same points in the same order.
  for (double reach : {0.3, 0.6, 1.0}) {
    const std::vector<Vec2> near = nearby_obstacle_points(scan, hits, reach);
    const std::vector<Vec2> plain_near = nearby_obstacle_points(scan, robot.position, reach);
    ASSERT_EQ(near.size(), plain_near.size()) << where;
    for (std::size_t i = 0; i < near.size(); ++i) ASSERT_EQ(near[i], plain_near[i]) << where;
    tally.near_points += static_cast<long>(near.size());
  }
  ++tally.scans;
  tally.with_h += plain.has_value();
}

void expect_same(const LrfScan& scan, const Pose& robot, Tally& tally, const std::string& where) {
  expect_same_with(scan, robot, ScanHits::kNear_m, tally, where);
  if (!::testing::Test::HasFatalFailure()) expect_same_with(scan, robot, 0.2, tally, where + " (no near list)");
}

Vec2 uniform_in(const Bounds& b, Mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  return {b.min.x() + u(rng) * (b.max.x() - b.min.x()), b.min.y() + u(rng) * (b.max.y() - b.min.y())};
}

// assign()'s two-beams-at-a-time pass against the one-beam formulas: every hit in the robot's
// frame, the least squared distance of an obstacle hit and the near list, bit for bit, on random
// scans of odd and even length with obstacles, people and misses mixed.
TEST(ScanHits, AssignGivesTheOneBeamFormulasOnRandomScans) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  ScanHits hits;
  for (int trial = 0; trial < 300; ++trial) {
    LrfScan scan;
    const std::size_t n = trial % 2 == 0 ? 683 : 682 + static_cast<std::size_t>(trial % 7);
    scan.max_range_m = 5.6;
    scan.field_of_view_rad = 240.0 * kPi / 180.0;
    const Pose robot{{10.0 * u(rng) - 5.0, 10.0 * u(rng) - 5.0}, 6.0 * u(rng) - 3.0};
    scan.sensor.heading_rad = robot.heading_rad;
    scan.sensor.position = robot.position + 0.17 * unit_from_angle(robot.heading_rad);
    const double obstacle_share = u(rng);
    for (std::size_t k = 0; k < n; ++k) {
      const double kind = u(rng);
      scan.hit_kinds.push_back(kind < obstacle_share               ? HitKind::obstacle
                               : kind < 0.5 + 0.5 * obstacle_share ? HitKind::person
                                                                   : HitKind::none);
      scan.ranges_m.push_back(trial % 5 == 0 && k % 9 == 0 ? 0.0f : static_cast<float>(5.6 * u(rng)));
    }
    hits.assign(scan, robot);
    ASSERT_EQ(hits.size(), n);
    const Vec2 base = scan.sensor.position - robot.position, heading = unit_from_angle(robot.heading_rad);
    const double base_forward = heading.x() * base.x() + heading.y() * base.y();
    const double base_left = heading.x() * base.y() - heading.y() * base.x();
    double least = kInf;
    std::vector<std::size_t> near, visited;
    for (std::size_t k = 0; k < n; ++k) {
      const double a = scan.beam_angle_rad(static_cast<int>(k));
      ASSERT_EQ(hits.forward_m(k), base_forward + double(scan.ranges_m[k]) * std::cos(a)) << k;
      ASSERT_EQ(hits.left_m(k), base_left + double(scan.ranges_m[k]) * std::sin(a)) << k;
      if (scan.hit_kinds[k] != HitKind::obstacle) continue;
      least = std::min(least, hits.distance2_m2(k));
      if (hits.distance2_m2(k) <= ScanHits::kNear_m * ScanHits::kNear_m) near.push_back(k);
    }
    ASSERT_EQ(hits.least_distance2_m2(), least) << trial;
    hits.for_each_near(ScanHits::kNear_m, [&](std::size_t k) { visited.push_back(k); });
    ASSERT_EQ(visited, near) << trial;
  }
}

TEST(ScanHits, SameChoicesAsThePlainLoopsOnRandomPosesInEachShippedScenario) {
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(source_dir() / "scenarios")) {
    if (entry.path().extension() != ".json") continue;
    ++files;
    Scenario scenario = load_scenario(entry.path());
    Mt19937_64 rng(5);
    std::uniform_real_distribution<double> heading(-kPi, kPi);
    Tally tally;
    for (int pose = 0; pose < 300; ++pose) {
      scenario.robot_start = {uniform_in(scenario.bounds, rng), heading(rng)};
      const World world(scenario);
      LrfScanner scanner(world, lrf_model(scenario.lrf.preset));
      const LrfScan scan = scanner.scan(world, pose % 2 ? scenario.lrf.noise_stddev_m : 0.0, &rng);
      expect_same(scan, {world.robot().position, world.robot().heading_rad}, tally,
                  entry.path().stem().string() + " pose " + std::to_string(pose));
      if (HasFatalFailure()) return;
    }
    EXPECT_GT(tally.with_h, tally.scans / 2) << entry.path();
    EXPECT_GT(tally.zones_seen, tally.scans / 4) << entry.path();
    EXPECT_GT(tally.near_points, 0) << entry.path();
    EXPECT_LT(tally.worst_point_error_m, 1e-11) << entry.path();  // far inside the 1e-7 m bound
  }
  EXPECT_GE(files, 6);
}

// A synthetic scan: obstacle hits at the given (beam, range) pairs, nothing on the others.
LrfScan synthetic_scan(const LrfModel& model, const Pose& sensor) {
  LrfScan s;
  s.sensor = sensor;
  s.max_range_m = model.max_range_m;
  s.field_of_view_rad = model.field_of_view_rad;
  s.ranges_m.assign(static_cast<std::size_t>(model.beam_count), static_cast<float>(model.max_range_m));
  s.hit_kinds.assign(static_cast<std::size_t>(model.beam_count), HitKind::none);
  return s;
}

// The range along beam k that puts its hit at `distance_m` from the robot's centre (the
// sensor sits `offset_m` ahead of it), when there is one.
std::optional<double> range_for_distance(const LrfScan& s, int k, double offset_m, double distance_m) {
  const double angle = s.beam_angle_rad(k);
  // |offset e_x + t u|^2 = distance^2, u at `angle` from the heading.
  const double b = offset_m * std::cos(angle), cc = offset_m * offset_m - distance_m * distance_m;
  const double disc = b * b - cc;
  if (disc < 0.0) return std::nullopt;
  const double t = -b + std::sqrt(disc);
  return t > 0.02 ? std::optional<double>(t) : std::nullopt;
}

TEST(ScanHits, SameChoicesAsThePlainLoopsOnHitsPlacedOnZoneBordersAndReaches) {
  const LrfModel model = lrf_model(LrfPreset::urg_04lx);
  const StateGeometry g;
  const RobotConstants c;
  Mt19937_64 rng(29);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Tally tally;
  const double offset = 0.17;
  // Headings small and large (an unwrapped heading after many turns, and past the rotation
  // limit where the points are computed exactly).
  for (double heading : {0.0, 0.5 * kPi, -2.0, 1234.5, -98765.4, 3.0e6}) {
    for (int trial = 0; trial < 60; ++trial) {
      const Vec2 robot(10.0 * u(rng) - 5.0, 10.0 * u(rng) - 5.0);
      const Pose sensor{robot + offset * unit_from_angle(heading), heading};
      LrfScan scan = synthetic_scan(model, sensor);
      for (int k = 0; k < model.beam_count; ++k) {
        const double roll = u(rng);
        if (roll < 0.3) continue;
        // Distances at the zone reaches (and a float's step either side), at the ellipse's
        // axes, repeated (ties), or anywhere.
        const std::array<double, 8> special = {g.static_front_m,       g.static_front_side_m,
                                               g.static_side_m,        c.ellipse_major_m,
                                               c.ellipse_minor_m,      1.0,
                                               g.static_front_m * 0.5, 0.45};
        double distance = 0.2 + 3.0 * u(rng);
        if (roll < 0.8) distance = special[static_cast<std::size_t>(8.0 * u(rng))];
        std::optional<double> range = range_for_distance(scan, k, offset, distance);
        if (!range) continue;
        float r = static_cast<float>(*range);
        if (u(rng) < 0.3) r = std::nextafter(r, u(rng) < 0.5 ? 0.0f : 10.0f);
        scan.ranges_m[static_cast<std::size_t>(k)] = r;
        scan.hit_kinds[static_cast<std::size_t>(k)] = u(rng) < 0.9 ? HitKind::obstacle : HitKind::person;
      }
      expect_same(scan, {robot, heading}, tally, "heading " + std::to_string(heading));
      if (HasFatalFailure()) return;
    }
  }
  EXPECT_GT(tally.zones_seen, tally.scans);
}

TEST(ScanHits, BeamsOnTheZoneSectorBordersAreDecidedExactly) {
  // Hits exactly on the bearings 20, 60 and 120 degrees from the robot's heading (seen from the
  // robot's centre), where the exact zone test alone can tell the sector.
  const LrfModel model = lrf_model(LrfPreset::urg_04lx);
  const StateGeometry g;
  Tally tally;
  for (double heading : {0.0, 0.3, 700.0}) {
    const Vec2 robot(1.0, -2.0);
    const Pose sensor{robot + 0.17 * unit_from_angle(heading), heading};
    LrfScan scan = synthetic_scan(model, sensor);
    for (double border : {g.front_half_rad, g.front_side_rad, g.side_rad}) {
      for (double side : {1.0, -1.0}) {
        for (double distance : {0.5, 0.75, 1.1}) {
          const Vec2 p = robot + distance * unit_from_angle(heading + side * border);
          const Vec2 rel = p - sensor.position;
          const double bearing = wrap_angle(angle_of(rel) - heading);
          const int k = static_cast<int>(std::lround((bearing + 0.5 * model.field_of_view_rad) /
                                                     (model.field_of_view_rad / (model.beam_count - 1))));
          if (k < 0 || k >= model.beam_count) continue;
          // The range that puts beam k's hit nearest to p.
          scan.ranges_m[static_cast<std::size_t>(k)] = static_cast<float>(rel.norm());
          scan.hit_kinds[static_cast<std::size_t>(k)] = HitKind::obstacle;
        }
      }
    }
    expect_same(scan, {robot, heading}, tally, "borders at heading " + std::to_string(heading));
    if (HasFatalFailure()) return;
  }
  EXPECT_GT(tally.zones_seen, 0);
}

TEST(ScanHits, ClassifyStateGivesTheSameStateWithAndWithoutPreparedHits) {
  Scenario scenario = load_scenario(source_dir() / "scenarios" / "test_narrow.json");
  scenario.robot_start.position.x() = 0.5;  // 0.5 m from the corridor's left wall
  const World world(scenario);
  LrfScanner scanner(world, lrf_model(scenario.lrf.preset));
  const LrfScan scan = scanner.scan(world, 0.0, nullptr);
  StateInputs in;
  in.robot = {world.robot().position, world.robot().heading_rad};
  in.goal = scenario.goal.position;
  in.scan = &scan;
  const StateFeatures own = classify_state(in);
  ScanHits hits;
  hits.assign(scan, in.robot);
  in.hits = &hits;
  const StateFeatures prepared = classify_state(in);
  EXPECT_EQ(own.static_zones, prepared.static_zones);
  // The wall on the left reaches into the front-left sector and, 20 deg off the heading, into the front.
  EXPECT_EQ(own.static_zones, (std::vector<int>{1, 4}));
}

TEST(ScanHits, TheMotionGuardCommandsTheSameWithAndWithoutPreparedHits) {
  // The drive skips the guard's points when the prepared hits show none within the sweep: the
  // same command as the guard over the plain points, near walls and away from them, at rest and
  // at full speed, and some commands really limited (the comparison is not vacuous).
  int limited = 0, skipped = 0, poses = 0;
  for (const char* name : {"test_narrow", "test_indoor", "test_outdoor"}) {
    Scenario scenario = load_scenario(source_dir() / "scenarios" / (std::string(name) + ".json"));
    Mt19937_64 rng(17);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (int pose = 0; pose < 400; ++pose, ++poses) {
      scenario.robot_start = {uniform_in(scenario.bounds, rng), 2.0 * kPi * u(rng) - kPi};
      const World world(scenario);
      LrfScanner scanner(world, lrf_model(scenario.lrf.preset));
      const LrfScan scan = scanner.scan(world, scenario.lrf.noise_stddev_m, &rng);
      ForceInputs in;
      in.robot = {world.robot().position, world.robot().heading_rad};
      in.goal = in.robot.position + (0.5 + 3.0 * u(rng)) * unit_from_angle(2.0 * kPi * u(rng));
      ScanHits hits;
      hits.assign(scan, in.robot);
      const Vec2 v_desired = 1.2 * u(rng) * unit_from_angle(in.robot.heading_rad + 0.6 * (u(rng) - 0.5));
      SfgmParameters gains;
      const RobotSpec spec;
      RobotDrive plain(spec, DriveConfig{true, 0.03}), prepared(spec, DriveConfig{true, 0.03});
      const RobotCommand a = plain.command(in, scan, v_desired, gains, 0.1, {}, nullptr);
      const RobotCommand b = prepared.command(in, scan, v_desired, gains, 0.1, {}, &hits);
      ASSERT_EQ(a.forward_mps, b.forward_mps) << name << " pose " << pose;
      ASSERT_EQ(a.turn_rps, b.turn_rps) << name << " pose " << pose;
      RobotDrive unguarded(spec, DriveConfig{false, 0.03});
      const RobotCommand free = unguarded.command(in, scan, v_desired, gains, 0.1, {}, nullptr);
      limited += free.forward_mps != a.forward_mps || free.turn_rps != a.turn_rps;
      const Footprint footprint{spec.length_m, spec.width_m, 0.03};
      skipped += std::sqrt(hits.least_distance2_m2()) > guard_sweep_radius_m(footprint, free.forward_mps, 0.1) + 1e-6;
    }
  }
  EXPECT_GT(limited, poses / 50);
  EXPECT_GT(skipped, poses / 4);
}

}  // namespace
}  // namespace sfgm
