// The tuned fixed-level baseline: the pagmo2 searches spend exactly their budget, are
// deterministic from the seed, never return worse than the mid levels (which start in the
// population) and report the score the level set really has.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <stdexcept>

#include "core/base/source_dir.hpp"
#include "core/io/scenario_io.hpp"
#include "core/learn/evaluation.hpp"
#include "core/learn/tuning.hpp"
#include "core/learn/tuning_module.hpp"

namespace sfgm {
namespace {

std::vector<Scenario> training() {
  Scenario s = load_scenario(source_dir() / "scenarios" / "train_outdoor.json");
  s.time_limit_s = 6.0;  // short episodes: these tests are about the search, not the robot
  return {s};
}

TuningConfig small(TuningMethod method) {
  TuningConfig c;
  c.method = method;
  c.budget = 40;
  c.population = 8;
  c.episodes_per_scenario = 2;
  c.seed = 5;
  c.threads = 1;
  return c;
}

TEST(Tuning, CmaesSpendsItsBudgetDeterministicallyAndBeatsOrKeepsTheMidLevels) {
  const std::vector<Scenario> s = training();
  const TuningConfig c = small(TuningMethod::cmaes);
  const TunedLevels a = tune_fixed_levels(s, c);
  EXPECT_EQ(a.evaluations, 40);  // 8 initial + 4 generations of 8
  EXPECT_GE(a.candidates_scored, 2);
  EXPECT_LE(a.candidates_scored, 40);
  EXPECT_NE(a.method.find("CMA-ES (pagmo2)"), std::string::npos) << a.method;
  EXPECT_GE(a.score, score_fixed_levels(s, mid_levels(), c));
  EXPECT_DOUBLE_EQ(a.score, score_fixed_levels(s, a.levels, c));
  for (int l : a.levels) {
    EXPECT_GE(l, 1);
    EXPECT_LE(l, kLevelCount);
  }
  TuningConfig two_threads = c;
  two_threads.threads = 2;
  const TunedLevels b = tune_fixed_levels(s, two_threads);
  EXPECT_EQ(a.levels, b.levels);
  EXPECT_DOUBLE_EQ(a.score, b.score);
}

TEST(Tuning, GeneticAlgorithmAndTheRandomSearchAreOptions) {
  const std::vector<Scenario> s = training();
  const TunedLevels g = tune_fixed_levels(s, small(TuningMethod::sga));
  EXPECT_EQ(g.evaluations, 40);
  EXPECT_NE(g.method.find("genetic algorithm"), std::string::npos) << g.method;
  EXPECT_GE(g.score, score_fixed_levels(s, mid_levels(), small(TuningMethod::sga)));
  TuningConfig r = small(TuningMethod::random_local);
  r.random_candidates = 3;
  r.local_rounds = 2;
  EXPECT_EQ(tune_fixed_levels(s, r).evaluations, 6);
  EXPECT_EQ(tuning_method_from_name("sga"), TuningMethod::sga);
  EXPECT_FALSE(tuning_method_from_name("nelder-mead"));
}

TEST(Tuning, ALargeCurriculumIsCappedPerCandidate) {
  // 12 scenarios x 3 episodes = 36 > the cap of 5: a candidate plays 5 episodes, one each on
  // scenarios 0, 2, 4, 7 and 9 (floor(i x 12 / 5): spread over the whole curriculum, not its
  // first five), so the score is a mean over 5 and a success rate in 20 % steps.
  std::vector<Scenario> many(12, training().front());
  for (std::size_t i = 0; i < many.size(); ++i) many[i].name = "copy " + std::to_string(i);
  TuningConfig c = small(TuningMethod::cmaes);
  c.episodes_per_scenario = 3;
  c.max_episodes_per_candidate = 5;
  double success = -1.0;
  const double capped = score_fixed_levels(many, mid_levels(), c, &success);
  EXPECT_NEAR(std::fmod(success, 20.0), 0.0, 1e-9) << success;
  // The same five episodes (first trial of those copies; seeds follow the name and the trial)
  // played without a cap score the same; the first five copies meet other seeds.
  TuningConfig one_each = c;
  one_each.episodes_per_scenario = 1;
  one_each.max_episodes_per_candidate = 0;
  double spread_success = -1.0;
  const std::vector<Scenario> spread{many[0], many[2], many[4], many[7], many[9]};
  EXPECT_DOUBLE_EQ(capped, score_fixed_levels(spread, mid_levels(), one_each, &spread_success));
  EXPECT_DOUBLE_EQ(success, spread_success);
  using Episodes = std::vector<std::pair<std::size_t, int>>;
  EXPECT_EQ(tuning_episodes(12, c), (Episodes{{0, 0}, {2, 0}, {4, 0}, {7, 0}, {9, 0}}));
  // A cap at or above the scenario count keeps the round-robin order: every scenario once, then seed 1.
  c.max_episodes_per_candidate = 14;
  const Episodes round_robin = tuning_episodes(12, c);
  ASSERT_EQ(round_robin.size(), 14u);
  EXPECT_EQ(round_robin[11], (std::pair<std::size_t, int>{11, 0}));
  EXPECT_EQ(round_robin[13], (std::pair<std::size_t, int>{1, 1}));
}

// pagmo lives in a module loaded only for a CMA-ES or GA tuning; without it those say where
// they looked, and the random search, which needs no pagmo, still runs.
TEST(Tuning, AMissingPagmoModuleIsAClearErrorAndRandomLocalNeedsNone) {
  EXPECT_EQ(tuning_module_path().filename(), "libsfgm_pagmo_tuning.so");
  EXPECT_TRUE(std::filesystem::exists(tuning_module_path())) << tuning_module_path();
  const std::vector<Scenario> s = training();
  ASSERT_EQ(setenv("SFGM_TUNING_MODULE", "/nonexistent/libsfgm_pagmo_tuning.so", 1), 0);
  EXPECT_EQ(tuning_module_path(), "/nonexistent/libsfgm_pagmo_tuning.so");
  try {
    tune_fixed_levels(s, small(TuningMethod::cmaes));
    ADD_FAILURE() << "a tuning without its module ran";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/libsfgm_pagmo_tuning.so"), std::string::npos) << e.what();
  }
  TuningConfig r = small(TuningMethod::random_local);
  r.random_candidates = 1;
  r.local_rounds = 1;
  EXPECT_EQ(tune_fixed_levels(s, r).evaluations, 3);
  unsetenv("SFGM_TUNING_MODULE");
}

}  // namespace
}  // namespace sfgm
