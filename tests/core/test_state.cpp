// State of eq. (16)-(17) / Table I: hand-placed situations and the full round trip.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <random>

#include "core/model/state.hpp"

namespace sfgm {
namespace {

constexpr double kDeg = kPi / 180.0;
constexpr double kInf = std::numeric_limits<double>::infinity();

// Robot at the origin facing +x, goal straight ahead, no partner, nothing around.
StateInputs empty_inputs() {
  StateInputs in;
  in.robot.position = {0.0, 0.0};
  in.robot.heading_rad = 0.0;
  in.goal = {10.0, 0.0};
  return in;
}

PartnerObservation partner_at(Vec2 position, double movement_rad, double head_rad) {
  PartnerObservation p;
  p.position = position;
  p.movement_direction_rad = movement_rad;
  p.head_direction_rad = head_rad;
  return p;
}

// A URG-04LX-like scan from a sensor 0.17 m ahead of the robot; every beam misses.
LrfScan empty_scan() {
  LrfScan scan;
  scan.sensor.position = {0.17, 0.0};
  scan.sensor.heading_rad = 0.0;
  scan.max_range_m = 5.6;
  scan.field_of_view_rad = 240.0 * kDeg;
  scan.ranges_m.assign(683, 5.6f);
  scan.hit_kinds.assign(683, HitKind::none);
  return scan;
}

// Makes the beam closest to the direction of `point` (seen from the sensor) hit `point`.
void add_hit(LrfScan& scan, Vec2 point) {
  const Vec2 rel = point - scan.sensor.position;
  const double wanted = wrap_angle(angle_of(rel) - scan.sensor.heading_rad);
  int best = 0;
  for (int i = 0; i < static_cast<int>(scan.ranges_m.size()); ++i)
    if (std::abs(scan.beam_angle_rad(i) - wanted) < std::abs(scan.beam_angle_rad(best) - wanted)) best = i;
  scan.ranges_m[static_cast<std::size_t>(best)] = static_cast<float>(rel.norm());
  scan.hit_kinds[static_cast<std::size_t>(best)] = HitKind::obstacle;
}

TEST(State, EmptySituationIsIndexZero) {
  const StateInputs in = empty_inputs();
  const StateFeatures f = classify_state(in);
  EXPECT_EQ(f.partner_zone, -1);
  EXPECT_EQ(f.partner_movement, -1);
  EXPECT_EQ(f.partner_head, -1);
  EXPECT_EQ(f.robot_heading, 0);
  EXPECT_TRUE(f.static_zones.empty());
  EXPECT_TRUE(f.dynamic_zones.empty());
  EXPECT_EQ(encode_state(f).index, 0u);
}

TEST(State, PartnerBehindAtTwoMetresWalkingTowardsAndLookingAtTheRobot) {
  StateInputs in = empty_inputs();
  in.partner = partner_at({-2.0, 0.0}, 0.0, 0.0);  // walks and looks along +x: at the robot
  in.partner_speed_mps = 0.5;
  const StateFeatures f = classify_state(in);
  EXPECT_EQ(f.partner_zone, 1);      // p1: comfort band, behind
  EXPECT_EQ(f.partner_movement, 0);  // b0
  EXPECT_EQ(f.partner_head, 0);      // f0
  const StateCode s = encode_state(f);
  EXPECT_EQ(s.parts[0], 2u);  // w1 of the partner row
  EXPECT_EQ(s.parts[1], 5u);
  EXPECT_EQ(s.parts[2], 20u);
  EXPECT_EQ(s.index, 27u);  // 2 + 5 + 20
}

TEST(State, PartnerZonesByDistanceAndBearing) {
  StateInputs in = empty_inputs();
  in.partner_speed_mps = 0.3;
  in.partner = partner_at({-1.2, 0.0}, 0.0, 0.0);
  EXPECT_EQ(classify_state(in).partner_zone, 0);  // too close
  in.partner = partner_at({-3.5, 0.0}, 0.0, 0.0);
  EXPECT_EQ(classify_state(in).partner_zone, 2);  // too far
  in.partner = partner_at({0.0, 2.2}, -kPi / 2, -kPi / 2);
  EXPECT_EQ(classify_state(in).partner_zone, 3);   // comfort distance, beside
  in.partner = partner_at({-1.5, 1.5}, 0.0, 0.0);  // 2.12 m at bearing 135 deg
  EXPECT_EQ(classify_state(in).partner_zone, 1);
}

TEST(State, PartnerMovementAndHead) {
  StateInputs in = empty_inputs();
  in.partner_speed_mps = 0.5;
  // Partner behind at (-2, 0): the line partner -> robot points along +x.
  in.partner = partner_at({-2.0, 0.0}, 90.0 * kDeg, 60.0 * kDeg);
  StateFeatures f = classify_state(in);
  EXPECT_EQ(f.partner_movement, 1);  // sideways
  EXPECT_EQ(f.partner_head, 1);      // head 60 deg to the left of the robot line
  in.partner = partner_at({-2.0, 0.0}, kPi, -60.0 * kDeg);
  f = classify_state(in);
  EXPECT_EQ(f.partner_movement, 2);  // away
  EXPECT_EQ(f.partner_head, 2);      // right
  in.partner = partner_at({-2.0, 0.0}, 0.0, 150.0 * kDeg);
  f = classify_state(in);
  EXPECT_EQ(f.partner_head, 3);  // looking away
  EXPECT_EQ(encode_state(f).index, 2u + 5u + 80u);
  in.partner_speed_mps = 0.01;  // standing still: no movement segment
  EXPECT_EQ(classify_state(in).partner_movement, -1);
}

TEST(State, RobotHeadingAgainstGoal) {
  StateInputs in = empty_inputs();
  in.goal = {10.0 * std::cos(10 * kDeg), 10.0 * std::sin(10 * kDeg)};
  EXPECT_EQ(classify_state(in).robot_heading, 0);
  in.goal = {10.0 * std::cos(30 * kDeg), 10.0 * std::sin(30 * kDeg)};
  EXPECT_EQ(classify_state(in).robot_heading, 1);  // goal to the left
  EXPECT_EQ(encode_state(classify_state(in)).index, 100u);
  in.goal = {0.0, -5.0};
  EXPECT_EQ(classify_state(in).robot_heading, 2);  // goal to the right
  EXPECT_EQ(encode_state(classify_state(in)).index, 200u);
}

TEST(State, ObstacleAheadLeftIsS1) {
  StateInputs in = empty_inputs();
  LrfScan scan = empty_scan();
  add_hit(scan, {std::cos(40 * kDeg), std::sin(40 * kDeg)});  // 1 m at 40 deg from the centre
  in.scan = &scan;
  const StateFeatures f = classify_state(in);
  ASSERT_EQ(f.static_zones, std::vector<int>({1}));
  EXPECT_TRUE(static_region_ahead(f));
  EXPECT_EQ(encode_state(f).index, 600u);
}

TEST(State, StaticSectorsAndRanges) {
  StateInputs in = empty_inputs();
  LrfScan scan = empty_scan();
  in.scan = &scan;
  add_hit(scan, {1.5, 0.0});  // front, 1.5 m < 1.8
  EXPECT_EQ(classify_state(in).static_zones, std::vector<int>({4}));
  scan = empty_scan();
  add_hit(scan, {2.0, 0.0});  // front but beyond 1.8 m
  EXPECT_TRUE(classify_state(in).static_zones.empty());
  scan = empty_scan();
  add_hit(scan, {0.05, -0.6});  // right, 0.6 m
  EXPECT_EQ(classify_state(in).static_zones, std::vector<int>({3}));
  EXPECT_EQ(encode_state(classify_state(in)).parts[4], 1200u);
  scan.hit_kinds.assign(scan.hit_kinds.size(), HitKind::person);  // people are not static
  EXPECT_TRUE(classify_state(in).static_zones.empty());
}

TEST(State, ThreeAheadZonesKeepTheCloserSidePlusFront) {
  StateInputs in = empty_inputs();
  LrfScan scan = empty_scan();
  add_hit(scan, {1.2, 0.0});                                               // s4
  add_hit(scan, {0.9 * std::cos(40 * kDeg), 0.9 * std::sin(40 * kDeg)});   // s1 at 0.9 m
  add_hit(scan, {0.6 * std::cos(40 * kDeg), -0.6 * std::sin(40 * kDeg)});  // s2 at 0.6 m
  in.scan = &scan;
  const StateFeatures f = classify_state(in);
  EXPECT_EQ(f.static_zones, std::vector<int>({2, 4}));
  EXPECT_EQ(encode_state(f).parts[4], 3300u);  // 900 + 2400
}

TEST(State, PersonAheadIsD4AndPersonFrontRightIsD2) {
  StateInputs in = empty_inputs();
  in.people.push_back({{2.5, 0.0}, 0.25});  // surface at 2.25 m < 2.5
  StateFeatures f = classify_state(in);
  EXPECT_EQ(f.dynamic_zones, std::vector<int>({4}));
  EXPECT_EQ(encode_state(f).index, 28800u);
  in.people.push_back({{1.0, -1.0}, 0.25});  // -45 deg, surface 1.16 m
  f = classify_state(in);
  EXPECT_EQ(f.dynamic_zones, std::vector<int>({2, 4}));
  EXPECT_EQ(encode_state(f).index, 39600u);
  EXPECT_TRUE(dynamic_region_ahead(f));
  in.people = {{{-2.0, 0.0}, 0.25}};  // behind: no zone
  EXPECT_TRUE(classify_state(in).dynamic_zones.empty());
}

// classify_state skips the bearing of people beyond every dynamic zone's reach: the zones
// are those of obstacle_zone() applied to every person, on random crowds.
TEST(State, DynamicZonesAreThoseOfEveryPerson) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> coordinate(-4.0, 4.0), radius(0.0, 0.4), heading(-kPi, kPi);
  const StateGeometry g;
  int zoned = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    StateInputs in = empty_inputs();
    in.robot = {{coordinate(rng), coordinate(rng)}, heading(rng)};
    std::array<double, 5> hits{kInf, kInf, kInf, kInf, kInf};
    for (int k = trial % 6; k > 0; --k) {
      const DynamicObstacle person{{coordinate(rng), coordinate(rng)}, radius(rng)};
      in.people.push_back(person);
      const Vec2 rel = person.position - in.robot.position;
      const double r = std::max(0.0, rel.norm() - person.radius_m);
      const int z = obstacle_zone(angle_of(rel) - in.robot.heading_rad, r, g, g.dynamic_front_m, g.dynamic_front_side_m,
                                  g.dynamic_side_m);
      if (z >= 0) hits[static_cast<std::size_t>(z)] = std::min(hits[static_cast<std::size_t>(z)], r), ++zoned;
    }
    ASSERT_EQ(classify_state(in).dynamic_zones, map_zone_combination(hits)) << trial;
  }
  EXPECT_GT(zoned, 1000);  // the crowds do reach into the zones
}

TEST(State, ZoneSetsNeedNotBeSorted) {
  EXPECT_EQ(code_of_zone_set({4, 1}), code_of_zone_set({1, 4}));
  EXPECT_EQ(code_of_zone_set({4, 2}), 11);
  EXPECT_EQ(code_of_zone_set({2, 1}), -1);
}

TEST(State, ZoneCombinationsMapOntoTableOne) {
  EXPECT_EQ(map_zone_combination({kInf, kInf, kInf, kInf, kInf}), std::vector<int>{});
  EXPECT_EQ(map_zone_combination({0.5, kInf, kInf, 0.4, kInf}), std::vector<int>({3}));  // s0+s3
  EXPECT_EQ(map_zone_combination({kInf, 0.5, 0.9, kInf, kInf}), std::vector<int>({1}));  // s1+s2
  EXPECT_EQ(map_zone_combination({0.3, kInf, kInf, kInf, 1.0}), std::vector<int>({4}));  // s0+s4
  EXPECT_EQ(map_zone_combination({0.3, 1.0, kInf, 0.2, 1.5}), std::vector<int>({1, 4}));
}

TEST(State, EveryIndexDecodesAndEncodesBack) {
  // Table I: partner 5 (none, p0-p3) x movement 4 (none, b0-b2) x head 5 (none, f0-f3) x
  // heading 3 (h0-h2) x static 12 x dynamic 12 region codes = 43,200 states.
  EXPECT_EQ(kStateCount, 5u * 4u * 5u * 3u * 12u * 12u);
  for (std::uint32_t i = 0; i < kStateCount; ++i) {
    const StateCode s = encode_state(decode_state(i));
    ASSERT_EQ(s.index, i);
    ASSERT_EQ(state_code(i).parts, s.parts);
  }
  EXPECT_THROW(state_code(kStateCount), std::out_of_range);
}

TEST(State, DecodeGivesTheFeatures) {
  // 39600 + 900 + 200 + 60 + 10 + 3: d2+d4, s2, h2, f2, b1, p2.
  const StateFeatures f = decode_state(39600 + 900 + 200 + 60 + 10 + 3);
  EXPECT_EQ(f.partner_zone, 2);
  EXPECT_EQ(f.partner_movement, 1);
  EXPECT_EQ(f.partner_head, 2);
  EXPECT_EQ(f.robot_heading, 2);
  EXPECT_EQ(f.static_zones, std::vector<int>({2}));
  EXPECT_EQ(f.dynamic_zones, std::vector<int>({2, 4}));
  EXPECT_FALSE(partner_in_comfort_region(f));
  EXPECT_TRUE(partner_in_comfort_region(decode_state(4)));  // p3
}

TEST(State, EncodeRejectsSetsWithoutACode) {
  StateFeatures f;
  f.static_zones = {1, 2};
  EXPECT_THROW(encode_state(f), std::invalid_argument);
  f.static_zones = {};
  f.partner_zone = 4;
  EXPECT_THROW(encode_state(f), std::invalid_argument);
}

TEST(State, LateralRegionsAreNotAhead) {
  StateFeatures f;
  f.static_zones = {0};
  EXPECT_FALSE(static_region_ahead(f));
  f.static_zones = {};
  EXPECT_FALSE(static_region_ahead(f));
  f.static_zones = {1, 4};
  EXPECT_TRUE(static_region_ahead(f));
}

}  // namespace
}  // namespace sfgm
