// Inputs built to break the readers: each one was a crash or a silent acceptance once, and
// must now be refused with a located message (or read correctly).
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>

#include "core/base/fnv1a.hpp"
#include "core/base/source_dir.hpp"
#include "core/io/atomic_file.hpp"
#include "core/io/parameters_io.hpp"
#include "core/io/policy_io.hpp"
#include "core/io/scenario_io.hpp"
#include "core/io/trajectory_io.hpp"

namespace sfgm {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

std::string shipped_text(const std::string& name) { return read_file(source_dir() / "scenarios" / (name + ".json")); }

// Every issue text of refusing `text` as a scenario ("accepted" when it reads).
std::string scenario_refusal(const std::string& text) {
  try {
    parse_scenario(text, "s.json");
  } catch (const FileError& e) {
    return e.what();
  }
  return "accepted";
}

json shipped_json(const std::string& name) { return json::parse(shipped_text(name)); }

// ---- names and numbers as written ------------------------------------------------------

TEST(HostileScenario, LineSeparatorsInNamesAreRefusedAndWindowsLineBreaksInADescriptionAccepted) {
  json s = shipped_json("test_indoor");
  s["description"] = "first line\r\nsecond line\r\n";
  EXPECT_EQ(scenario_refusal(s.dump()), "accepted");
  s["description"] = "a lone \r is no line break";
  EXPECT_NE(scenario_refusal(s.dump()), "accepted");
  for (const char* separator : {"\xE2\x80\xA8", "\xE2\x80\xA9"}) {
    json named = shipped_json("test_indoor");
    named["name"] = std::string("two") + separator + "lines";
    std::string why = scenario_refusal(named.dump());
    EXPECT_NE(why.find("/name: holds a Unicode line or paragraph separator (U+2028, U+2029)"), std::string::npos)
        << why;
    named = shipped_json("test_indoor");
    named["people"][0]["name"] = std::string("Anna") + separator;
    why = scenario_refusal(named.dump());
    EXPECT_NE(why.find("/people/0/name: holds a Unicode line or paragraph separator"), std::string::npos) << why;
  }
}

TEST(HostileScenario, ANegativeZeroIsShownAsWritten) {
  std::string text = shipped_text("test_indoor");
  const std::size_t at = text.find("\"seed\": ");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, text.find_first_of(",\n}", at) - at, "\"seed\": -0");
  const std::string why = scenario_refusal(text);
  EXPECT_NE(why.find("/seed: "), std::string::npos) << why;
  EXPECT_NE(why.find("got number -0 (a negative zero)"), std::string::npos) << why;
}

// ---- planning work -----------------------------------------------------------------------

// Zigzag polygons across a 1,000 m world: their edges would keep the planner's rasterisation
// busy for minutes, so past kMaxPlannerWork the file is refused at the obstacle that crossed it.
TEST(HostileScenario, ObstaclesBeyondThePlannersWorkAreRefusedAtTheObstacle) {
  json s = shipped_json("test_indoor");
  s["bounds"] = {{"min", {0.0, 0.0}}, {"max", {1000.0, 1000.0}}};
  json obstacles = json::array();
  for (int k = 0; k < 100; ++k) {
    json v = json::array();
    const double x0 = 200.0 + 0.5 * k;
    for (int t = 0; t < 998; ++t) {
      const double x = x0 + 0.0001 * t;  // teeth 0.1 mm apart: one long zigzag
      v.push_back({x, t % 2 == 0 ? 100.0 : 990.0});
    }
    v.push_back({x0 + 0.2, 990.0});
    v.push_back({x0 + 0.2, 100.0});
    obstacles.push_back({{"type", "wall"}, {"points", v}, {"closed", false}});
  }
  s["obstacles"] = obstacles;
  const std::string why = scenario_refusal(s.dump());
  EXPECT_NE(why.find("edges too long in all for the global path planner: over 500000000 steps of its 0.5 m grid"),
            std::string::npos)
      << why.substr(0, 2000);
}

// ---- nesting, NUL, DEL, control characters ----------------------------------------------

TEST(HostileScenario, DeepNestingIsRefusedWithItsPositionNotAStackOverflow) {
  std::string text = shipped_text("test_indoor");
  const std::size_t at = text.find("\"version\": 1");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, 12, "\"version\": " + std::string(100000, '[') + std::string(100000, ']'));
  const std::string why = scenario_refusal(text);
  EXPECT_NE(why.find("nested deeper than 16 arrays and objects"), std::string::npos) << why;
  EXPECT_NE(why.find("s.json: line "), std::string::npos) << why;
}

TEST(HostileScenario, ContentAfterANulByteIsRefused) {
  const std::string text = shipped_text("test_indoor") + std::string(1, '\0') + "garbage";
  EXPECT_NE(scenario_refusal(text).find("NUL byte"), std::string::npos);
}

// Once read as "expected a string, got number null" (DEL is nlohmann's overflow marker).
TEST(HostileScenario, ANameOfDelCharactersIsRefusedAsTheStringItIs) {
  json j = shipped_json("test_indoor");
  j["name"] = "\x7f\x7f\x7f";
  EXPECT_NE(scenario_refusal(j.dump()).find("/name: holds characters that cannot be shown as they are"
                                            " (control characters, bytes that are not UTF-8 or text-direction "
                                            "overrides): \"\\x7f\\x7f\\x7f\""),
            std::string::npos);
}

TEST(HostileScenario, ANameThatCannotBeShownAsItIsIsRefusedAndShownEscaped) {
  for (const std::string& name : {std::string("a\a"
                                              "b"),
                                  std::string("x\x1b[2Jy"), std::string("evil\u202etxt.json")}) {
    json j = shipped_json("test_indoor");
    j["name"] = name;
    const std::string why = scenario_refusal(j.dump());
    EXPECT_NE(why.find("/name: holds characters that cannot be shown as they are"), std::string::npos) << why;
    EXPECT_EQ(why.find(name), std::string::npos) << why;  // shown escaped
  }
  json j = shipped_json("test_indoor");
  j["people"][0]["name"] = "\x7f";
  EXPECT_NE(scenario_refusal(j.dump()).find("/people/0/name: holds characters"), std::string::npos);
  j = shipped_json("test_indoor");
  j["description"] = "two lines:\n\tthe second indented, \u00e9 and \u4e2d kept";
  EXPECT_EQ(scenario_refusal(j.dump()), "accepted");
}

TEST(EscapeControl, ShowsBytesThatAreNotUtf8AndDirectionOverridesEscapedAndKeepsTheRest) {
  EXPECT_EQ(escape_control("seed\xff\xfe"), "seed\\xff\\xfe");
  EXPECT_EQ(escape_control("\xc0\xaf"), "\\xc0\\xaf");           // overlong '/'
  EXPECT_EQ(escape_control("\xed\xa0\x80"), "\\xed\\xa0\\x80");  // a surrogate
  EXPECT_EQ(escape_control("a\u202eb\u2066c"), "a\\u202eb\\u2066c");
  EXPECT_EQ(escape_control("\u0085"), "\\u0085");  // C1 next line
  EXPECT_EQ(escape_control("caf\u00e9 \u4e2d \U0001f600"), "caf\u00e9 \u4e2d \U0001f600");
  EXPECT_EQ(escape_control("tab\there"), "tab\\there");
}

TEST(HostileScenario, ControlCharactersInKeysAreEscapedInMessages) {
  std::string text = shipped_text("test_indoor");
  text.insert(text.find('{') + 1, "\"x\\nFILE: OK\": 1,");
  const std::string why = scenario_refusal(text);
  EXPECT_NE(why.find("unknown key \"x\\nFILE: OK\""), std::string::npos) << why;
  EXPECT_EQ(why.find('\n'), std::string::npos) << why;  // one issue: one line, nothing forged
}

TEST(HostileScenario, AnOverflowAfterAValidNumberIsLocated) {
  json j = shipped_json("test_indoor");
  std::string text = j.dump(1);
  const std::size_t at = text.find("\"time_limit_s\": ");
  ASSERT_NE(at, std::string::npos);
  const std::size_t value = at + 16;
  text.replace(value, text.find_first_of(",\n}", value) - value, "1e999");
  const std::string why = scenario_refusal(text);
  EXPECT_NE(why.find("/time_limit_s: number is not finite (1e999 at line"), std::string::npos) << why;
}

// ---- limits and bounded work ---------------------------------------------------------------

TEST(HostileScenario, HugeBoundsAreRefusedBeforeAnyPlannerRuns) {
  for (const double side : {6554.0, 1e5, 1e300}) {
    json j = shipped_json("test_indoor");
    j["bounds"]["max"] = {side, side};
    const std::string why = scenario_refusal(j.dump());
    EXPECT_NE(why.find("/bounds: spans"), std::string::npos) << why;
    EXPECT_NE(why.find("more than the limit of 1000.0 m a side"), std::string::npos) << why;
  }
}

TEST(HostileScenario, AThousandOverlappingPeopleAreCheckedQuickly) {
  json j = shipped_json("test_indoor");
  const json person = {{"name", "p"},      {"kind", "static"}, {"start", {7.57, 6.2}}, {"waypoints", json::array()},
                       {"speed_mps", 1.0}, {"loop", false},    {"radius_m", 0.3}};
  j["people"] = json::array();
  for (int i = 0; i < 1000; ++i) {
    json p = person;
    p["name"] = "p" + std::to_string(i);
    j["people"].push_back(p);
  }
  const auto start = std::chrono::steady_clock::now();
  const std::string why = scenario_refusal(j.dump());
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_NE(why.find("overlaps /people/0"), std::string::npos) << why.substr(0, 600);
  EXPECT_LT(seconds, 3.0) << "was 6.6 s when each pair rescanned every recorded problem";
  j["people"].push_back(person);  // 1001: over the cap, refused once instead of checked pair by pair
  EXPECT_NE(scenario_refusal(j.dump()).find("/people: holds 1001 people, more than the limit of 1000"),
            std::string::npos);
}

TEST(HostileFiles, DevZeroIsRefusedAtTheSizeLimit) {
  try {
    load_scenario("/dev/zero");
    FAIL() << "read /dev/zero";
  } catch (const FileError& e) {
    EXPECT_NE(std::string(e.what()).find("/dev/zero: larger than the limit of 8 MiB"), std::string::npos) << e.what();
  }
}

// ---- parameter files ----------------------------------------------------------------------

std::string parameters_refusal(const std::string& text) {
  const fs::path file = fs::temp_directory_path() / ("sfgm-hostile-params-" + std::to_string(::getpid()) + ".json");
  write_file_atomically(file, text);
  std::string why = "accepted";
  try {
    load_parameters(file);
  } catch (const FileError& e) {
    why = e.what();
  }
  fs::remove(file);
  return why;
}

std::string mid_parameters_text() { return parameters_to_json(parameters_from_levels(mid_levels())).dump(); }

TEST(HostileParameters, OverflowAndDuplicateKeysAreRefusedWithFileAndKey) {
  std::string text = mid_parameters_text();
  text.replace(text.find("\"kd\":") + 5, text.find_first_of(",}", text.find("\"kd\":")) - text.find("\"kd\":") - 5,
               "1e999");
  std::string why = parameters_refusal(text);
  EXPECT_NE(why.find("sfgm-hostile-params"), std::string::npos) << why;
  EXPECT_NE(why.find("/kd: number is not finite (1e999"), std::string::npos) << why;
  why = parameters_refusal("{\"kd\": 1, " + mid_parameters_text().substr(1));
  EXPECT_NE(why.find("duplicate key \"kd\""), std::string::npos) << why;
}

// ---- policy headers -----------------------------------------------------------------------

// A policy file whose JSON header went through `edit`, with sizes and checksum made to fit,
// so only the header's content can refuse it.
std::string policy_with_header(const std::function<void(json&)>& edit) {
  TrainingConfig config;
  Policy p{config, 5, {{"room", 42}}, {}, std::nullopt, QLearner(config.q)};
  Action a;
  p.learner.update(27, a, -3.25, 600, false);
  const std::string bytes = serialize_policy(p);
  const std::size_t eol = bytes.find('\n');
  std::istringstream first(bytes.substr(0, eol));
  std::string magic, sum;
  long long version = 0, head_size = 0, payload_size = 0;
  first >> magic >> version >> head_size >> payload_size >> sum;
  json header = json::parse(bytes.substr(eol + 1, static_cast<std::size_t>(head_size)));
  edit(header);
  const std::string head = header.dump(1) + "\n";
  const std::string payload = bytes.substr(eol + 1 + static_cast<std::size_t>(head_size));
  std::uint64_t h = fnv1a64(head.data(), head.size());
  h = fnv1a64(payload.data(), payload.size(), h);
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h));
  return magic + " " + std::to_string(version) + " " + std::to_string(head.size()) + " " +
         std::to_string(payload.size()) + " " + hex + "\n" + head + payload;
}

json levels_as_json(double level) {
  json j = json::object();
  for (std::size_t i = 0; i < kParameterCount; ++i) j[std::string(parameter_name(parameter_at(i)))] = level;
  return j;
}

std::string policy_refusal(const std::string& bytes) {
  try {
    parse_policy(bytes, "p.policy");
  } catch (const FileError& e) {
    return e.what();
  }
  return "accepted";
}

TEST(HostilePolicy, AnUnchangedHeaderIsAccepted) {
  EXPECT_EQ(policy_refusal(policy_with_header([](json&) {})), "accepted");
}

TEST(HostilePolicy, AHugeVisitedStateCountCannotWrapTheSizeCheck) {
  const std::string why = policy_refusal(policy_with_header([](json& h) { h["visited_states"] = 1ULL << 62; }));
  EXPECT_NE(why.find("/visited_states: expected an integer in 0..43200"), std::string::npos) << why;
}

TEST(HostilePolicy, NonsenseConfigurationsAreRefusedNamingTheKey) {
  const std::vector<std::pair<std::function<void(json&)>, std::string>> cases = {
      {[](json& h) { h["config"]["trusted_updates"] = 1000; },
       "/config/trusted_updates: expected an integer in 0..255"},
      {[](json& h) { h["config"]["trusted_updates"] = -1; }, "/config/trusted_updates: expected an integer in 0..255"},
      {[](json& h) { h["config"]["learning_rate"] = -1; }, "/config/learning_rate: must lie in"},
      {[](json& h) { h["config"]["discount"] = 2; }, "/config/discount: must lie in [0.0, 1.0], got 2.0"},
      {[](json& h) { h["seed"] = "5abc"; }, "/seed: expected a decimal number as text"},
      {[](json& h) { h["config"]["epsilon_min"] = nullptr; }, "/config/epsilon_min: expected a number, got null"},
      {[](json& h) {
         h["tuned_baseline"] = {{"levels", levels_as_json(1.5)},
                                {"score", 1},
                                {"success_percent", 1},
                                {"candidates_scored", 1},
                                {"method", "m"}};
       },
       "/tuned_baseline/levels/k_kappa: expected an integer in 1..25, got number 1.5"},
  };
  for (const auto& [edit, expected] : cases) {
    const std::string why = policy_refusal(policy_with_header(edit));
    EXPECT_NE(why.find("p.policy: line "), std::string::npos) << why;
    EXPECT_NE(why.find(expected), std::string::npos) << why;
  }
}

// ---- recordings -------------------------------------------------------------------------

std::string recording_refusal(const std::function<void(json&)>& edit_frame) {
  const Scenario scenario = load_scenario(source_dir() / "scenarios" / "test_indoor.json");
  Trajectory t;
  t.scenario_name = scenario.name;
  t.frames.emplace_back();
  t.frames.back().levels = mid_levels();
  t.frames.back().people.resize(scenario.people.size());  // one per person of the scenario
  const std::string text = trajectory_to_jsonl(t, scenario);
  const std::size_t line2 = text.find('\n') + 1, line3 = text.find('\n', line2) + 1;
  json frame = json::parse(text.substr(line2, line3 - line2));
  edit_frame(frame);
  try {
    parse_trajectory(text.substr(0, line2) + frame.dump() + "\n" + text.substr(line3), "r.jsonl");
  } catch (const FileError& e) {
    return e.what();
  }
  return "accepted";
}

TEST(HostileRecording, StateIndexAndLevelsOutOfRangeAreRefusedWithLineAndPointer) {
  EXPECT_EQ(recording_refusal([](json&) {}), "accepted");
  std::string why = recording_refusal([](json& f) { f["state_index"] = 50000; });
  EXPECT_NE(why.find("r.jsonl: line 2, column "), std::string::npos) << why;
  EXPECT_NE(why.find("/state_index: expected an integer in 0..43199, got number 50000"), std::string::npos) << why;
  why = recording_refusal([](json& f) { f["levels"][3] = 26; });
  EXPECT_NE(why.find("/levels/3: expected an integer in 0..25, got number 26"), std::string::npos) << why;
  why = recording_refusal([](json& f) { f["levels"][0] = -5; });
  EXPECT_NE(why.find("/levels/0: expected an integer in 0..25, got number -5"), std::string::npos) << why;
  why = recording_refusal([](json& f) { f["levels"][0] = 0; });
  EXPECT_NE(why.find("/levels: levels are either all 0"), std::string::npos) << why;
}

TEST(HostileRecording, NonFinitePositionsAndCountsThatDoNotFitTheScenarioAreRefused) {
  std::string why = recording_refusal([](json& f) { f["people"][0]["position"] = json::array({"nan", 1.0}); });
  EXPECT_NE(why.find("r.jsonl: line 2, column "), std::string::npos) << why;
  EXPECT_NE(why.find("/people/0/position: must be finite"), std::string::npos) << why;
  why = recording_refusal([](json& f) { f["robot"]["heading_rad"] = "inf"; });
  EXPECT_NE(why.find("/robot/heading_rad: must be finite"), std::string::npos) << why;
  why = recording_refusal([](json& f) { f["partner"]["velocity"] = json::array({0.0, "-inf"}); });
  EXPECT_NE(why.find("/partner/velocity: must be finite"), std::string::npos) << why;
  why = recording_refusal([](json& f) { f["people"].push_back(f["people"][0]); });
  EXPECT_NE(why.find("r.jsonl: line 2"), std::string::npos) << why;
  EXPECT_NE(why.find("/people: holds 3 of the scenario's people, the header's scenario has 2"), std::string::npos)
      << why;
  why = recording_refusal([](json& f) {
    f["scan"]["ranges_m"] = json::array({1.0, 2.0, 3.0});
    f["scan"]["hit_kinds"] = "000";
  });
  EXPECT_NE(why.find("/scan/ranges_m: holds 3 ranges, the scenario's URG-04LX has 683 beams"), std::string::npos)
      << why;
}

// A huge file of NUL bytes is refused at its first block, without reading it all into memory.
TEST(HostileRecording, AFileOfNulBytesIsRefusedAtOnce) {
  const fs::path file = fs::temp_directory_path() / ("sfgm_nul_" + std::to_string(::getpid()) + ".jsonl");
  {
    std::ofstream out(file, std::ios::binary);
    out << "{\"format\"";
  }
  fs::resize_file(file, std::uintmax_t{1} << 30);  // sparse: 1 GiB of NUL bytes after the text
  std::string why = "accepted";
  try {
    read_trajectory(file);
  } catch (const FileError& e) {
    why = e.what();
  }
  fs::remove(file);
  EXPECT_NE(why.find("line 1, column 10: a NUL byte"), std::string::npos) << why;
}

TEST(HostileRecording, DeepNestingInARecordingIsRefused) {
  const std::string why = recording_refusal([](json& f) {
    json deep = 1;
    for (int i = 0; i < 100; ++i) deep = json::array({deep});
    f["robot_turn_rps"] = deep;
  });
  EXPECT_NE(why.find("r.jsonl: line 2, column "), std::string::npos) << why;
  EXPECT_NE(why.find("nested deeper than 16"), std::string::npos) << why;
}

}  // namespace
}  // namespace sfgm

namespace sfgm {
namespace {

TEST(AtomicSave, SavingThroughASymlinkKeepsTheLinkAndTheFilesMode) {
  const fs::path dir = fs::temp_directory_path() / ("sfgm-hostile-link-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path real = dir / "real.json", link = dir / "link.json";
  write_file_atomically(real, "old");
  fs::permissions(real, fs::perms::owner_read | fs::perms::owner_write);
  fs::create_symlink("real.json", link);
  write_file_atomically(link, "new");
  EXPECT_TRUE(fs::is_symlink(link));
  EXPECT_EQ(read_file(real), "new");
  EXPECT_EQ(fs::status(real).permissions() & fs::perms::all, fs::perms::owner_read | fs::perms::owner_write);
  std::size_t entries = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++entries;
  EXPECT_EQ(entries, 2u) << "a temporary file was left behind";
  fs::remove_all(dir);
}

}  // namespace
}  // namespace sfgm

namespace sfgm {
namespace {

// Found by fuzzing: a level of 0 is read by nlohmann as an unsigned number and slipped past
// the lower bound, then ended the program in level_value.
TEST(HostileParameters, ALevelOfZeroIsRefusedNamingTheKey) {
  const std::string text =
      R"({"levels": {"k_kappa": 0, "psi_kappa": 13, "k_h": 13, "psi_h": 13, "lambda": 13, "k_rho": 13,)"
      R"( "psi_rho": 13, "k_alpha": 13, "k_beta": 13, "kp": 13, "ki": 13, "kd": 13}})";
  try {
    parse_parameters(text, "zero.json");
    FAIL() << "a level of 0 was accepted";
  } catch (const FileError& e) {
    EXPECT_NE(std::string(e.what()).find("/levels/k_kappa: expected an integer in 1..25, got number 0"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace sfgm
