// The `sfgm` CLI end to end, as a user runs it: run, forces, bench on the shipped scenarios.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "core/base/source_dir.hpp"
#include "core/io/atomic_file.hpp"
#include "tests/support/cli_run.hpp"

namespace {

using Result = sfgm::test::CliResult;
Result run(const std::string& args) { return sfgm::test::run_sfgm(args); }

std::string scenario(const std::string& name) { return (sfgm::source_dir() / "scenarios" / (name + ".json")).string(); }

TEST(Cli, RunPrintsTheMetricsOfEachTestScenario) {
  for (const char* name : {"test_indoor", "test_outdoor", "test_narrow"}) {
    const Result r = run("run " + scenario(name) + " --json");
    ASSERT_EQ(r.exit_code, 0) << r.out;
    const nlohmann::json j = nlohmann::json::parse(r.out);
    for (const char* key :
         {"success", "smoothness", "time_s", "path_length_m", "min_person_distance_m", "partner_distance_mean_m",
          "collisions_by_kind", "mean_jerk_mps3", "spl", "time_ratio", "min_ttc_s", "near_misses", "ped_extra_time_s",
          "give_ways", "partner_max_lag_m", "wait_time_s"})
      EXPECT_TRUE(j.contains(key)) << name << " lacks " << key;
    EXPECT_GT(j.at("path_length_m").get<double>(), 1.0) << name;
    EXPECT_EQ(j.at("success").get<bool>(), j.at("status") == "success") << name;
  }
}

TEST(Cli, RunIsDeterministicAndRecords) {
  const std::string out = (std::filesystem::temp_directory_path() / "sfgm_cli_run.jsonl").string();
  const Result a = run("run " + scenario("test_outdoor") + " --seed 5 --json --record " + out);
  const Result b = run("run " + scenario("test_outdoor") + " --seed 5 --json");
  ASSERT_EQ(a.exit_code, 0) << a.out;
  ASSERT_EQ(b.exit_code, 0) << b.out;
  EXPECT_EQ(nlohmann::json::parse(a.out).at("trajectory_hash"), nlohmann::json::parse(b.out).at("trajectory_hash"));
  EXPECT_GT(std::filesystem::file_size(out), 1000u);
  std::filesystem::remove(out);
}

TEST(Cli, RunWithTheBox2DReferenceScanGivesTheSameTrajectory) {
  // The analytic LRF reads what one b2World::RayCast per beam reads, so the whole episode,
  // noise draws included, is the same.
  const Result fast = run("run " + scenario("test_narrow") + " --seed 3 --json");
  const Result reference = run("run " + scenario("test_narrow") + " --seed 3 --json --lrf-reference box2d");
  ASSERT_EQ(fast.exit_code, 0) << fast.out;
  ASSERT_EQ(reference.exit_code, 0) << reference.out;
  EXPECT_EQ(nlohmann::json::parse(fast.out).at("trajectory_hash"),
            nlohmann::json::parse(reference.out).at("trajectory_hash"));
  EXPECT_NE(run("run " + scenario("test_narrow") + " --lrf-reference grid").exit_code, 0);
}

TEST(Cli, ForcesPrintsEveryTermAsXY) {
  const Result r = run("forces " + scenario("test_indoor"));
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  for (const char* key : {"F_g", "F_kappa", "F_h", "F_nav", "F_rho", "F_alpha", "F_beta", "F_coord", "F_guide"}) {
    ASSERT_TRUE(j.contains(key)) << key;
    EXPECT_EQ(j.at(key).size(), 2u) << key;
  }
  // F_guide = F_nav + F_coord (eq. 15), as printed.
  for (int k = 0; k < 2; ++k)
    EXPECT_NEAR(j["F_guide"][k].get<double>(), j["F_nav"][k].get<double>() + j["F_coord"][k].get<double>(), 1e-9);
  // The robot starts at rest, so F_g = m v0 / tau = 1333.3 N towards the local goal.
  EXPECT_NEAR(std::hypot(j["F_g"][0].get<double>(), j["F_g"][1].get<double>()), 20.0 / 0.015, 1e-6);
}

TEST(Cli, BadParameterFileIsRefusedWithItsLocation) {
  const std::string file = (std::filesystem::temp_directory_path() / "sfgm_bad_params.json").string();
  FILE* f = std::fopen(file.c_str(), "w");
  ASSERT_TRUE(f);
  std::fputs("{\"k_kappa\": 10, \"banana\": 1}", f);
  std::fclose(f);
  const Result r = run("run " + scenario("test_indoor") + " --params " + file);
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.out.find("line 1, column 27: /banana: unknown key \"banana\""), std::string::npos) << r.out;
  std::filesystem::remove(file);
}

TEST(Cli, BenchJsonIsKeyedByScenario) {
  const Result r = run("bench --json --seconds 0.05 " + scenario("test_outdoor"));
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  ASSERT_TRUE(j.contains("test_outdoor"));
  for (const char* key : {"real_time_factor", "steps_per_s", "peak_rss_mib", "naive_steps_per_s"})
    EXPECT_GT(j["test_outdoor"].at(key).get<double>(), 0.0) << key;
  const nlohmann::json& row = j["test_outdoor"];
  EXPECT_NEAR(row.at("ratio_to_naive").get<double>(),
              row.at("steps_per_s").get<double>() / row.at("naive_steps_per_s").get<double>(), 1e-9);
}

TEST(Cli, BenchPeopleSweepReportsEachSizeAndTheExponent) {
  const Result r = run("bench --json --seconds 0.05 --people-sweep 60,30");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  const nlohmann::json& sizes = j.at("sizes");
  ASSERT_EQ(sizes.size(), 2u);
  EXPECT_EQ(sizes[0].at("people").get<int>(), 30);  // in ascending order
  EXPECT_EQ(sizes[1].at("people").get<int>(), 60);
  // The plaza grows with the crowd: 0.1 people per m^2 (at least 12 m a side).
  EXPECT_NEAR(sizes[1].at("plaza_side_m").get<double>(), std::sqrt(600.0), 0.01);
  for (const nlohmann::json& row : sizes) {
    EXPECT_GT(row.at("decisions").get<long>(), 0);
    EXPECT_NEAR(row.at("seconds_per_decision").get<double>() * row.at("decisions_per_s").get<double>(), 1.0, 1e-9);
  }
  // Two sizes: the exponent is the slope of the line through their log-log points.
  const double expected =
      std::log(sizes[1].at("seconds_per_decision").get<double>() / sizes[0].at("seconds_per_decision").get<double>()) /
      std::log(2.0);
  EXPECT_NEAR(j.at("cost_exponent").get<double>(), expected, 1e-9);
  const Result bad = run("bench --people-sweep 10,ten");
  EXPECT_NE(bad.exit_code, 0);
  EXPECT_NE(bad.out.find("'ten' in '10,ten' is not a number of people"), std::string::npos) << bad.out;
}

// The table has as many columns as its header names, the last the real-time factor per second
// of processor time (it printed six numbers under five names).
TEST(Cli, BenchPeopleSweepTableHasAHeaderPerColumn) {
  const Result r = run("bench --seconds 0.05 --people-sweep 30");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  std::istringstream lines(r.out);
  std::string header, row;
  ASSERT_TRUE(std::getline(lines, header));
  ASSERT_TRUE(std::getline(lines, row));
  EXPECT_NE(header.find("x per CPU s"), std::string::npos) << header;
  // Names are words separated by single spaces; columns by two or more.
  auto columns = [](const std::string& line) {
    int count = 0;
    for (std::size_t k = 0; k < line.size();) {
      const std::size_t start = line.find_first_not_of(' ', k);
      if (start == std::string::npos) break;
      ++count;
      k = line.find("  ", start);
      if (k == std::string::npos) break;
    }
    return count;
  };
  EXPECT_EQ(columns(header), 6) << header;
  EXPECT_EQ(columns(row), 6) << row;
  EXPECT_EQ(row.substr(0, 7), "     30") << row;
}

// --save-plazas writes the sweep's plaza as a scenario that loads with every check.
TEST(Cli, BenchPeopleSweepSavesItsPlazas) {
  const auto dir = std::filesystem::temp_directory_path() / ("sfgm-cli-plazas-" + std::to_string(::getpid()));
  const Result r = run("bench --json --seconds 0.02 --people-sweep 40 --save-plazas " + dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const Result v = run("validate " + (dir / "plaza_40.json").string());
  EXPECT_EQ(v.exit_code, 0) << v.out;
  const nlohmann::json j = nlohmann::json::parse(std::ifstream(dir / "plaza_40.json"));
  EXPECT_EQ(j.at("people").size(), 40u);
  std::filesystem::remove_all(dir);
}

// The profile is each stage's share of the run's wall time, with what no stage claims as
// "other": every stage is there, in both outputs, and the shares add up to the whole (more only
// if some time were counted by two stages). How much "other" takes is a speed figure, under
// load as variable as the load: the benchmark reports it (BM_ProfiledDecision).
TEST(Cli, BenchProfileSharesCoverTheDecision) {
  const std::vector<std::string> stages = {"scan",  "pedestrians", "partner", "forces", "planner",
                                           "guard", "state",       "physics", "other"};
  const Result r = run("bench --json --profile --seconds 0.1 " + scenario("test_indoor"));
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const nlohmann::json profile = nlohmann::json::parse(r.out).at("test_indoor").at("profile");
  EXPECT_EQ(profile.size(), stages.size()) << profile.dump();
  double sum = 0.0;
  for (const std::string& stage : stages) {
    ASSERT_TRUE(profile.contains(stage)) << stage;
    const double share = profile.at(stage).get<double>();
    EXPECT_GE(share, 0.0) << stage;
    EXPECT_LE(share, 1.0) << stage;
    sum += share;
  }
  EXPECT_NEAR(sum, 1.0, 1e-6);
  // Timed at all: an episode scans and steps the physics every decision.
  EXPECT_GT(profile.at("scan").get<double>(), 0.0);
  EXPECT_GT(profile.at("physics").get<double>(), 0.0);

  // The table prints each stage once as "<stage> <percent>%" with one decimal: the printed
  // percentages add up to 100 within their rounding (half a tenth each).
  const Result text = run("bench --profile --seconds 0.1 " + scenario("test_indoor"));
  ASSERT_EQ(text.exit_code, 0) << text.out;
  const std::size_t line_at = text.out.find("\n    ");
  ASSERT_NE(line_at, std::string::npos) << text.out;
  std::istringstream line(text.out.substr(line_at + 5, text.out.find('\n', line_at + 1) - line_at - 5));
  std::vector<std::string> printed;
  double percent_sum = 0.0;
  for (std::string stage, percent; line >> stage >> percent;) {
    ASSERT_EQ(percent.back(), '%') << percent;
    printed.push_back(stage);
    percent_sum += std::stod(percent.substr(0, percent.size() - 1));
  }
  std::vector<std::string> sorted = stages;
  std::sort(sorted.begin(), sorted.end());
  std::sort(printed.begin(), printed.end());
  EXPECT_EQ(printed, sorted) << text.out;
  EXPECT_NEAR(percent_sum, 100.0, 0.05 * static_cast<double>(stages.size()) + 1e-9) << text.out;
}

// Re-running the same command is harmless; another seed into the same folder would replace
// scenarios a user may have edited, so it is refused before anything is written.
TEST(Cli, GenerateNeverReplacesAnotherScenarioWithoutOverwrite) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("sfgm-cli-generate-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  const std::string out = " --count 2 --out " + dir.string();
  ASSERT_EQ(run("generate corridor --seed 1" + out).exit_code, 0);
  const std::string first = sfgm::read_file(dir / "corridor_000.json");
  sfgm::write_file_atomically(dir / "corridor_001.json", "{\"edited\": true}\n");
  EXPECT_EQ(run("generate corridor --seed 1 --count 1 --out " + dir.string()).exit_code, 0);  // same content
  const Result refused = run("generate corridor --seed 2" + out);
  EXPECT_EQ(refused.exit_code, 1);
  EXPECT_NE(refused.out.find("corridor_000.json: exists and holds another scenario than this command makes (2 such "
                             "files in all); nothing was written: give --overwrite"),
            std::string::npos)
      << refused.out;
  EXPECT_EQ(sfgm::read_file(dir / "corridor_000.json"), first);
  EXPECT_EQ(sfgm::read_file(dir / "corridor_001.json"), "{\"edited\": true}\n");
  ASSERT_EQ(run("generate corridor --seed 2 --overwrite" + out).exit_code, 0);
  EXPECT_NE(sfgm::read_file(dir / "corridor_000.json"), first);
  std::filesystem::remove_all(dir);
}

// A long episode (an hour of a thousand people takes minutes) shows how far it is.
TEST(Cli, RunShowsTheEpisodesProgressWithProgress) {
  const Result r = run("run " + scenario("test_narrow") + " --progress");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_NE(r.out.find("episode: 3/60 simulated s  elapsed "), std::string::npos) << r.out;  // 5 % steps
  EXPECT_NE(r.out.find("episode: 60/60 simulated s  elapsed "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("people alone (ped_extra_time_s): "), std::string::npos) << r.out;
  const Result quiet = run("run " + scenario("test_narrow"));  // not a terminal, no --progress: no lines
  EXPECT_EQ(quiet.out.find("simulated s"), std::string::npos) << quiet.out;
}

// A directory where a scenario file would go, or a --out that links to nothing, is named for
// what it is (not "holds another scenario", not "File exists").
TEST(Cli, GenerateNamesADirectoryInTheWayAndADanglingLinkForWhatTheyAre) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("sfgm-cli-generate-odd-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir / "out" / "corridor_000.json");
  Result r = run("generate corridor --seed 1 --count 1 --out " + (dir / "out").string());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.out.find("corridor_000.json: is a directory, not a file this command can write"), std::string::npos)
      << r.out;
  std::filesystem::create_symlink(dir / "nowhere", dir / "link");
  r = run("generate corridor --seed 1 --count 1 --out " + (dir / "link").string());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.out.find("link: is a symbolic link to " + (dir / "nowhere").string() + ", which does not exist"),
            std::string::npos)
      << r.out;
  EXPECT_EQ(r.out.find("File exists"), std::string::npos) << r.out;
  // The same for every output: a recording, a policy, a report directory. The link stays a link.
  const std::string dangling = ": is a symbolic link to " + (dir / "nowhere").string() + ", which does not exist";
  for (const std::string& command :
       {"run " + scenario("test_narrow") + " --record ",
        "train " + scenario("train_narrow") + " --episodes 1 --no-tune-baseline --quiet --out ",
        "evaluate " + scenario("test_narrow") + " --policy " +
            (sfgm::source_dir() / "assets" / "ql-sfgm.policy").string() + " --trials 1 --out "}) {
    r = run(command + (dir / "link").string());
    EXPECT_EQ(r.exit_code, 1) << command;
    EXPECT_NE(r.out.find(dangling), std::string::npos) << command << ": " << r.out;
    EXPECT_TRUE(std::filesystem::is_symlink(dir / "link")) << command;
  }
  std::filesystem::remove_all(dir);
}

TEST(Cli, TrainThenEvaluateWritesThePolicyTheCurveAndTheReport) {
  const auto dir = std::filesystem::temp_directory_path() / ("sfgm-cli-learn-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string policy = (dir / "p.policy").string();
  const Result t = run("train " + scenario("train_outdoor") + " --episodes 4 --seed 3 --out " + policy +
                       " --no-tune-baseline --quiet");
  ASSERT_EQ(t.exit_code, 0) << t.out;
  EXPECT_NE(t.out.find("trained   4 episodes"), std::string::npos) << t.out;
  for (const char* suffix : {"", ".curve.csv", ".curve.svg"})
    EXPECT_TRUE(std::filesystem::exists(policy + suffix)) << suffix;

  const Result e = run("evaluate " + scenario("test_outdoor") + " --policy " + policy + " --trials 2 --seed 4 --out " +
                       (dir / "report").string());
  ASSERT_EQ(e.exit_code, 0) << e.out;
  const std::string md = sfgm::read_file(dir / "report" / "report.md");
  for (const char* section : {"## Table III", "| paper (b) | 10.90 +- 6.77 | 63.33 | 8.59 |", "## Targets",
                              "## Paired comparison (same trials)", "![test_outdoor.svg](test_outdoor.svg)"})
    EXPECT_NE(md.find(section), std::string::npos) << section << "\n" << md;
  const std::string csv = sfgm::read_file(dir / "report" / "trials.csv");
  // header, 3 methods (ql-sfgm, fixed-mid, random-levels) x 2 trials
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 3 * 2) << csv;
  // The benchmark's measures, under exactly these names (docs/RECORDING.md, "Metrics").
  EXPECT_NE(csv.find(",mean_jerk_mps3,spl,time_ratio,min_ttc_s,near_misses,ped_extra_time_s,give_ways,"
                     "partner_max_lag_m,wait_time_s\n"),
            std::string::npos)
      << csv;
  EXPECT_NE(md.find("## Benchmark measures"), std::string::npos) << md;
  EXPECT_NE(md.find("## Significance (same trials"), std::string::npos) << md;
  EXPECT_NE(md.find("Holm-Bonferroni over m = 4 tests (2 comparisons"), std::string::npos) << md;
  EXPECT_TRUE(std::filesystem::exists(dir / "report" / "test_outdoor.svg"));

  // A truncated policy is refused, naming the file and what is wrong.
  const std::string bytes = sfgm::read_file(policy);
  std::ofstream(dir / "cut.policy", std::ios::binary) << bytes.substr(0, bytes.size() / 2);
  const Result bad = run("evaluate " + scenario("test_outdoor") + " --policy " + (dir / "cut.policy").string() +
                         " --trials 1 --out " + (dir / "bad").string());
  EXPECT_NE(bad.exit_code, 0);
  EXPECT_NE(bad.out.find((dir / "cut.policy").string() + ": truncated"), std::string::npos) << bad.out;
  std::filesystem::remove_all(dir);
}

TEST(Cli, EvaluateSeveralPoliciesGivesPerSeedRowsAndTheMeanAcrossSeeds) {
  const auto dir = std::filesystem::temp_directory_path() / ("sfgm-cli-seeds-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::string policies;
  for (int seed : {3, 4}) {
    const std::string policy = (dir / ("s" + std::to_string(seed) + ".policy")).string();
    const Result t = run("train " + scenario("train_outdoor") + " --episodes 2 --seed " + std::to_string(seed) +
                         " --out " + policy + " --no-tune-baseline --quiet");
    ASSERT_EQ(t.exit_code, 0) << t.out;
    policies += " " + policy;
  }
  const Result e = run("evaluate " + scenario("test_outdoor") + " --policies" + policies +
                       " --trials 2 --seed 4 --out " + (dir / "report").string());
  ASSERT_EQ(e.exit_code, 0) << e.out;
  const std::string md = sfgm::read_file(dir / "report" / "report.md");
  for (const char* section : {"### ql-sfgm/s3", "### ql-sfgm/s4", "## Across training seeds (2 seeds)",
                              "| test_outdoor (Fig. 6b) | 3 |", "| test_outdoor (Fig. 6b) | 4 |",
                              "| test_outdoor (Fig. 6b) | ql-sfgm |", "| test_outdoor (Fig. 6b) | random-levels |"})
    EXPECT_NE(md.find(section), std::string::npos) << section << "\n" << md;
  const std::string csv = sfgm::read_file(dir / "report" / "trials.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 4 * 2) << csv;  // 2 policies, mid, random x 2 trials
  const Result both = run("evaluate " + scenario("test_outdoor") + " --policy " + (dir / "s3.policy").string() +
                          " --policies" + policies + " --trials 1 --out " + (dir / "bad").string());
  EXPECT_NE(both.exit_code, 0) << both.out;
  std::filesystem::remove_all(dir);
}

TEST(Cli, FallbackTunedStartsFromTheTunedSetAndByFamilyPoolsAFamilysTrials) {
  const auto dir = std::filesystem::temp_directory_path() / ("sfgm-cli-fallback-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string policy = (dir / "t.policy").string();
  const Result t = run("train " + scenario("train_outdoor") + " --episodes 2 --seed 3 --out " + policy +
                       " --tune-budget 4 --tune-episodes 1 --fallback tuned --quiet");
  ASSERT_EQ(t.exit_code, 0) << t.out;
  const std::string bytes = sfgm::read_file(policy);
  const std::size_t start = bytes.find('\n') + 1, end = bytes.find("\n}", start) + 2;  // the JSON header
  const nlohmann::json header = nlohmann::json::parse(bytes.substr(start, end - start));
  EXPECT_EQ(header["config"]["fallback_levels"], header["tuned_baseline"]["levels"]) << header.dump();
  const Result refused = run("train " + scenario("train_outdoor") + " --episodes 2 --out " +
                             (dir / "x.policy").string() + " --no-tune-baseline --fallback tuned --quiet");
  EXPECT_NE(refused.exit_code, 0);
  EXPECT_NE(refused.out.find("--fallback tuned needs the tuned baseline"), std::string::npos) << refused.out;

  const std::string corridors = (sfgm::source_dir() / "scenarios/validation/corridor_000.json").string() + " " +
                                (sfgm::source_dir() / "scenarios/validation/corridor_001.json").string();
  const Result e = run("evaluate " + corridors + " " + scenario("test_outdoor") + " --policy " + policy +
                       " --trials 2 --seed 4 --by-family --out " + (dir / "report").string());
  ASSERT_EQ(e.exit_code, 0) << e.out;
  const std::string md = sfgm::read_file(dir / "report" / "family-significance.md");
  // Two families (corridor with 2 x 2 pooled trials, test_outdoor alone) x 3 baselines x 2 measures.
  for (const char* text :
       {"# Significance per family", "Holm-Bonferroni over m = 12 tests (6 comparisons", "| corridor | fixed-mid |",
        "| corridor | tuned-fixed (own seed) |", "| test_outdoor (Fig. 6b) | random-levels |"})
    EXPECT_NE(md.find(text), std::string::npos) << text << "\n" << md;
  EXPECT_EQ(md.find("corridor_000"), std::string::npos) << md;
  std::filesystem::remove_all(dir);
}

// Only the trials.csv rows of one method (the trial columns: scenario, method, trial, seed, metrics).
std::string rows_of(const std::string& csv, const std::string& method) {
  std::string out, line;
  std::istringstream in(csv);
  while (std::getline(in, line))
    if (line.find("," + method + ",") != std::string::npos) out += line + "\n";
  return out;
}

TEST(Cli, TunedBaselineFromComparesEveryPolicyWithOneStoredSet) {
  const auto dir = std::filesystem::temp_directory_path() / ("sfgm-cli-shared-tuned-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string tuned = (dir / "tuned.policy").string(), bare = (dir / "bare.policy").string();
  ASSERT_EQ(run("train " + scenario("train_outdoor") + " --episodes 1 --seed 3 --out " + tuned +
                " --tune-budget 4 --tune-episodes 1 --quiet")
                .exit_code,
            0);
  ASSERT_EQ(
      run("train " + scenario("train_outdoor") + " --episodes 1 --seed 4 --out " + bare + " --no-tune-baseline --quiet")
          .exit_code,
      0);
  const std::string common = " " + scenario("test_outdoor") + " --trials 2 --seed 4 --no-random-levels --out ";
  const Result own = run("evaluate" + common + (dir / "own").string() + " --policy " + tuned);
  const Result alone = run("evaluate" + common + (dir / "alone").string() + " --policy " + bare);
  const Result shared =
      run("evaluate" + common + (dir / "shared").string() + " --policy " + bare + " --tuned-baseline-from " + tuned);
  ASSERT_EQ(own.exit_code, 0) << own.out;
  ASSERT_EQ(alone.exit_code, 0) << alone.out;
  ASSERT_EQ(shared.exit_code, 0) << shared.out;
  // Without it the untuned policy has no tuned-fixed baseline; with it, the other policy's set on the same trials.
  EXPECT_EQ(rows_of(sfgm::read_file(dir / "alone" / "trials.csv"), "tuned-fixed"), "");
  const std::string reference = rows_of(sfgm::read_file(dir / "own" / "trials.csv"), "tuned-fixed");
  EXPECT_NE(reference, "");
  EXPECT_EQ(rows_of(sfgm::read_file(dir / "shared" / "trials.csv"), "tuned-fixed"), reference);
  const std::string md = sfgm::read_file(dir / "shared" / "report.md");
  EXPECT_NE(md.find("| tuned-fixed (shared, from tuned.policy) |"), std::string::npos) << md;
  EXPECT_EQ(md.find("(own seed)"), std::string::npos) << md;
  // Two policies share the set as one method, played once: its rows are the reference's, no per-seed copies.
  const Result two = run("evaluate" + common + (dir / "two").string() + " --policies " + bare + " " + tuned +
                         " --tuned-baseline-from " + tuned);
  ASSERT_EQ(two.exit_code, 0) << two.out;
  const std::string two_csv = sfgm::read_file(dir / "two" / "trials.csv");
  EXPECT_EQ(rows_of(two_csv, "tuned-fixed"), reference);
  EXPECT_EQ(two_csv.find("tuned-fixed/"), std::string::npos);
  EXPECT_NE(sfgm::read_file(dir / "two" / "report.md").find("### ql-sfgm/s4"), std::string::npos);
  const Result refused =
      run("evaluate" + common + (dir / "bad").string() + " --policy " + tuned + " --tuned-baseline-from " + bare);
  EXPECT_NE(refused.exit_code, 0);
  EXPECT_NE(refused.out.find("holds no tuned baseline"), std::string::npos) << refused.out;
  std::filesystem::remove_all(dir);
}

TEST(Cli, TuneMaxEpisodesCapsTheEpisodesOfEveryCandidate) {
  const auto dir = std::filesystem::temp_directory_path() / ("sfgm-cli-tunecap-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  // Two training scenarios x 3 episodes, capped at 1: every candidate plays one episode, so the
  // tuned set's success on its tuning episodes is 0 or 100 %, never a third.
  const Result t =
      run("train " + scenario("train_outdoor") + " " + scenario("train_narrow") + " --episodes 1 --seed 3 --out " +
          (dir / "t.policy").string() + " --tune-budget 4 --tune-episodes 3 --tune-max-episodes 1");
  ASSERT_EQ(t.exit_code, 0) << t.out;
  EXPECT_NE(t.out.find("at most 1 per candidate"), std::string::npos) << t.out;
  const std::size_t at = t.out.find("tuned baseline: score ");
  ASSERT_NE(at, std::string::npos) << t.out;
  const std::size_t success_at = t.out.find("success ", at) + 8;
  const double success = std::stod(t.out.substr(success_at));
  EXPECT_TRUE(success == 0.0 || success == 100.0) << t.out;
  std::filesystem::remove_all(dir);
}

TEST(Cli, EverySubcommandHasHelp) {
  for (const char* sub : {"validate", "run", "forces", "bench", "train", "evaluate"}) {
    const Result r = run(std::string(sub) + " --help");
    EXPECT_EQ(r.exit_code, 0) << sub;
    EXPECT_NE(r.out.find("Usage"), std::string::npos) << sub << ": " << r.out;
  }
}

}  // namespace

TEST(Cli, EvaluateByTierWritesTheTierTablesAndTheDensityFigureAndProgressLeavesTheFilesAlone) {
  const auto dir = std::filesystem::temp_directory_path() / ("sfgm-cli-tiers-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  // A validation corridor as a hard-tier scenario (format 3's "tier" key) beside it as easy.
  nlohmann::json hard =
      nlohmann::json::parse(sfgm::read_file(sfgm::source_dir() / "scenarios" / "validation" / "corridor_001.json"));
  hard["version"] = 3;
  hard["tier"] = "hard";
  std::ofstream(dir / "hard.json") << hard.dump();
  const std::string scenarios = (sfgm::source_dir() / "scenarios" / "validation" / "corridor_000.json").string() + " " +
                                (dir / "hard.json").string();
  const std::string policy = (sfgm::source_dir() / "assets" / "ql-sfgm.policy").string();
  const std::string common = "evaluate " + scenarios + " --policy " + policy + " --trials 2 --seed 3 --by-tier";
  const Result quiet = run(common + " --out " + (dir / "a").string());
  ASSERT_EQ(quiet.exit_code, 0) << quiet.out;
  EXPECT_EQ(quiet.out.find("trials  elapsed"), std::string::npos) << quiet.out;  // stderr is no terminal here
  const Result shown = run(common + " --progress --out " + (dir / "b").string());
  ASSERT_EQ(shown.exit_code, 0) << shown.out;
  // 2 scenarios x 4 methods x 2 trials, the last line at 16 of 16.
  EXPECT_NE(shown.out.find("evaluate: 16/16 trials  elapsed "), std::string::npos) << shown.out;
  // The same files (report.md names its own --out, so it differs there only).
  for (const char* file : {"tiers.md", "density.svg", "trials.csv", "families.md"})
    EXPECT_EQ(sfgm::read_file(dir / "a" / file), sfgm::read_file(dir / "b" / file)) << file;
  const std::string md = sfgm::read_file(dir / "a" / "tiers.md");
  const std::size_t easy = md.find("## Tier easy"), hard_at = md.find("## Tier hard");
  ASSERT_NE(easy, std::string::npos) << md;
  ASSERT_NE(hard_at, std::string::npos) << md;
  EXPECT_LT(easy, hard_at);
  EXPECT_NE(md.find("| corridor | fixed-mid | 2 | ", hard_at), std::string::npos) << md;
  EXPECT_NE(md.find("### Headroom of the hard tier", hard_at), std::string::npos) << md;
  EXPECT_NE(sfgm::read_file(dir / "a" / "density.svg").find(">ql-sfgm</text>"), std::string::npos);
  std::filesystem::remove_all(dir);
}
