#pragma once
// Paired comparison of two methods on the same trials (same scenario, same trial seed):
// every method of `sfgm evaluate` runs the very same trials, so per-trial differences remove
// the trial-to-trial spread (partner speed, head model, people) that dominates Table III's
// standard deviations. Used by the report to say whether a difference is more than noise.
#include <string>
#include <vector>

#include "core/learn/evaluation.hpp"

namespace sfgm {

struct PairedComparison {
  std::string scenario;
  std::string method, baseline;
  int pairs = 0;
  // Smoothness of method minus baseline, per trial: mean and the half-width of its 95 %
  // confidence interval (Student t with pairs - 1 degrees of freedom).
  double smoothness_difference_mean = 0.0;
  double smoothness_difference_ci95 = 0.0;
  double smoothness_difference_p = 1.0;  // two-sided paired t test of a mean difference 0
  // The secondary smoothness measure: per-trial mean |filtered heading change| in degrees,
  // method minus baseline, its 95 % t half-width and paired t test (EpisodeMetrics).
  double heading_difference_mean = 0.0;
  double heading_difference_ci95 = 0.0;
  double heading_difference_p = 1.0;
  // spl (EpisodeMetrics::spl, 0 on a failure), method minus baseline: mean, 95 % t half-width
  // and paired t test; higher is better.
  double spl_difference_mean = 0.0;
  double spl_difference_ci95 = 0.0;
  double spl_difference_p = 1.0;
  int smoother = 0, equal = 0, rougher = 0;  // trials where method's count is <, =, > baseline's
  int both_succeed = 0, only_method = 0, only_baseline = 0, neither = 0;
  double success_mcnemar_p = 1.0;  // exact McNemar test on only_method vs only_baseline
};

// One comparison per scenario (in first-seen order) that has trials of both methods; trials
// are paired by their trial number.
std::vector<PairedComparison> compare_paired(const std::vector<TrialResult>& trials, const std::string& method,
                                             const std::string& baseline);

// Two-sided 95 % quantile of Student's t with `degrees` degrees of freedom, 3 decimals (1.96
// beyond 30). The comparisons use the exact quantile (core/learn/statistics.hpp).
double student_t95(int degrees);

}  // namespace sfgm
