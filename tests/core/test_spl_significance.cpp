// spl as a tested measure (`sfgm evaluate --spl-test`): the paired differences against
// hand-computed figures, its place in the Holm family, a higher spl counting as better, and
// the report's column.
#include <gtest/gtest.h>

#include <cmath>

#include "core/learn/paired_comparison.hpp"
#include "core/report/significance_report.hpp"
#include "tests/support/trial_results.hpp"

namespace sfgm {
namespace {

using test::trial;

// Four trials of one scenario: spl of the method 0.9 0.8 0.7 0.9, of the baseline 0.8 0.8 0.5 0.6
// -> differences 0.1 0 0.2 0.3, mean 0.15, sd sqrt(0.05 / 3).
std::vector<TrialResult> four_trials() {
  std::vector<TrialResult> trials;
  const double a[] = {0.9, 0.8, 0.7, 0.9}, b[] = {0.8, 0.8, 0.5, 0.6};
  for (int i = 0; i < 4; ++i) {
    trials.push_back(trial("room", "ql-sfgm", i, 0, true));
    trials.back().metrics.spl = a[i];
    trials.push_back(trial("room", "fixed-mid", i, 0, true));
    trials.back().metrics.spl = b[i];
  }
  return trials;
}

TEST(SplSignificance, PairedDifferencesAgainstHandComputedFigures) {
  const std::vector<PairedComparison> c = compare_paired(four_trials(), "ql-sfgm", "fixed-mid");
  ASSERT_EQ(c.size(), 1u);
  EXPECT_NEAR(c[0].spl_difference_mean, 0.15, 1e-12);
  const double sd = std::sqrt(0.05 / 3.0);
  EXPECT_NEAR(c[0].spl_difference_ci95, 3.1824463 * sd / 2.0, 1e-6);
  // t = 0.15 / (sd / 2) = 2.3238 on 3 degrees of freedom: two-sided p = 0.1027.
  EXPECT_NEAR(c[0].spl_difference_p, 0.1027, 5e-4);
}

TEST(SplSignificance, JoinsTheHolmFamilyAndAHigherSplIsBetter) {
  PairedComparison c;
  c.spl_difference_p = 0.01;
  c.spl_difference_mean = 0.05;
  const std::vector<Verdict> off = judge({c}, 0.05);
  EXPECT_EQ(off[0].direction, 0);  // not tested
  EXPECT_DOUBLE_EQ(off[0].spl_p_adjusted, 1.0);
  const std::vector<Verdict> on = judge({c}, 0.05, false, true);  // m = 3: 0.03
  EXPECT_NEAR(on[0].spl_p_adjusted, 0.03, 1e-12);
  EXPECT_EQ(on[0].direction, 1);
  const std::vector<Verdict> with_heading = judge({c}, 0.05, true, true);  // m = 4: 0.04
  EXPECT_NEAR(with_heading[0].spl_p_adjusted, 0.04, 1e-12);
  c.spl_difference_mean = -0.05;
  EXPECT_EQ(judge({c}, 0.05, false, true)[0].direction, -1);  // a lower spl is worse
  // Better in spl, worse in sudden turns: neither.
  c.spl_difference_mean = 0.05;
  c.smoothness_difference_p = 0.001;
  c.smoothness_difference_mean = 1.0;
  EXPECT_EQ(judge({c}, 0.05, false, true)[0].direction, 0);
}

TEST(SplSignificance, TheReportHasItsColumnOnlyWhenAskedFor) {
  SignificanceConfig config;
  config.policies = {PolicyUnderTest{"ql-sfgm", "", 1}};
  config.shared_baselines = {"fixed-mid"};
  const std::string without = significance_markdown(four_trials(), config);
  EXPECT_EQ(without.find("spl difference"), std::string::npos);
  EXPECT_NE(without.find("m = 2 tests (1 comparisons x success and smoothness)"), std::string::npos);
  config.spl = true;
  const std::string with = significance_markdown(four_trials(), config);
  EXPECT_NE(with.find("m = 3 tests (1 comparisons x success, smoothness and spl)"), std::string::npos);
  EXPECT_NE(with.find("| spl difference [95 % CI] | t p | adjusted | verdict |"), std::string::npos);
  EXPECT_NE(with.find("| 0.150 [-0.055, 0.355] | 0.1027 | 0.3082 | - |"), std::string::npos) << with;
}

}  // namespace
}  // namespace sfgm
