#pragma once
// How much room the baselines leave on the trials of an evaluation: the most any policy could
// show against them with the report's own tests (exact McNemar for success, paired t for sudden
// turns, Holm-Bonferroni over the same family). A target such as "better than both fixed-mid and
// the tuned set on 3 scenarios" is out of reach of every policy on those trials when even this
// bound falls short of it. docs/LEARNING.md, "Headroom".
#include <string>
#include <vector>

#include "core/learn/evaluation.hpp"
#include "core/report/significance_report.hpp"

namespace sfgm {

// The smallest p values any policy could reach against one baseline on one scenario, given the
// baseline's trials there: success in every trial gives McNemar(failures, 0); for the paired t
// test the most extreme case is the policy one sudden turn below the baseline on each of the k
// trials where the baseline has any, and level with it elsewhere (the differences' spread is then
// as small as their mean allows): t = sqrt(k (n - 1) / (n - k)); k = n gives p = 0.
struct BestCase {
  std::string scenario, baseline;
  int trials = 0, baseline_failures = 0, trials_with_sudden_turns = 0;
  double success_p = 1.0, smoothness_p = 1.0;
  double success_p_adjusted = 1.0, smoothness_p_adjusted = 1.0;  // Holm over all best cases
  bool better(double alpha) const { return success_p_adjusted < alpha || smoothness_p_adjusted < alpha; }
  bool better_uncorrected(double alpha) const { return success_p < alpha || smoothness_p < alpha; }
};

struct Headroom {
  std::vector<BestCase> cases;        // scenario by scenario, the baselines in the report's order
  std::vector<std::string> winnable;  // scenarios where the bound beats fixed-mid and the tuned set
  // The same without the Holm correction (each test at alpha alone): a looser reading of a target.
  std::vector<std::string> winnable_uncorrected;
  int scenarios = 0;
};

// For `policy` with the config's shared baselines and its own tuned baseline, over the same
// m = 2 x comparisons tests as the report's verdicts on success and smoothness.
Headroom policy_headroom(const std::vector<TrialResult>& trials, const SignificanceConfig& config,
                         const PolicyUnderTest& policy);

std::string headroom_markdown(const Headroom& headroom, const PolicyUnderTest& policy, double alpha);

}  // namespace sfgm
