#pragma once
// The report's significance section: each trained policy against the fixed mid levels, its
// own tuned fixed levels and random levels, trial by trial (exact McNemar test for success,
// paired t for smoothness), Holm-Bonferroni over the stated family of comparisons; with
// several training seeds, the per-seed rows and the mean and 95 % interval across seeds.
// docs/LEARNING.md, "Statistics".
#include <cstdint>
#include <string>
#include <vector>

#include "core/learn/evaluation.hpp"
#include "core/learn/paired_comparison.hpp"

namespace sfgm {

struct PolicyUnderTest {
  std::string method;        // its method name in the trials, e.g. "ql-sfgm/s3"
  std::string tuned_method;  // its own tuned baseline's method name, empty if none
  std::uint64_t seed = 0;    // training seed
  // How the tables name the tuned baseline: its own seed's set, or one set every policy
  // shares (`sfgm evaluate --tuned-baseline-from`).
  std::string tuned_label = "tuned-fixed (own seed)";
};

struct SignificanceConfig {
  std::vector<PolicyUnderTest> policies;
  std::vector<std::string> shared_baselines;  // e.g. fixed-mid, random-levels
  double alpha = 0.05;                        // family-wise level
  // Also test the secondary smoothness measure (mean |filtered heading change| per trial, paired
  // t): 3 tests per comparison in the Holm family instead of 2 (`sfgm evaluate --heading-smoothness`).
  bool heading_smoothness = false;
  // Also test spl per trial (paired t, higher is better): one more test per comparison in the
  // Holm family (`sfgm evaluate --spl-test`).
  bool spl = false;
};

// The baselines `policy` is compared with, in the report's order: the first shared baseline
// (fixed-mid), its own tuned baseline, then the other shared ones.
std::vector<std::string> baselines_of(const SignificanceConfig& config, const PolicyUnderTest& policy);

// Every policy against the shared baselines and its own tuned baseline, per scenario.
std::vector<PairedComparison> policy_comparisons(const std::vector<TrialResult>& trials,
                                                 const SignificanceConfig& config);

// Outcome of one comparison after the correction: +1 the policy is better (more successes
// or fewer sudden turns, or a higher spl when tested, at adjusted p < alpha, worse in none),
// -1 worse, 0 neither (or better in one and worse in another).
struct Verdict {
  double success_p_adjusted = 1.0, smoothness_p_adjusted = 1.0;
  double heading_p_adjusted = 1.0;  // 1 unless the heading measure is tested
  double spl_p_adjusted = 1.0;      // 1 unless spl is tested
  int direction = 0;
};
// Holm-Bonferroni over all 2 x comparisons.size() tests (success and smoothness of each), one
// more per comparison with the heading measure and one more with spl (then a verdict weighs
// every tested measure alike).
std::vector<Verdict> judge(const std::vector<PairedComparison>& comparisons, double alpha,
                           bool heading_smoothness = false, bool spl = false);

std::string significance_markdown(const std::vector<TrialResult>& trials, const SignificanceConfig& config);

}  // namespace sfgm
