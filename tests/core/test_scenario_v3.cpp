// Scenario format version 3: per-person reacts_to_robot and gives_way, the partner's
// behaviour object and the tier; older files mean the defaults and are written back as they
// were. The model honours each key (worked out by hand beside each case).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "core/base/source_dir.hpp"
#include "core/io/scenario_io.hpp"
#include "core/sim/episode.hpp"
#include "core/sim/partner.hpp"
#include "core/sim/pedestrians.hpp"
#include "core/sim/world.hpp"

namespace sfgm {
namespace {

const double kDt = EpisodeConfig{}.physics_step_s;

const char* kV3 = R"({
  "format": "sfgm-scenario", "version": 3, "name": "v3", "tier": "hard", "description": "",
  "bounds": {"min": [0, 0], "max": [10, 10]}, "obstacles": [],
  "robot": {"start": [2, 2], "heading_deg": 0}, "goal": {"position": [8, 8], "radius_m": 0.5},
  "partner": {"start": [1, 2], "radius_m": 0.25, "max_speed_mps": 0.5,
              "behaviour": {"min_speed_mps": 0.3, "pause_every_s": [4, 8], "pause_duration_s": [1, 2.5],
                            "right_of_way": false}},
  "people": [
    {"name": "a", "kind": "route", "start": [5, 5], "waypoints": [[6, 5]], "speed_mps": 1, "loop": false,
     "radius_m": 0.25, "reacts_to_robot": false},
    {"name": "b", "kind": "free", "start": [7, 2], "waypoints": [], "speed_mps": 1, "loop": false,
     "radius_m": 0.25, "gives_way": false}],
  "lrf": {"preset": "URG-04LX", "noise_stddev_m": 0}, "time_limit_s": 60, "seed": 1
})";

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

// The first problem's JSON pointer (empty when the text is read without one).
std::string first_problem(const std::string& text) {
  try {
    parse_scenario(text, "t.json");
  } catch (const ScenarioError& e) {
    return e.issues().at(0).pointer;
  }
  return "";
}

TEST(ScenarioV3, ReadsEveryNewFieldAndWritesItBack) {
  const Scenario s = parse_scenario(kV3, "v3.json");
  EXPECT_EQ(s.tier, "hard");
  EXPECT_FALSE(s.people[0].reacts_to_robot);
  EXPECT_TRUE(s.people[0].gives_way);
  EXPECT_TRUE(s.people[1].reacts_to_robot);
  EXPECT_FALSE(s.people[1].gives_way);
  const PartnerBehaviourSpec& b = s.partner.behaviour;
  EXPECT_DOUBLE_EQ(b.min_speed_mps, 0.3);
  EXPECT_DOUBLE_EQ(b.pause_every_min_s, 4.0);
  EXPECT_DOUBLE_EQ(b.pause_every_max_s, 8.0);
  EXPECT_DOUBLE_EQ(b.pause_duration_min_s, 1.0);
  EXPECT_DOUBLE_EQ(b.pause_duration_max_s, 2.5);
  EXPECT_FALSE(b.right_of_way);
  const nlohmann::json j = scenario_to_json(s);
  EXPECT_EQ(j.at("version"), 3);
  EXPECT_EQ(j.at("tier"), "hard");
  EXPECT_EQ(j.at("people").at(0).at("reacts_to_robot"), false);
  EXPECT_FALSE(j.at("people").at(0).contains("gives_way"));  // defaults are not written
  EXPECT_EQ(j.at("people").at(1).at("gives_way"), false);
  EXPECT_EQ(j.at("partner").at("behaviour").at("pause_duration_s"), nlohmann::json::parse("[1.0, 2.5]"));
  EXPECT_EQ(scenario_to_json(parse_scenario(j.dump(), "back.json")), j);
  // Only the tier differs from the defaults: still version 3.
  Scenario only_tier = parse_scenario(kV3, "v3.json");
  only_tier.people.clear();
  only_tier.partner.behaviour = {};
  EXPECT_EQ(scenario_to_json(only_tier).at("version"), 3);
  only_tier.tier.clear();
  EXPECT_EQ(scenario_to_json(only_tier).at("version"), 1);
}

TEST(ScenarioV3, OlderFilesKeepTheDefaultsAndTheirVersion) {
  for (const char* name : {"scenarios/test_narrow.json", "scenarios/validation/doorway_003.json"}) {
    const Scenario s = load_scenario(source_dir() / name);
    EXPECT_TRUE(s.tier.empty());
    EXPECT_DOUBLE_EQ(s.partner.behaviour.min_speed_mps, 0.0);
    EXPECT_FALSE(s.partner.behaviour.pauses());
    EXPECT_TRUE(s.partner.behaviour.right_of_way);
    for (const PersonSpec& p : s.people) EXPECT_TRUE(p.reacts_to_robot && p.gives_way);
    // Written back byte for byte (the version they had).
    EXPECT_EQ(scenario_text(s), scenario_text(load_scenario(source_dir() / name))) << name;
    EXPECT_LE(scenario_to_json(s).at("version"), 2) << name;
  }
}

TEST(ScenarioV3, VersionTwoRefusesTheNewKeysAndBadValuesAreLocated) {
  const std::string v2 = replaced(kV3, "\"version\": 3", "\"version\": 2");
  EXPECT_EQ(first_problem(v2), "/tier");
  EXPECT_EQ(first_problem(replaced(v2, "\"tier\": \"hard\",", "")), "/partner/behaviour");
  EXPECT_EQ(first_problem(replaced(kV3, "\"hard\"", "\"brutal\"")), "/tier");
  EXPECT_EQ(first_problem(replaced(kV3, "\"min_speed_mps\": 0.3", "\"min_speed_mps\": 0.6")),
            "/partner/behaviour/min_speed_mps");  // above max_speed_mps 0.5
  EXPECT_EQ(first_problem(replaced(kV3, "\"pause_every_s\": [4, 8], ", "")), "/partner/behaviour/pause_every_s");
  EXPECT_EQ(first_problem(replaced(kV3, "[1, 2.5]", "[3, 2.5]")), "/partner/behaviour/pause_duration_s");
  EXPECT_EQ(first_problem(replaced(kV3, "\"gives_way\": false", "\"gives_way\": 0")), "/people/1/gives_way");
}

// A 20 m x 12 m hall split at x = 10 by a wall with a 1.0 m door at y = 5.5..6.5 (as in
// test_passing.cpp): the partner stands just past the door, the robot far off on the
// walker's side, and the walker going east through the door is held by the partner.
Scenario door_face_off() {
  Scenario s;
  s.name = "door";
  s.bounds = {{0.0, 0.0}, {20.0, 12.0}};
  s.obstacles.push_back(BoxObstacle{{10.0, 2.75}, {0.08, 2.75}, 0.0});
  s.obstacles.push_back(BoxObstacle{{10.0, 9.25}, {0.08, 2.75}, 0.0});
  s.robot_start = {{2.0, 11.0}, 0.0};
  s.goal.position = {1.0, 1.0};
  s.partner.start = {10.55, 6.0};
  PersonSpec p;
  p.name = "walker";
  p.kind = PersonKind::route;
  p.start = {8.0, 6.0};
  p.waypoints = {{14.0, 6.0}};
  s.people.push_back(p);
  return s;
}

// Whether the walker backs off (0.5 m back from the farthest he came, below the door) in 12 s.
bool backs_off(const Scenario& s) {
  World world(s);
  Crowd crowd(s);
  Mt19937_64 rng(3);
  double farthest_x = 0.0;
  bool backed_off = false;
  while (world.time_s() < 12.0) {
    const std::vector<Vec2> v = crowd.update(world, kDt, rng);
    world.command_person(0, v[0]);
    world.command_robot(0.0, 0.0);
    world.command_partner({0.0, 0.0});
    world.step(kDt);
    const Vec2 p = world.person(0).position;
    farthest_x = std::max(farthest_x, p.x());
    if (farthest_x - p.x() > 0.5 && p.y() < 5.6) backed_off = true;
  }
  return backed_off;
}

TEST(ScenarioV3, GiveWayRulesFollowTheKeys) {
  const Scenario base = door_face_off();
  EXPECT_TRUE(backs_off(base)) << "the format 1 behaviour: he gives the partner the right of way";
  Scenario stubborn = base;
  stubborn.people[0].gives_way = false;
  EXPECT_FALSE(backs_off(stubborn));
  Scenario impassive = base;
  impassive.people[0].reacts_to_robot = false;
  EXPECT_FALSE(backs_off(impassive));
  Scenario no_right = base;
  no_right.partner.behaviour.right_of_way = false;
  EXPECT_FALSE(backs_off(no_right));
}

TEST(ScenarioV3, AnImpassiveWalkerFeelsNothingFromTheRobotOrThePartner) {
  // A walker 1 m in front of the standing robot, walking at it: the robot term is
  // 6 exp((0.547 - 1) / 0.5) = 2.43 m/s^2 without anisotropy (it is straight ahead), and
  // zero for an impassive one. Nor does the robot on his line slow him (the headway rule):
  // his goal term is the full v0 / tau = 1 / 0.5 = 2 m/s^2 (from rest), less with it.
  Scenario s;
  s.name = "hall";
  s.bounds = {{0.0, 0.0}, {20.0, 12.0}};
  s.robot_start = {{10.0, 6.0}, 0.0};
  s.goal.position = {1.0, 1.0};
  s.partner.start = {10.0, 3.0};
  PersonSpec p;
  p.name = "w";
  p.kind = PersonKind::route;
  p.start = {9.0, 6.0};
  p.waypoints = {{15.0, 6.0}};
  s.people.push_back(p);
  const World world(s);
  const PersonForces seen = Crowd(s).forces_now(world).at(0);
  EXPECT_NEAR(seen.robot.norm(), 6.0 * std::exp((world.robot().radius_m + 0.25 - 1.0) / 0.5), 1e-6);
  s.people[0].reacts_to_robot = false;
  const World world2(s);
  const PersonForces ignored = Crowd(s).forces_now(world2).at(0);
  EXPECT_EQ(ignored.robot, Vec2(0.0, 0.0));
  EXPECT_NEAR(ignored.goal.x(), 2.0, 1e-12);
  EXPECT_LT(seen.goal.x(), 1.0);
  EXPECT_EQ(ignored.walls, seen.walls);
}

TEST(ScenarioV3, SlowPartnerPausesToLookAsideAndDrawsHisSpeedsInTheRange) {
  Scenario s = parse_scenario(kV3, "v3.json");
  s.people.clear();
  s.robot_start.position = {6.0, 2.0};  // 5 m ahead: he walks, unless he pauses
  Mt19937_64 rng(11);
  Partner partner(s, rng);
  World world(s);
  int paused_steps = 0, pausing_and_still = 0;
  for (int k = 0; k < static_cast<int>(20.0 / kDt); ++k) {
    const Vec2 v = partner.update(world, kDt, rng);
    const double speed = partner.commanded_speed_mps();
    EXPECT_GE(speed, 0.3);
    EXPECT_LE(speed, 0.5);
    if (partner.pausing(world.time_s())) {
      ++paused_steps;
      const double look = std::abs(partner.head_offset_rad(world.time_s()));
      EXPECT_GE(look, 45.0 * kPi / 180.0 - 1e-12);
      EXPECT_LE(look, 90.0 * kPi / 180.0 + 1e-12);
      if (v.norm() < 0.05) ++pausing_and_still;
    }
    world.command_partner(v);
    world.command_robot(0.0, 0.0);
    world.step(kDt);
  }
  // 20 s with a pause every 4-8 s of 1-2.5 s: at least two pauses, at least 2 s in all, and
  // he comes to a stop (relaxation 0.5 s) within each.
  EXPECT_GE(paused_steps * kDt, 2.0);
  EXPECT_GT(pausing_and_still, 0);
}

}  // namespace
}  // namespace sfgm
