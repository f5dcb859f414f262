#include "core/report/headroom.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <sstream>
#include <utility>

#include "core/base/text_format.hpp"
#include "core/io/text_escape.hpp"
#include "core/learn/statistics.hpp"

namespace sfgm {
namespace {

double best_smoothness_p(int n, int k) {
  if (k == 0 || n < 2) return 1.0;
  if (k == n) return 0.0;
  const double t = std::sqrt(static_cast<double>(k) * (n - 1) / (n - k));
  return 2.0 * (1.0 - student_t_cdf(t, n - 1));
}

// One pass over the trials: each (scenario, method)'s trials, failures and trials with a sudden turn.
struct Tally {
  int trials = 0, failures = 0, with_turns = 0;
};
std::map<std::pair<std::string, std::string>, Tally> tally(const std::vector<TrialResult>& trials) {
  std::map<std::pair<std::string, std::string>, Tally> out;
  for (const TrialResult& t : trials) {
    Tally& x = out[{t.scenario, t.method}];
    ++x.trials;
    x.failures += t.metrics.success ? 0 : 1;
    x.with_turns += t.metrics.smoothness > 0 ? 1 : 0;
  }
  return out;
}

std::string p_cell(double p) { return p < 1e-4 ? "<0.0001" : fixed_decimals(p, 4); }

}  // namespace

Headroom policy_headroom(const std::vector<TrialResult>& trials, const SignificanceConfig& config,
                         const PolicyUnderTest& policy) {
  const std::vector<std::string> baselines = baselines_of(config, policy);
  std::vector<std::string> scenarios;  // the policy's, in first-seen order
  std::set<std::string> seen;
  for (const TrialResult& t : trials)
    if (t.method == policy.method && seen.insert(t.scenario).second) scenarios.push_back(t.scenario);

  Headroom h;
  h.scenarios = static_cast<int>(scenarios.size());
  const auto counts = tally(trials);
  for (const std::string& s : scenarios)
    for (const std::string& b : baselines) {
      const auto at = counts.find({s, b});
      if (at == counts.end()) continue;
      BestCase c{s, b, at->second.trials, at->second.failures, at->second.with_turns};
      c.success_p = mcnemar_exact_p(c.baseline_failures, 0);
      c.smoothness_p = best_smoothness_p(c.trials, c.trials_with_sudden_turns);
      h.cases.push_back(c);
    }

  std::vector<double> p;
  for (const BestCase& c : h.cases) p.push_back(c.success_p), p.push_back(c.smoothness_p);
  const std::vector<double> adjusted = holm_adjusted(p);
  for (std::size_t i = 0; i < h.cases.size(); ++i) {
    h.cases[i].success_p_adjusted = adjusted[2 * i];
    h.cases[i].smoothness_p_adjusted = adjusted[2 * i + 1];
  }
  if (policy.tuned_method.empty()) return h;  // the target needs the tuned set
  for (const std::string& s : scenarios) {
    auto beats = [&](const std::string& baseline, bool corrected) {
      return std::any_of(h.cases.begin(), h.cases.end(), [&](const BestCase& c) {
        return c.scenario == s && c.baseline == baseline &&
               (corrected ? c.better(config.alpha) : c.better_uncorrected(config.alpha));
      });
    };
    if (beats("fixed-mid", true) && beats(policy.tuned_method, true)) h.winnable.push_back(s);
    if (beats("fixed-mid", false) && beats(policy.tuned_method, false)) h.winnable_uncorrected.push_back(s);
  }
  return h;
}

std::string headroom_markdown(const Headroom& h, const PolicyUnderTest& policy, double alpha) {
  std::ostringstream o;
  auto names = [](const std::vector<std::string>& scenarios) {
    std::string text;
    for (const std::string& s : scenarios) text += (text.empty() ? " (" : ", ") + markdown_cell(s);
    return text.empty() ? text : text + ")";
  };
  o << "\n#### Headroom: the best any policy could show on these trials\n\n"
       "A policy that completed every trial, and had one sudden turn fewer than the baseline on every trial where "
       "the baseline has any (the most extreme paired t case), tested as above with Holm-Bonferroni over m = "
    << 2 * h.cases.size()
    << " tests (success and smoothness), could be better than both fixed-mid and its tuned-fixed on **"
    << h.winnable.size() << " of " << h.scenarios << "** scenarios" << names(h.winnable)
    << "; with every test at alpha alone, uncorrected, on " << h.winnable_uncorrected.size()
    << names(h.winnable_uncorrected)
    << ". No policy can do better on these trials in success and sudden turns.\n\n"
       "| scenario | against | trials | baseline failures | trials with sudden turns | best success p | adjusted | "
       "best smoothness p | adjusted |\n|---|---|---|---|---|---|---|---|---|\n";
  for (const BestCase& c : h.cases)
    o << "| " << markdown_cell(c.scenario) << " | "
      << markdown_cell(c.baseline == policy.tuned_method ? policy.tuned_label : c.baseline) << " | " << c.trials
      << " | " << c.baseline_failures << " | " << c.trials_with_sudden_turns << " | " << p_cell(c.success_p) << " | "
      << p_cell(c.success_p_adjusted) << " | " << p_cell(c.smoothness_p) << " | " << p_cell(c.smoothness_p_adjusted)
      << (c.better(alpha) ? " (room)" : "") << " |\n";
  return o.str();
}

}  // namespace sfgm
