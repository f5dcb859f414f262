// The scenario file format (docs/SCENARIO.md): the six shipped scenarios, lossless round
// trips, one specific error per bad file, atomic saves and `sfgm validate`.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "core/base/source_dir.hpp"
#include "core/io/atomic_file.hpp"
#include "core/io/scenario_io.hpp"
#include "core/sim/obstacle_geometry.hpp"

namespace sfgm {
namespace {

namespace fs = std::filesystem;

const fs::path kScenarioDir = sfgm::source_dir() / "scenarios";
const fs::path kBadDir = fs::path(SFGM_TEST_DATA) / "bad_scenarios";
const std::vector<std::string> kShipped = {"train_indoor", "train_outdoor", "train_narrow",
                                           "test_indoor",  "test_outdoor",  "test_narrow"};

fs::path shipped(const std::string& name) { return kScenarioDir / (name + ".json"); }

// A fresh directory under the system temp dir, removed at the end of the test.
class TempDir {
 public:
  TempDir() {
    std::string pattern = (fs::temp_directory_path() / "sfgm_scenario_io_XXXXXX").string();
    path_ = ::mkdtemp(pattern.data());
  }
  ~TempDir() {
    std::error_code ec;
    fs::permissions(path_, fs::perms::owner_all, ec);
    fs::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

std::uint64_t bits(double v) {
  std::uint64_t b;
  std::memcpy(&b, &v, sizeof b);
  return b;
}

// Bit for bit, except that -0 is saved as 0 (a file never says "-0.0"): a + 0.0 is a but for -0.
#define EXPECT_SAME_DOUBLE(a, b) EXPECT_EQ(bits((a) + 0.0), bits(b)) << #a << " = " << (a) << " vs " << (b)

void expect_same(const Vec2& a, const Vec2& b) {
  EXPECT_SAME_DOUBLE(a.x(), b.x());
  EXPECT_SAME_DOUBLE(a.y(), b.y());
}

void expect_same(const std::vector<Vec2>& a, const std::vector<Vec2>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) expect_same(a[i], b[i]);
}

// Bit-exact equality of every field.
void expect_same(const Scenario& a, const Scenario& b) {
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.description, b.description);
  expect_same(a.bounds.min, b.bounds.min);
  expect_same(a.bounds.max, b.bounds.max);
  ASSERT_EQ(a.obstacles.size(), b.obstacles.size());
  for (std::size_t i = 0; i < a.obstacles.size(); ++i) {
    SCOPED_TRACE("obstacle " + std::to_string(i));
    ASSERT_EQ(a.obstacles[i].index(), b.obstacles[i].index());
    if (const auto* wa = std::get_if<WallObstacle>(&a.obstacles[i])) {
      const auto& wb = std::get<WallObstacle>(b.obstacles[i]);
      expect_same(wa->points, wb.points);
      EXPECT_EQ(wa->closed, wb.closed);
    } else if (const auto* ba = std::get_if<BoxObstacle>(&a.obstacles[i])) {
      const auto& bb = std::get<BoxObstacle>(b.obstacles[i]);
      expect_same(ba->center, bb.center);
      expect_same(ba->half_extents_m, bb.half_extents_m);
      EXPECT_SAME_DOUBLE(ba->angle_rad, bb.angle_rad);
    } else if (const auto* pa = std::get_if<PolygonObstacle>(&a.obstacles[i])) {
      expect_same(pa->vertices, std::get<PolygonObstacle>(b.obstacles[i]).vertices);
    } else {
      const auto& ca = std::get<CircleObstacle>(a.obstacles[i]);
      const auto& cb = std::get<CircleObstacle>(b.obstacles[i]);
      expect_same(ca.center, cb.center);
      EXPECT_SAME_DOUBLE(ca.radius_m, cb.radius_m);
    }
  }
  expect_same(a.robot_start.position, b.robot_start.position);
  EXPECT_SAME_DOUBLE(a.robot_start.heading_rad, b.robot_start.heading_rad);
  expect_same(a.goal.position, b.goal.position);
  EXPECT_SAME_DOUBLE(a.goal.radius_m, b.goal.radius_m);
  expect_same(a.partner.start, b.partner.start);
  EXPECT_SAME_DOUBLE(a.partner.radius_m, b.partner.radius_m);
  EXPECT_SAME_DOUBLE(a.partner.max_speed_mps, b.partner.max_speed_mps);
  ASSERT_EQ(a.people.size(), b.people.size());
  for (std::size_t i = 0; i < a.people.size(); ++i) {
    SCOPED_TRACE("person " + std::to_string(i));
    EXPECT_EQ(a.people[i].name, b.people[i].name);
    EXPECT_EQ(a.people[i].kind, b.people[i].kind);
    expect_same(a.people[i].start, b.people[i].start);
    expect_same(a.people[i].waypoints, b.people[i].waypoints);
    EXPECT_SAME_DOUBLE(a.people[i].speed_mps, b.people[i].speed_mps);
    EXPECT_EQ(a.people[i].loop, b.people[i].loop);
    EXPECT_SAME_DOUBLE(a.people[i].radius_m, b.people[i].radius_m);
  }
  EXPECT_EQ(a.lrf.preset, b.lrf.preset);
  EXPECT_SAME_DOUBLE(a.lrf.noise_stddev_m, b.lrf.noise_stddev_m);
  EXPECT_SAME_DOUBLE(a.time_limit_s, b.time_limit_s);
  EXPECT_EQ(a.seed, b.seed);
}

std::vector<ScenarioIssue> issues_of_file(const fs::path& file) {
  try {
    load_scenario(file);
  } catch (const ScenarioError& e) {
    return e.issues();
  }
  return {};
}

std::vector<ScenarioIssue> issues_of_text(const std::string& text) {
  try {
    parse_scenario(text, "inline.json");
  } catch (const ScenarioError& e) {
    return e.issues();
  }
  return {};
}

std::string all_text(const std::vector<ScenarioIssue>& issues) {
  std::string out;
  for (const ScenarioIssue& issue : issues) out += issue.str() + "\n";
  return out;
}

// ---- shipped scenarios -------------------------------------------------------------------

TEST(ShippedScenarios, EveryOneLoadsAndPassesTheChecks) {
  for (const std::string& name : kShipped) {
    SCOPED_TRACE(name);
    const std::vector<ScenarioIssue> issues = issues_of_file(shipped(name));
    EXPECT_TRUE(issues.empty()) << all_text(issues);
    const Scenario s = load_scenario(shipped(name));
    EXPECT_TRUE(check_scenario(s, name).empty());
    EXPECT_NE(s.description.find(name.rfind("train", 0) == 0 ? "Fig. 4" : "Fig. 6"), std::string::npos);
  }
}

// Sized so that a good run takes about the paper's times (16.7 s, 8.6 s, 15.6 s): the robot
// waits for its partner, who walks at a random 0-0.75 m/s, so the start-goal distances are
// those of a partner's pace (measured with mid-level parameters, seeds 1-10), not of 1 m/s.
TEST(ShippedScenarios, StartGoalDistancesAndLimitsMatchThePaperTimes) {
  struct Expected {
    std::string family;
    double min_distance_m, max_distance_m, time_limit_s;
  };
  const std::vector<Expected> families = {
      {"indoor", 5.0, 6.0, 60.0}, {"outdoor", 4.0, 4.5, 40.0}, {"narrow", 4.5, 5.5, 60.0}};
  for (const std::string& name : kShipped) {
    SCOPED_TRACE(name);
    const Scenario s = load_scenario(shipped(name));
    const std::string family = name.substr(name.find('_') + 1);
    for (const Expected& e : families) {
      if (e.family != family) continue;
      const double d = (s.goal.position - s.robot_start.position).norm();
      EXPECT_GE(d, e.min_distance_m);
      EXPECT_LE(d, e.max_distance_m);
      EXPECT_EQ(s.time_limit_s, e.time_limit_s);
    }
    // The partner starts 1.5-2 m straight behind the robot.
    const Vec2 back = -unit_from_angle(s.robot_start.heading_rad);
    const Vec2 offset = s.partner.start - s.robot_start.position;
    EXPECT_GE(offset.dot(back), 1.5);
    EXPECT_LE(offset.norm(), 2.0);
    EXPECT_NEAR(offset.dot(back), offset.norm(), 1e-9);
    EXPECT_EQ(s.partner.max_speed_mps, 0.75);
    EXPECT_EQ(s.lrf.preset, LrfPreset::urg_04lx);
    for (const PersonSpec& p : s.people) {
      EXPECT_EQ(p.radius_m, 0.25);
      EXPECT_GE(p.speed_mps, 0.8);
      EXPECT_LE(p.speed_mps, 1.3);
    }
  }
}

int count_kind(const Scenario& s, PersonKind kind) {
  int n = 0;
  for (const PersonSpec& p : s.people) n += p.kind == kind ? 1 : 0;
  return n;
}

// Fig. 4 (a)-(c) and Fig. 6 (a)-(c): who is in each scenario.
TEST(ShippedScenarios, PeopleAreThoseOfThePapersFigures) {
  struct Cast {
    std::string name;
    int static_people, route_people, free_people;
    bool has_walls;
  };
  const std::vector<Cast> casts = {{"train_indoor", 0, 0, 0, true},   {"train_outdoor", 1, 1, 0, false},
                                   {"train_narrow", 0, 0, 2, true},   {"test_indoor", 0, 0, 2, true},
                                   {"test_outdoor", 0, 0, 10, false}, {"test_narrow", 0, 1, 1, true}};
  for (const Cast& c : casts) {
    SCOPED_TRACE(c.name);
    const Scenario s = load_scenario(shipped(c.name));
    EXPECT_EQ(count_kind(s, PersonKind::static_person), c.static_people);
    EXPECT_EQ(count_kind(s, PersonKind::route), c.route_people);
    EXPECT_EQ(count_kind(s, PersonKind::free), c.free_people);
    bool walls = false;
    for (const Obstacle& o : s.obstacles) walls = walls || std::holds_alternative<WallObstacle>(o);
    EXPECT_EQ(walls, c.has_walls);
  }
}

// Indoor: obstacles stand on the straight line to the goal, so the robot must go round them;
// narrow: the straight line cuts the corridor's corner; outdoor: the line is free of static
// obstacles (people are what is in the way there).
TEST(ShippedScenarios, TheStraightLineToTheGoalIsBlockedIndoorsAndFreeOutdoors) {
  for (const std::string& name : kShipped) {
    SCOPED_TRACE(name);
    const Scenario s = load_scenario(shipped(name));
    int samples_inside = 0;
    for (int k = 0; k <= 1000; ++k) {
      const Vec2 p = s.robot_start.position + (k / 1000.0) * (s.goal.position - s.robot_start.position);
      for (const Obstacle& o : s.obstacles) samples_inside += point_inside_obstacle(o, p) ? 1 : 0;
    }
    if (name.find("outdoor") != std::string::npos)
      EXPECT_EQ(samples_inside, 0);
    else
      EXPECT_GT(samples_inside, 50);  // more than 5 % of the line
  }
}

TEST(ShippedScenarios, LoadSaveLoadIsBitExact) {
  TempDir dir;
  for (const std::string& name : kShipped) {
    SCOPED_TRACE(name);
    const Scenario first = load_scenario(shipped(name));
    const fs::path once = dir.path() / (name + ".1.json"), twice = dir.path() / (name + ".2.json");
    save_scenario(first, once);
    const Scenario second = load_scenario(once);
    expect_same(first, second);
    save_scenario(second, twice);
    EXPECT_EQ(read_file(once), read_file(twice));
  }
}

// ---- round trips of values no person would type --------------------------------------------

Scenario small_room() {
  Scenario s;
  s.name = "room";
  s.description = "unit test";
  s.bounds = {{0.0, 0.0}, {10.0, 8.0}};
  s.obstacles.push_back(WallObstacle{{{0.0, 0.0}, {10.0, 0.0}, {10.0, 8.0}}, false});
  s.obstacles.push_back(BoxObstacle{{5.0, 4.0}, {0.5, 0.25}, 0.7853981633974483});
  s.obstacles.push_back(PolygonObstacle{{{6.0, 6.0}, {7.0, 6.0}, {6.5, 7.0}}});
  s.obstacles.push_back(CircleObstacle{{7.0, 2.6}, 0.4});
  s.robot_start = {{2.0, 4.0}, 0.0};
  s.goal = {{8.5, 4.0}, 0.5};
  s.partner = {{0.8, 4.0}, 0.25, 0.75};
  s.people.push_back(PersonSpec{"Rita", PersonKind::route, {3.0, 1.5}, {{8.0, 1.5}, {8.0, 6.5}}, 1.1, true, 0.25});
  s.lrf = {LrfPreset::utm_30lx, 0.01};
  s.time_limit_s = 30.0;
  s.seed = std::numeric_limits<std::uint64_t>::max();
  return s;
}

TEST(RoundTrip, AnglesAndAwkwardNumbersSurviveExactly) {
  TempDir dir;
  const std::vector<double> headings = {
      0.0, -0.0, 0.1, 1.0 / 3.0, kPi / 2.0, -kPi, 2.9999999999999996, std::nextafter(1.0, 2.0), 1e-300, 12.3456};
  for (const double heading : headings) {
    SCOPED_TRACE(heading);
    Scenario s = small_room();
    s.robot_start.heading_rad = heading;
    std::get<BoxObstacle>(s.obstacles[1]).angle_rad = heading / 7.0;
    s.goal.radius_m = 0.1 + 0.2;  // 0.30000000000000004
    s.people[0].speed_mps = 1.0 / 3.0;
    ASSERT_TRUE(check_scenario(s, "room").empty()) << all_text(check_scenario(s, "room"));
    const fs::path file = dir.path() / "room.json";
    save_scenario(s, file);
    expect_same(s, load_scenario(file));
  }
}

TEST(RoundTrip, DegreesAreWrittenWhenTheyAreExactAndRadiansOtherwise) {
  Scenario s = small_room();
  s.robot_start.heading_rad = 90.0 * (kPi / 180.0);
  nlohmann::json j = scenario_to_json(s);
  EXPECT_EQ(j["robot"]["heading_deg"].get<double>(), 90.0);
  EXPECT_FALSE(j["robot"].contains("heading_rad"));
  // 45 deg written as a box angle in radians reads back as exactly 45 deg.
  EXPECT_EQ(j["obstacles"][1]["angle_deg"].get<double>(), 45.0);

  // Over many headings both spellings occur, and each reads back as the same bits: degrees
  // through deg * (pi / 180) as the reader computes them, radians as they are.
  int written_in_degrees = 0, written_in_radians = 0;
  for (int k = 1; k <= 200; ++k) {
    s.robot_start.heading_rad = std::nextafter(0.0314159 * k, 10.0);
    const nlohmann::json robot = scenario_to_json(s)["robot"];
    ASSERT_NE(robot.contains("heading_deg"), robot.contains("heading_rad")) << robot.dump();
    const double back = robot.contains("heading_deg") ? robot["heading_deg"].get<double>() * (kPi / 180.0)
                                                      : robot["heading_rad"].get<double>();
    EXPECT_EQ(bits(back), bits(s.robot_start.heading_rad)) << robot.dump();
    (robot.contains("heading_deg") ? written_in_degrees : written_in_radians) += 1;
  }
  EXPECT_GT(written_in_degrees, 0);
  EXPECT_GT(written_in_radians, 0);
  EXPECT_EQ(j["format"], "sfgm-scenario");
  EXPECT_EQ(j["version"], 1);
  EXPECT_EQ(j["seed"].get<std::uint64_t>(), std::numeric_limits<std::uint64_t>::max());
}

TEST(RoundTrip, SavedTextLeadsWithFormatAndVersionAndKeepsPointsOnOneLine) {
  TempDir dir;
  save_scenario(small_room(), dir.path() / "room.json");
  const std::string text = read_file(dir.path() / "room.json");
  EXPECT_EQ(text.rfind("{\n  \"format\": \"sfgm-scenario\",\n  \"version\": 1,\n  \"name\": \"room\",", 0), 0u) << text;
  EXPECT_NE(text.find("\"points\": [[0.0, 0.0], [10.0, 0.0], [10.0, 8.0]]"), std::string::npos) << text;
  EXPECT_EQ(text.back(), '\n');
}

// ---- bad files -------------------------------------------------------------------------------

std::string position_text(const ScenarioIssue& issue) {
  return "line " + std::to_string(issue.line) + ", column " + std::to_string(issue.column);
}

struct BadFile {
  const char* file;
  const char* location;  // exact
  const char* message;   // a fragment of the message
};

const BadFile kBadFiles[] = {
    {"syntax_missing_comma.json", "line 4, column 8", "syntax error while parsing object"},
    {"syntax_trailing_comma.json", "line 82, column 1", "unexpected '}'; expected string literal"},
    {"empty_file.json", "line 1, column 1", "unexpected end of input"},
    {"not_an_object.json", "", "expected the scenario object"},
    {"wrong_format.json", "/format", "not a scenario file: expected \"sfgm-scenario\", got string \"sfgm-scenery\""},
    {"wrong_version.json", "/version", "unsupported version 4"},
    {"unknown_key.json", "/goal/colour", "unknown key \"colour\" (allowed here: position, radius_m)"},
    {"wrong_type.json", "/people/0/speed_mps", "expected a number, got string \"fast\""},
    {"missing_field.json", "/partner/max_speed_mps", "missing required key \"max_speed_mps\""},
    {"infinite_number.json", "/time_limit_s", "not finite (1e999 at line 80, column 19 overflows a double)"},
    {"null_number.json", "/goal/radius_m", "expected a number, got null"},
    {"nan_string.json", "/lrf/noise_stddev_m", "expected a number, got string \"NaN\""},
    {"negative_radius.json", "/people/0/radius_m", "must be >= 0.05, got -0.25"},
    {"person_radius_too_small.json", "/people/0/radius_m", "must be >= 0.05, got 1e-30"},
    {"wall_edge_at_slop_in_float.json", "/obstacles/6/points/1",
     "point 1 [0.505, 1.4] is not farther than 0.005 m (Box2D's linear slop, in single precision) from point 0"},
    {"heading_beyond_ten_turns.json", "/robot/heading_deg",
     "must be within +-3600.0 degrees (ten turns), got 1.7e+308"},
    {"box_angle_beyond_ten_turns.json", "/obstacles/4/angle_deg",
     "must be within +-3600.0 degrees (ten turns), got 1e+300"},
    {"bounds_beyond_float_precision.json", "/bounds",
     "reach [10000000.0, 10000000.0]; every coordinate must be within +-4096.0 m"},
    {"region_outside_bounds.json", "/people/2/region",
     "the region [1.0, 5.0] - [14.0, 7.5] reaches outside the bounds [0.0, 0.0] - [10.0, 8.0]"},
    {"robot_inside_closed_wall.json", "/goal/position",
     "the goal [8.5, 4.0] is outside closed wall /obstacles/6 and the robot starts inside it"},
    {"zero_time_limit.json", "/time_limit_s", "must be > 0.0, got 0.0"},
    {"partner_too_fast.json", "/partner/max_speed_mps", "must be <= 2.0, got 5.0"},
    {"robot_inside_obstacle.json", "/robot/start", "[5.1, 3.9] is inside obstacle /obstacles/4 (box)"},
    {"robot_too_close_to_wall.json", "/robot/start", "closer than its radius 0.297 m to the bounds"},
    {"partner_inside_obstacle.json", "/partner/start", "is inside obstacle /obstacles/5 (circle)"},
    {"person_inside_obstacle.json", "/people/0/start",
     "person \"Sam\" start [5.2, 4.2] is inside obstacle /obstacles/4"},
    {"goal_outside_bounds.json", "/goal/position", "goal [12.0, 4.0] is outside the bounds [0.0, 0.0] - [10.0, 8.0]"},
    {"goal_inside_obstacle.json", "/goal/position", "is inside obstacle /obstacles/5 (circle)"},
    {"polygon_two_vertices.json", "/obstacles/6/vertices", "a polygon needs at least 3 vertices, got 2"},
    {"wall_one_point.json", "/obstacles/0/points", "a wall needs at least 2 points, got 1"},
    {"unknown_obstacle_type.json", "/obstacles/5/type", "unknown type \"triangle\""},
    {"unknown_person_kind.json", "/people/1/kind",
     "unknown kind \"wandering\" (expected one of \"static\", \"route\", \"free\")"},
    {"waypoint_outside_bounds.json", "/people/1/waypoints/1", "waypoint 1 [11.0, 1.5] is outside the bounds"},
    {"route_crosses_obstacle.json", "/people/1/waypoints/0",
     "passes closer than the person's radius to obstacle /obstacles/4"},
    {"route_without_waypoints.json", "/people/1/waypoints", "a route person needs at least one waypoint"},
    {"duplicate_person_name.json", "/people/1/name", "name \"Sam\" is already used by /people/0"},
    {"duplicate_key.json", "/seed", "duplicate key \"seed\""},
    {"negative_seed.json", "/seed", "expected a non-negative integer, got number -3"},
    {"fractional_seed.json", "/seed", "expected an integer without a decimal point"},
    {"heading_twice.json", "/robot/heading_rad", "give only one of \"heading_deg\" and \"heading_rad\""},
    {"bounds_inverted.json", "/bounds", "must be below max"},
    {"point_three_numbers.json", "/goal/position",
     "expected a point [x, y] (an array of 2 numbers), got an array of 3"},
    {"unknown_lrf_preset.json", "/lrf/preset", "unknown preset \"URG-04\""},
};

TEST(BadFiles, EachGivesItsOwnErrorWithFileLocationAndMessage) {
  for (const BadFile& bad : kBadFiles) {
    SCOPED_TRACE(bad.file);
    const fs::path file = kBadDir / bad.file;
    ASSERT_TRUE(fs::exists(file));
    const std::vector<ScenarioIssue> issues = issues_of_file(file);
    ASSERT_EQ(issues.size(), 1u) << all_text(issues);
    EXPECT_EQ(issues[0].file, file.string());
    // Every problem in a file has its line and column, and its JSON pointer where it has one.
    EXPECT_GT(issues[0].line, 0u) << issues[0].str();
    const std::string expected = bad.location;
    EXPECT_EQ(expected.rfind("line ", 0) == 0 ? position_text(issues[0]) : issues[0].pointer, expected)
        << issues[0].str();
    EXPECT_NE(issues[0].message.find(bad.message), std::string::npos) << issues[0].str();
  }
}

TEST(BadFiles, EveryFileInTheFolderIsCoveredAndRejected) {
  std::size_t files = 0;
  for (const auto& entry : fs::directory_iterator(kBadDir)) {
    SCOPED_TRACE(entry.path().string());
    ++files;
    EXPECT_FALSE(issues_of_file(entry.path()).empty());
    bool listed = entry.path().filename() == "many_problems.json";
    for (const BadFile& bad : kBadFiles) listed = listed || entry.path().filename() == bad.file;
    EXPECT_TRUE(listed) << "add it to kBadFiles";
  }
  EXPECT_EQ(files, std::size(kBadFiles) + 1);
}

TEST(BadFiles, AllProblemsOfAFileAreReportedNotJustTheFirst) {
  const std::vector<ScenarioIssue> issues = issues_of_file(kBadDir / "many_problems.json");
  ASSERT_EQ(issues.size(), 5u) << all_text(issues);
  EXPECT_EQ(issues[0].pointer, "/description");
  EXPECT_EQ(issues[1].pointer, "/lrf/range_m");
  EXPECT_EQ(issues[2].pointer, "/people/0/speed_mps");
  EXPECT_EQ(issues[3].pointer, "/robot/start");
  EXPECT_EQ(issues[4].pointer, "/goal/position");
  EXPECT_NE(issues[4].message.find("outside the bounds"), std::string::npos);
}

TEST(BadFiles, MissingFileAndDirectoryAreClearErrors) {
  const std::vector<ScenarioIssue> missing = issues_of_file(kBadDir / "no_such_scenario.json");
  ASSERT_EQ(missing.size(), 1u);
  EXPECT_EQ(missing[0].str(), (kBadDir / "no_such_scenario.json").string() + ": no such file");
  const std::vector<ScenarioIssue> directory = issues_of_file(kBadDir);
  ASSERT_EQ(directory.size(), 1u);
  EXPECT_NE(directory[0].message.find("is a directory"), std::string::npos);
}

TEST(BadFiles, ErrorTextNamesFileLocationAndMessage) {
  try {
    load_scenario(kBadDir / "wrong_type.json");
    FAIL() << "no error";
  } catch (const ScenarioError& e) {
    EXPECT_EQ(std::string(e.what()),
              (kBadDir / "wrong_type.json").string() +
                  ": line 62, column 20: /people/0/speed_mps: expected a number, got string \"fast\"");
  }
}

// ---- syntax positions ------------------------------------------------------------------------

TEST(SyntaxErrors, ColumnsCountCharactersNotBytes) {
  // 'ë' is two bytes; the stray x is the 11th character of the line.
  const std::vector<ScenarioIssue> issues = issues_of_text("{\"n\": \"\xc3\xab\" x}");
  ASSERT_EQ(issues.size(), 1u);
  EXPECT_EQ(position_text(issues[0]), "line 1, column 11");
  EXPECT_EQ(issues[0].file, "inline.json");
}

TEST(SyntaxErrors, AnOverflowingNumberDoesNotHideOrShiftALaterSyntaxError) {
  const std::vector<ScenarioIssue> issues = issues_of_text("{\"a\": 1e999,\n  ,}");
  ASSERT_EQ(issues.size(), 1u) << all_text(issues);
  EXPECT_EQ(position_text(issues[0]), "line 2, column 3");
}

TEST(SyntaxErrors, OverflowInsideAnArrayIsLocatedByPointerAndLine) {
  std::string text = read_file(shipped("train_indoor"));
  const std::string from = "\"start\": [2.5, 4.5]";  // train_indoor's robot
  const std::size_t at = text.find(from);
  ASSERT_NE(at, std::string::npos);
  text.replace(at, from.size(), "\"start\": [2.5, -2e400]");
  const std::vector<ScenarioIssue> issues = issues_of_text(text);
  ASSERT_EQ(issues.size(), 1u) << all_text(issues);
  EXPECT_EQ(issues[0].pointer, "/robot/start/1");
  EXPECT_NE(issues[0].message.find("-2e400 at line"), std::string::npos) << issues[0].message;
}

// ---- check_scenario on in-memory scenarios (what the editor calls) --------------------------

TEST(CheckScenario, ReportsNonFiniteAndOutOfRangeValuesFromTheEditor) {
  Scenario s = small_room();
  ASSERT_TRUE(check_scenario(s, "room").empty());
  s.people[0].radius_m = std::numeric_limits<double>::quiet_NaN();
  s.robot_start.heading_rad = std::numeric_limits<double>::infinity();
  s.lrf.noise_stddev_m = -0.1;
  const std::vector<ScenarioIssue> issues = check_scenario(s, "room");
  ASSERT_EQ(issues.size(), 3u) << all_text(issues);
  EXPECT_EQ(issues[0].str(), "room: /robot/heading_rad: number is not finite");
  EXPECT_EQ(issues[1].str(), "room: /people/0/radius_m: number is not finite");
  EXPECT_EQ(issues[2].str(), "room: /lrf/noise_stddev_m: must be >= 0.0, got -0.1");
}

TEST(CheckScenario, SelfCrossingPolygonAndOverlappingStartsAreFound) {
  Scenario s = small_room();
  s.obstacles.push_back(PolygonObstacle{{{1.0, 6.0}, {2.0, 7.0}, {2.0, 6.0}, {1.0, 7.0}}});  // a bow tie
  s.partner.start = {2.3, 4.0};  // 0.3 m from the robot's centre
  const std::vector<ScenarioIssue> issues = check_scenario(s, "room");
  ASSERT_EQ(issues.size(), 2u) << all_text(issues);
  EXPECT_EQ(issues[0].pointer, "/obstacles/4/vertices");
  EXPECT_NE(issues[0].message.find("edges 0-1 and 2-3 cross"), std::string::npos) << issues[0].message;
  EXPECT_EQ(issues[1].str(), "room: /partner/start: partner start overlaps the robot");
}

TEST(CheckScenario, ALoopingRouteIsCheckedOnItsWayBackToo) {
  Scenario s = small_room();
  // (3, 1.5) -> (5, 1.2) -> (3, 4) -> (5, 6.8) goes round the box at (5, 4); only the leg
  // that closes the loop, (5, 6.8) -> (5, 1.2), runs through it.
  s.people[0].start = {3.0, 1.5};
  s.people[0].waypoints = {{5.0, 1.2}, {3.0, 4.0}, {5.0, 6.8}};
  s.people[0].loop = false;
  std::vector<ScenarioIssue> issues = check_scenario(s, "room");
  EXPECT_TRUE(issues.empty()) << all_text(issues);
  s.people[0].loop = true;
  issues = check_scenario(s, "room");
  ASSERT_EQ(issues.size(), 1u) << all_text(issues);
  EXPECT_EQ(issues[0].pointer, "/people/0/loop");
  EXPECT_NE(issues[0].message.find("[5.0, 6.8] -> [5.0, 1.2] passes closer than the person's radius to obstacle "
                                   "/obstacles/1 (box)"),
            std::string::npos)
      << issues[0].message;
}

// ---- atomic saves ------------------------------------------------------------------------------

void write_text(const fs::path& file, const std::string& text) {
  std::ofstream out(file, std::ios::binary);
  out << text;
}

TEST(AtomicSave, ASuccessfulSaveReplacesTheFileAndLeavesNoTemporary) {
  TempDir dir;
  const fs::path file = dir.path() / "room.json";
  write_text(file, "old contents");
  save_scenario(small_room(), file);
  expect_same(small_room(), load_scenario(file));
  std::size_t entries = 0;
  for (const auto& entry : fs::directory_iterator(dir.path())) entries += entry.path() == file ? 1 : 100;
  EXPECT_EQ(entries, 1u);
}

TEST(AtomicSave, WhenTheTemporaryCannotBeCreatedTheOldFileIsKept) {
  TempDir dir;
  const fs::path file = dir.path() / "room.json";
  write_text(file, "old contents");
  // write_file_atomically creates <file>.tmp.<pid>.<n> with O_EXCL, n counting this process's saves;
  // entries already at those names (as an attacker might place them) must block it, not be written through.
  const std::string prefix = file.string() + ".tmp." + std::to_string(static_cast<long>(::getpid())) + ".";
  for (int n = 0; n < 2000; ++n) fs::create_directory(prefix + std::to_string(n));
  EXPECT_THROW(save_scenario(small_room(), file), std::runtime_error);
  EXPECT_EQ(read_file(file), "old contents");
}

TEST(AtomicSave, WhenTheDirectoryIsUnwritableTheOldFileIsKept) {
  TempDir dir;
  const fs::path file = dir.path() / "room.json";
  write_text(file, "old contents");
  fs::permissions(dir.path(), fs::perms::owner_read | fs::perms::owner_exec);
  if (::access(dir.path().c_str(), W_OK) == 0) GTEST_SKIP() << "running as root: permissions are not enforced";
  EXPECT_THROW(save_scenario(small_room(), file), std::runtime_error);
  EXPECT_EQ(read_file(file), "old contents");
}

TEST(AtomicSave, SavingIntoAMissingDirectoryFailsLoudly) {
  TempDir dir;
  EXPECT_THROW(save_scenario(small_room(), dir.path() / "missing" / "room.json"), std::runtime_error);
  EXPECT_FALSE(fs::exists(dir.path() / "missing"));
}

// ---- sfgm validate -------------------------------------------------------------------------------

struct CommandResult {
  int exit_code = -1;
  std::string output;
};

CommandResult run(const std::string& command) {
  CommandResult result;
  FILE* pipe = ::popen((command + " 2>&1").c_str(), "r");
  if (pipe == nullptr) return result;
  std::array<char, 4096> buffer{};
  std::size_t n = 0;
  while ((n = std::fread(buffer.data(), 1, buffer.size(), pipe)) > 0) result.output.append(buffer.data(), n);
  const int status = ::pclose(pipe);
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}

const std::string kSfgm = std::string(SFGM_BIN_DIR) + "/sfgm";

TEST(ValidateCommand, AcceptsEveryShippedScenario) {
  ASSERT_TRUE(fs::exists(kSfgm)) << kSfgm << " is not built";
  std::string command = kSfgm + " validate";
  for (const std::string& name : kShipped) command += " '" + shipped(name).string() + "'";
  const CommandResult r = run(command);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  for (const std::string& name : kShipped)
    EXPECT_NE(r.output.find(shipped(name).string() + ": OK\n"), std::string::npos) << r.output;
}

TEST(ValidateCommand, FailsWithFileLocationAndMessageForABadFile) {
  ASSERT_TRUE(fs::exists(kSfgm)) << kSfgm << " is not built";
  const fs::path bad = kBadDir / "goal_outside_bounds.json";
  const CommandResult r = run(kSfgm + " validate '" + shipped("test_indoor").string() + "' '" + bad.string() + "'");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find(shipped("test_indoor").string() + ": OK\n"), std::string::npos) << r.output;
  EXPECT_NE(
      r.output.find(bad.string() + ": line 48, column 17: /goal/position: goal [12.0, 4.0] is outside the bounds"),
      std::string::npos)
      << r.output;
}

TEST(ValidateCommand, AMissingFileIsAnError) {
  ASSERT_TRUE(fs::exists(kSfgm)) << kSfgm << " is not built";
  const CommandResult r = run(kSfgm + " validate /nonexistent/scenario.json");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_EQ(r.output, "/nonexistent/scenario.json: no such file\n");
}

}  // namespace
}  // namespace sfgm
