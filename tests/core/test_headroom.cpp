// The headroom bound (core/report/headroom.hpp) against hand-computed p values, and checked to
// bound what real policies get from the report's own verdicts on random trials.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <random>

#include "core/report/headroom.hpp"
#include "tests/support/trial_results.hpp"

namespace sfgm {
namespace {

using test::trial;

SignificanceConfig config_for(const PolicyUnderTest& policy) {
  SignificanceConfig c;
  c.policies = {policy};
  c.shared_baselines = {"fixed-mid"};
  return c;
}

const PolicyUnderTest kPolicy{"ql", "tuned", 1};

TEST(Headroom, BestCasePValuesAgainstHandComputedFigures) {
  std::vector<TrialResult> trials;
  for (int i = 0; i < 10; ++i) {
    trials.push_back(trial("a", "ql", i, 0, true));
    trials.push_back(trial("a", "fixed-mid", i, i < 5 ? 2 : 0, i >= 3));  // 3 failures, 5 trials with turns
    trials.push_back(trial("a", "tuned", i, 0, true));                    // nothing to improve on
  }
  const Headroom h = policy_headroom(trials, config_for(kPolicy), kPolicy);
  ASSERT_EQ(h.cases.size(), 2u);
  const BestCase& mid = h.cases[0];
  EXPECT_EQ(mid.baseline, "fixed-mid");
  EXPECT_EQ(mid.baseline_failures, 3);
  EXPECT_EQ(mid.trials_with_sudden_turns, 5);
  EXPECT_NEAR(mid.success_p, 0.25, 1e-12);  // 2 x 0.5^3
  // t = sqrt(5 x 9 / 5) = 3 with 9 degrees of freedom: two-sided p = 0.014956.
  EXPECT_NEAR(mid.smoothness_p, 0.014956, 2e-6);
  EXPECT_EQ(h.cases[1].success_p, 1.0);
  EXPECT_EQ(h.cases[1].smoothness_p, 1.0);
  // Holm over m = 4: 0.014956 x 4 = 0.0598, not below 0.05; and nothing to beat the tuned set on.
  EXPECT_NEAR(mid.smoothness_p_adjusted, 4 * 0.014956, 1e-5);
  EXPECT_TRUE(h.winnable.empty());
  EXPECT_TRUE(h.winnable_uncorrected.empty());  // the tuned set leaves no room even uncorrected
  EXPECT_EQ(h.scenarios, 1);
}

TEST(Headroom, AScenarioIsWinnableOnlyWhenBothBaselinesLeaveRoom) {
  std::vector<TrialResult> trials;
  for (int i = 0; i < 10; ++i) {
    trials.push_back(trial("a", "ql", i, 0, true));
    trials.push_back(trial("a", "fixed-mid", i, i < 8 ? 1 : 0, true));  // t = sqrt(8 x 9 / 2) = 6
    trials.push_back(trial("a", "tuned", i, 1, true));                  // every trial: p = 0
    trials.push_back(trial("b", "ql", i, 0, true));
    trials.push_back(trial("b", "fixed-mid", i, 1, true));
    trials.push_back(trial("b", "tuned", i, 0, true));
  }
  const Headroom h = policy_headroom(trials, config_for(kPolicy), kPolicy);
  ASSERT_EQ(h.cases.size(), 4u);
  EXPECT_NEAR(h.cases[0].smoothness_p, 2.03e-4, 1e-6);  // t = 6, 9 degrees of freedom
  EXPECT_EQ(h.cases[1].smoothness_p, 0.0);
  EXPECT_EQ(h.winnable, std::vector<std::string>{"a"});
  EXPECT_EQ(h.winnable_uncorrected, std::vector<std::string>{"a"});
  EXPECT_EQ(h.scenarios, 2);
  EXPECT_NE(headroom_markdown(h, kPolicy, 0.05)
                .find("on **1 of 2** scenarios (a); with every test at alpha alone, uncorrected, on 1 (a)."),
            std::string::npos);
}

// Whatever a policy does, the scenarios on which the report finds it better than both baselines
// are among those the bound calls winnable.
TEST(Headroom, BoundsTheVerdictsOfRandomPolicies) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int policy_wins = 0;
  for (int round = 0; round < 200; ++round) {
    std::vector<TrialResult> trials;
    std::map<std::string, double> failure = {
        {"ql", 0.3 * u(rng)}, {"fixed-mid", 0.3 * u(rng)}, {"tuned", 0.3 * u(rng)}};
    std::map<std::string, double> turns = {{"ql", 2 * u(rng)}, {"fixed-mid", 2 * u(rng)}, {"tuned", 2 * u(rng)}};
    for (const char* scenario : {"a", "b", "c"})
      for (int i = 0; i < 40; ++i)
        for (const auto& [method, f] : failure) {
          std::poisson_distribution<int> count(turns[method]);
          const int turns_here = count(rng);  // drawn in a fixed order, whatever the compiler
          const bool success = u(rng) >= f;
          trials.push_back(trial(scenario, method, i, turns_here, success));
        }
    const SignificanceConfig config = config_for(kPolicy);
    const std::vector<PairedComparison> c = policy_comparisons(trials, config);
    const std::vector<Verdict> v = judge(c, config.alpha);
    std::map<std::string, int> better;  // scenario -> baselines beaten
    for (std::size_t i = 0; i < c.size(); ++i) better[c[i].scenario] += v[i].direction > 0 ? 1 : 0;
    const Headroom h = policy_headroom(trials, config, kPolicy);
    for (const auto& [scenario, beaten] : better) {
      if (beaten < 2) continue;
      ++policy_wins;
      EXPECT_NE(std::find(h.winnable.begin(), h.winnable.end(), scenario), h.winnable.end())
          << "round " << round << ", scenario " << scenario;
    }
  }
  EXPECT_GT(policy_wins, 10);  // the check has cases to bite on
}

}  // namespace
}  // namespace sfgm
