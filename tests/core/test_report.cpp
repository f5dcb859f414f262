// Evaluation and its report: trials identical for any thread count, the paired comparison
// against hand-computed figures, and the report's sections.
#include <gtest/gtest.h>

#include <cmath>

#include "core/learn/paired_comparison.hpp"
#include "core/report/report.hpp"
#include "tests/support/scenarios.hpp"
#include "tests/support/trial_results.hpp"

namespace sfgm {
namespace {

using test::trial;

TEST(PairedComparison, DifferencesAgainstHandComputedFigures) {
  // Four trials: method 1 3 0 2, baseline 2 3 4 1 -> differences -1 0 -4 +1.
  std::vector<TrialResult> trials;
  const int a[] = {1, 3, 0, 2}, b[] = {2, 3, 4, 1};
  const bool sa[] = {true, true, false, false}, sb[] = {true, false, true, false};
  for (int i = 0; i < 4; ++i) {
    trials.push_back(trial("room", "ql-sfgm", i, a[i], sa[i]));
    trials.push_back(trial("room", "fixed-mid", i, b[i], sb[i]));
  }
  trials.push_back(trial("hall", "ql-sfgm", 0, 5, true));  // no baseline trial: no comparison
  const std::vector<PairedComparison> c = compare_paired(trials, "ql-sfgm", "fixed-mid");
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].scenario, "room");
  EXPECT_EQ(c[0].pairs, 4);
  EXPECT_DOUBLE_EQ(c[0].smoothness_difference_mean, -1.0);
  // sd = sqrt((0 + 1 + 9 + 4) / 3) = 2.1602; t(3) = 3.1824463; half-width 3.182 x 2.1602 / 2 = 3.437
  EXPECT_NEAR(c[0].smoothness_difference_ci95, 3.1824463 * std::sqrt(14.0 / 3.0) / 2.0, 1e-6);
  // t = -1 / (2.1602 / 2) = -0.9258 on 3 degrees of freedom: p = 0.4228 (t table).
  EXPECT_NEAR(c[0].smoothness_difference_p, 0.4228, 5e-4);
  EXPECT_DOUBLE_EQ(c[0].success_mcnemar_p, 1.0);  // one discordant pair each way
  EXPECT_EQ(c[0].smoother, 2);
  EXPECT_EQ(c[0].equal, 1);
  EXPECT_EQ(c[0].rougher, 1);
  EXPECT_EQ(c[0].both_succeed, 1);
  EXPECT_EQ(c[0].only_method, 1);
  EXPECT_EQ(c[0].only_baseline, 1);
  EXPECT_EQ(c[0].neither, 1);
}

TEST(PairedComparison, StudentQuantiles) {
  EXPECT_DOUBLE_EQ(student_t95(1), 12.706);
  EXPECT_DOUBLE_EQ(student_t95(29), 2.045);  // 30 trials
  EXPECT_DOUBLE_EQ(student_t95(200), 1.96);
  EXPECT_DOUBLE_EQ(student_t95(0), 0.0);
}

Scenario walkers_corridor() {
  Scenario s = test::corridor(12.0);
  s.name = "walkers";
  s.people.push_back(PersonSpec{"walker", PersonKind::route, {10.0, 1.0}, {{3.0, 3.0}, {10.0, 1.0}}, 1.0, true, 0.25});
  s.lrf.noise_stddev_m = 0.01;
  return s;
}

TEST(Evaluation, TrialsAreIdenticalForAnyThreadCount) {
  ParameterLevels strong = mid_levels();
  strong[static_cast<std::size_t>(Parameter::k_rho)] = 25;
  const std::vector<Method> methods{fixed_levels_method(mid_levels(), "fixed-mid"),
                                    fixed_levels_method(strong, "strong-coordination")};
  EvaluationConfig one;
  one.trials = 4;
  one.seed = 3;
  one.threads = 1;
  EvaluationConfig two = one;
  two.threads = 2;
  const std::vector<TrialResult> a = evaluate({walkers_corridor()}, methods, one);
  const std::vector<TrialResult> b = evaluate({walkers_corridor()}, methods, two);
  ASSERT_EQ(a.size(), 8u);
  ASSERT_EQ(b.size(), 8u);
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].method, b[i].method);
    EXPECT_EQ(a[i].seed, b[i].seed);
    EXPECT_EQ(a[i].metrics.smoothness, b[i].metrics.smoothness);
    EXPECT_EQ(a[i].metrics.time_s, b[i].metrics.time_s);
    EXPECT_EQ(a[i].robot_path, b[i].robot_path);
  }
  // Both methods ran the very same trial seeds; different trials have different seeds.
  EXPECT_EQ(a[0].seed, a[4].seed);
  EXPECT_NE(a[0].seed, a[1].seed);
}

TEST(Report, HoldsTableThreeThePapersRowsTheTargetsAndThePairedComparison) {
  std::vector<TrialResult> trials;
  for (int i = 0; i < 3; ++i) {
    trials.push_back(trial("test_indoor (Fig. 6a)", "ql-sfgm", i, 1, true));
    trials.push_back(trial("test_indoor (Fig. 6a)", "fixed-mid", i, 3, i != 0));
  }
  ReportContext c;
  c.paired = compare_paired(trials, "ql-sfgm", "fixed-mid");
  const std::string md = report_markdown(summarise(trials), c);
  EXPECT_NE(md.find("| test_indoor (Fig. 6a) | ql-sfgm | 1.00 +- 0.00 | 100.00 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| test_indoor (Fig. 6a) | paper (a) | 4.53 +- 4.24 | 70.00 | 16.73 |"), std::string::npos) << md;
  EXPECT_NE(md.find("## Targets"), std::string::npos);
  EXPECT_NE(md.find("| met (100.0 %) | met (1.00 vs 4.53) | met (1.00 at 100.0 % vs 3.00 at 66.7 %) |"),
            std::string::npos)
      << md;
  // Differences -2 -2 -2: the interval is the point itself, below 0.
  EXPECT_NE(md.find("| test_indoor (Fig. 6a) | ql-sfgm vs fixed-mid | -2.00 | [-2.00, -2.00] smoother | 3 / 0 / 0 | 2 "
                    "/ 1 / 0 / 0 |"),
            std::string::npos)
      << md;
  const std::string csv = trials_csv(trials);
  EXPECT_EQ(csv.rfind("scenario,method,trial,seed,success,smoothness,time_s,", 0), 0u);
}

}  // namespace
}  // namespace sfgm
