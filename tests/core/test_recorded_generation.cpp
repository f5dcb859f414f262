// `sfgm generate recorded`: episodes drawn from a track file (core/gen/recorded_episodes.hpp),
// after SocNavBench's cross / against / follow, windows chosen by density tier.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "core/base/source_dir.hpp"
#include "core/gen/recorded_episodes.hpp"
#include "core/gen/scenario_generator.hpp"
#include "core/io/atomic_file.hpp"
#include "core/io/scenario_io.hpp"
#include "tests/support/cli_run.hpp"
#include "tests/support/track_files.hpp"

namespace sfgm {
namespace {

// A flow along +x at 1 m/s across a 20 x 10 m area, rows every 0.4 s (TrajNet at 25 Hz): one
// person enters every `gap` rows; the first 150 s sparse (every 8 rows), then dense (every 2).
std::string flow_rows() {
  std::string text;
  int id = 0;
  for (int start = 0; start < 750; start += start < 375 ? 8 : 2) {
    ++id;
    const double y = 1.0 + std::fmod(id * 3.7, 8.0);
    for (int k = 0; k <= 50; ++k)
      text += std::to_string(10 * (start + k)) + " " + std::to_string(id) + " " + std::to_string(0.4 * k) + " " +
              std::to_string(y) + "\n";
  }
  return text;
}

RecordedRequest request_for(const std::string& text) {
  RecordedRequest r;
  TrackReadOptions o;
  o.format = TrackFormat::trajnet;
  o.frame_rate_hz = 25.0;
  r.tracks = parse_tracks(text, "flow.txt", o);
  r.track_file = "flow.txt";
  r.format = TrackFormat::trajnet;
  r.frame_rate_hz = 25.0;
  return r;
}

TEST(RecordedGeneration, KindsFollowTheMainFlowAndTiersTheDensity) {
  const RecordedRequest r = request_for(flow_rows());
  EXPECT_NEAR(main_flow(r.tracks).x(), 1.0, 1e-9);
  const std::vector<Scenario> set = generate_recorded_set(r, 9, 4);
  ASSERT_EQ(set.size(), 9u);
  for (int i = 0; i < 9; ++i) {
    const Scenario& s = set[static_cast<std::size_t>(i)];
    EXPECT_EQ(family_of(s.name), ScenarioFamily::recorded);
    ASSERT_EQ(s.crowd_tracks.size(), 1u);
    EXPECT_DOUBLE_EQ(s.crowd_tracks[0].window_end_s - s.crowd_tracks[0].window_start_s, 60.0);
    const Vec2 way = unit_or_zero(s.goal.position - s.robot_start.position);
    const double along = way.x();
    const double expected = i % 3 == 0 ? 0.0 : i % 3 == 1 ? -1.0 : 1.0;  // cross, against, follow
    EXPECT_NEAR(along, expected, 1e-9) << s.name;
    EXPECT_TRUE(check_scenario(s, s.name).empty()) << s.name;
  }
  // Tier low draws its windows from the sparse part, tier high from the dense part.
  EXPECT_LT(set[0].crowd_tracks[0].window_start_s, 150.0);
  EXPECT_GT(set[6].crowd_tracks[0].window_start_s, 150.0);
  EXPECT_NE(set[6].description.find("density tier high"), std::string::npos) << set[6].description;
  // The same seed gives the same scenarios.
  EXPECT_EQ(scenario_text(generate_recorded(r, 4, 5)), scenario_text(set[5]));
}

TEST(RecordedGeneration, CliWritesScenariosBesideACopyOfTheTrackFile) {
  const test::TempFolder folder("recorded_cli");
  const auto tracks = folder.write("flow.txt", flow_rows());
  const auto walls = folder.write("walls.json", "[[[-1, 0], [21, 0]], [[-1, 10], [21, 10]]]");
  const auto out = folder.path() / "out";
  const test::CliResult r = test::run_sfgm("generate recorded --tracks " + tracks.string() +
                                           " --format trajnet --frame-rate 25 --count 3 --seed 2 --walls " +
                                           walls.string() + " --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_TRUE(std::filesystem::exists(out / "flow.txt"));
  const Scenario s = load_scenario(out / "recorded_001.json");  // loads the copy beside it
  ASSERT_TRUE(s.crowd_tracks[0].replay);
  EXPECT_FALSE(s.crowd_tracks[0].replay->empty());
  EXPECT_EQ(s.obstacles.size(), 2u);
  const test::CliResult bad =
      test::run_sfgm("generate recorded --tracks " + tracks.string() + " --format trajnet --frame-rate 25 --walls " +
                     tracks.string() + " --out " + out.string());
  EXPECT_EQ(bad.exit_code, 1) << bad.out;
}

// The flow of flow_rows() as UCY splines, in pixels of 0.5 m (the homography halves them), the
// image centre at the area's corner.
std::string flow_splines() {
  std::string text;
  std::vector<std::string> splines;
  int id = 0;
  for (int start = 0; start < 750; start += start < 375 ? 8 : 2) {
    ++id;
    const double y = 1.0 + std::fmod(id * 3.7, 8.0);
    std::string spline = "51 - Num of control points\n";
    for (int k = 0; k <= 50; ++k)
      spline += std::to_string(2.0 * 0.4 * k) + " " + std::to_string(2.0 * y) + " " + std::to_string(10 * (start + k)) +
                " 0\n";
    splines.push_back(spline);
  }
  text = std::to_string(splines.size()) + " - Num of splines\n";
  for (const std::string& spline : splines) text += spline;
  return text;
}

TEST(RecordedGeneration, UcySplinesTakeTheirHomographyAlong) {
  const test::TempFolder folder("recorded_ucy");
  const auto vsp = folder.write("crowd.vsp", flow_splines());
  const std::string h_text = "0.5 0 0\n0 0.5 0\n0 0 1\n";
  const auto h = folder.write("H.txt", h_text);
  const auto out = folder.path() / "out";
  const test::CliResult r =
      test::run_sfgm("generate recorded --tracks " + vsp.string() + " --format ucy-vsp --frame-rate 25 --homography " +
                     h.string() + " --count 2 --seed 2 --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_EQ(read_file(out / "crowd.vsp"), flow_splines());
  EXPECT_EQ(read_file(out / "H.txt"), h_text);
  const Scenario s = load_scenario(out / "recorded_000.json");  // through the copies beside it
  ASSERT_EQ(s.crowd_tracks.size(), 1u);
  EXPECT_EQ(s.crowd_tracks[0].homography, "H.txt");
  ASSERT_TRUE(s.crowd_tracks[0].replay);
  EXPECT_FALSE(s.crowd_tracks[0].replay->empty());
  // Without the homography the splines' pixels mean nothing: refused.
  const test::CliResult missing =
      test::run_sfgm("generate recorded --tracks " + vsp.string() +
                     " --format ucy-vsp --frame-rate 25 --count 1 --out " + (folder.path() / "none").string());
  EXPECT_EQ(missing.exit_code, 1) << missing.out;
}

// The section headings and table header rows of a report (what tables and measures it has).
std::vector<std::string> report_layout(const std::string& md) {
  std::vector<std::string> layout;
  std::istringstream lines(md);
  for (std::string line; std::getline(lines, line);)
    if (line.rfind("#", 0) == 0 || line.rfind("| scenario", 0) == 0 || line.rfind("| family", 0) == 0 ||
        line.rfind("| method", 0) == 0 || line.rfind("|---", 0) == 0)
      layout.push_back(line);
  return layout;
}

TEST(RecordedGeneration, EvaluateReportsTheRecordedFamilyWithTheGeneratedFamiliesTables) {
  const test::TempFolder folder("recorded_evaluate");
  const auto tracks = folder.write("flow.txt", flow_rows());
  const auto recorded = folder.path() / "recorded", corridor = folder.path() / "corridor";
  ASSERT_EQ(test::run_sfgm("generate recorded --tracks " + tracks.string() +
                           " --format trajnet --frame-rate 25 --count 2 --seed 3 --out " + recorded.string())
                .exit_code,
            0);
  ASSERT_EQ(test::run_sfgm("generate corridor --count 2 --seed 3 --out " + corridor.string()).exit_code, 0);
  const std::string policy = (source_dir() / "assets" / "ql-sfgm.policy").string();
  auto evaluate = [&](const std::string& files, const std::string& out) {
    const test::CliResult r = test::run_sfgm("evaluate " + files + " --policy " + policy +
                                             " --trials 2 --no-random-levels --out " + (folder.path() / out).string());
    EXPECT_EQ(r.exit_code, 0) << r.out;
    return std::make_pair(read_file(folder.path() / out / "report.md"), read_file(folder.path() / out / "families.md"));
  };
  const auto [recorded_md, recorded_families] =
      evaluate((recorded / "recorded_000.json").string() + " " + (recorded / "recorded_001.json").string(), "r");
  const auto [corridor_md, corridor_families] =
      evaluate((corridor / "corridor_000.json").string() + " " + (corridor / "corridor_001.json").string(), "c");
  // The recorded family's rows: 2 scenarios x 2 trials per method.
  for (const char* row :
       {"| recorded | ql-sfgm | 4 |", "| recorded | fixed-mid | 4 |", "| recorded | tuned-fixed | 4 |"})
    EXPECT_NE(recorded_families.find(row), std::string::npos) << row << "\n" << recorded_families;
  EXPECT_NE(corridor_families.find("| corridor | ql-sfgm | 4 |"), std::string::npos) << corridor_families;
  // The same tables and measures as a generated family's report.
  EXPECT_EQ(report_layout(recorded_md), report_layout(corridor_md)) << recorded_md << "\n----\n" << corridor_md;
  EXPECT_EQ(report_layout(recorded_families), report_layout(corridor_families));
  EXPECT_GT(report_layout(recorded_md).size(), 4u) << recorded_md;
}

}  // namespace
}  // namespace sfgm
