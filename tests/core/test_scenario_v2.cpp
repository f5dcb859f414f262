// Scenario format version 2: start delays, routes that leave the scene, free persons' regions
// and the partner-arrival threshold; version 1 files mean the defaults and are written back
// as version 1.
#include <gtest/gtest.h>

#include <random>

#include "core/base/source_dir.hpp"
#include "core/io/scenario_io.hpp"
#include "core/sim/episode.hpp"
#include "core/sim/pedestrians.hpp"
#include "core/sim/world.hpp"

namespace sfgm {
namespace {

// The episode's physics step, so the tests see the motion the episodes see.
const double kDt = EpisodeConfig{}.physics_step_s;

Scenario hall() {
  Scenario s;
  s.name = "hall";
  s.bounds = {{0.0, 0.0}, {20.0, 12.0}};
  s.robot_start.position = {19.0, 11.0};
  s.goal.position = {1.0, 1.0};
  s.partner.start = {17.5, 11.0};
  return s;
}

PersonSpec walker(const Vec2& start, std::vector<Vec2> waypoints) {
  PersonSpec p;
  p.name = "w";
  p.kind = PersonKind::route;
  p.start = start;
  p.waypoints = std::move(waypoints);
  p.speed_mps = 1.0;
  return p;
}

const char* kV2 = R"({
  "format": "sfgm-scenario", "version": 2, "name": "v2", "description": "",
  "bounds": {"min": [0, 0], "max": [10, 10]}, "obstacles": [],
  "robot": {"start": [2, 2], "heading_deg": 0}, "goal": {"position": [8, 8], "radius_m": 0.5},
  "partner": {"start": [1, 2], "radius_m": 0.25, "max_speed_mps": 0.75, "arrival_m": 2.5},
  "people": [
    {"name": "a", "kind": "route", "start": [5, 5], "waypoints": [[6, 5]], "speed_mps": 1, "loop": false,
     "radius_m": 0.25, "start_delay_s": 4, "leave_at_end": true},
    {"name": "b", "kind": "free", "start": [7, 2], "waypoints": [], "speed_mps": 1, "loop": false,
     "radius_m": 0.25, "region": {"min": [6, 1], "max": [9, 4]}}],
  "lrf": {"preset": "URG-04LX", "noise_stddev_m": 0}, "time_limit_s": 60, "seed": 1
})";

TEST(ScenarioV2, ReadsEveryNewFieldAndWritesItBack) {
  const Scenario s = parse_scenario(kV2, "v2.json");
  EXPECT_DOUBLE_EQ(s.partner.arrival_m, 2.5);
  EXPECT_DOUBLE_EQ(s.people[0].start_delay_s, 4.0);
  EXPECT_TRUE(s.people[0].leave_at_end);
  ASSERT_TRUE(s.people[1].region.has_value());
  EXPECT_DOUBLE_EQ(s.people[1].region->max.x(), 9.0);
  const nlohmann::json j = scenario_to_json(s);
  EXPECT_EQ(j.at("version"), 2);
  EXPECT_EQ(j.at("partner").at("arrival_m"), 2.5);
  EXPECT_EQ(j.at("people").at(0).at("start_delay_s"), 4.0);
  EXPECT_EQ(j.at("people").at(0).at("leave_at_end"), true);
  EXPECT_EQ(j.at("people").at(1).at("region"), nlohmann::json::parse(R"({"min": [6.0, 1.0], "max": [9.0, 4.0]})"));
  // Read back, it writes the very same file.
  EXPECT_EQ(scenario_to_json(parse_scenario(j.dump(), "back.json")), j);
}

TEST(ScenarioV2, VersionOneFilesKeepTheDefaultsAndStayVersionOne) {
  const Scenario s = load_scenario(source_dir() / "scenarios/test_narrow.json");
  EXPECT_DOUBLE_EQ(s.partner.arrival_m, 3.0);
  for (const PersonSpec& p : s.people) {
    EXPECT_EQ(p.start_delay_s, 0.0);
    EXPECT_FALSE(p.leave_at_end);
    EXPECT_FALSE(p.region.has_value());
  }
  EXPECT_EQ(scenario_to_json(s).at("version"), 1);
}

TEST(ScenarioV2, VersionOneRefusesTheNewKeysAndBadValuesAreReported) {
  std::string v1 = kV2;
  v1.replace(v1.find("\"version\": 2"), 12, "\"version\": 1");
  EXPECT_THROW(parse_scenario(v1, "v1.json"), FileError);
  std::string both = kV2;
  both.replace(both.find("\"loop\": false"), 13, "\"loop\": true ");
  try {
    parse_scenario(both, "both.json");
    FAIL() << "loop with leave_at_end accepted";
  } catch (const FileError& e) {
    EXPECT_EQ(e.issues().at(0).pointer, "/people/0/leave_at_end");
  }
  std::string outside = kV2;
  outside.replace(outside.find("[7, 2]"), 6, "[2, 8]");
  EXPECT_THROW(parse_scenario(outside, "outside.json"), FileError);
}

TEST(ScenarioV2, DelayedWalkerStandsThenWalksAndLeavesAtTheEnd) {
  Scenario s = hall();
  PersonSpec p = walker({5.0, 5.0}, {{8.0, 5.0}});
  p.start_delay_s = 2.0;
  p.leave_at_end = true;
  s.people.push_back(p);
  World world(s);
  Crowd crowd(s);
  Mt19937_64 rng(1);
  // Until 2 s he stands: exactly at his start.
  while (world.time_s() < 2.0 - 1e-9) {
    const std::vector<Vec2> v = crowd.update(world, kDt, rng);
    EXPECT_EQ(v[0], Vec2(0.0, 0.0));
    world.command_person(0, v[0]);
    world.step(kDt);
  }
  EXPECT_NEAR((world.person(0).position - Vec2(5.0, 5.0)).norm(), 0.0, 1e-9);
  // 3 m at 1 m/s: he reaches (8, 5) within the tolerance in well under 5 s, then leaves.
  while (world.time_s() < 7.0 && !crowd.has_left(0)) {
    const std::vector<Vec2> v = crowd.update(world, kDt, rng);
    world.command_person(0, v[0]);
    world.step(kDt);
  }
  ASSERT_TRUE(crowd.has_left(0));
  EXPECT_GT(world.time_s(), 4.5);  // 2 s standing + at least 2.7 m walked
  world.remove_person(0);
  EXPECT_FALSE(world.person_present(0));
  EXPECT_GT(world.person(0).position.x(), 1000.0);
  // Nothing hits a departed person: the ray along his old line sees nothing.
  EXPECT_EQ(world.ray_cast({5.0, 5.0}, {9.0, 5.0}).kind, HitKind::none);
}

TEST(ScenarioV2, FreePersonKeepsToItsRegion) {
  Scenario s = hall();
  PersonSpec p;
  p.name = "f";
  p.kind = PersonKind::free;
  p.start = {3.0, 3.0};
  p.region = Bounds{{1.0, 1.0}, {6.0, 5.0}};
  s.people.push_back(p);
  World world(s);
  Crowd crowd(s);
  Mt19937_64 rng(3);
  for (int k = 0; k < 1200; ++k) {  // a minute
    const std::vector<Vec2> v = crowd.update(world, kDt, rng);
    const Vec2 goal = crowd.current_goal(0);
    // Goals lie inside the region shrunk by the margin (0.5 m + radius).
    EXPECT_GE(goal.x(), 1.75 - 1e-9);
    EXPECT_LE(goal.x(), 5.25 + 1e-9);
    EXPECT_GE(goal.y(), 1.75 - 1e-9);
    EXPECT_LE(goal.y(), 4.25 + 1e-9);
    world.command_person(0, v[0]);
    world.step(kDt);
  }
}

}  // namespace
}  // namespace sfgm
