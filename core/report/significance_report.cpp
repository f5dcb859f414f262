#include "core/report/significance_report.hpp"

#include <algorithm>
#include <cstdio>
#include <map>
#include <sstream>

#include "core/base/text_format.hpp"
#include "core/io/text_escape.hpp"
#include "core/learn/statistics.hpp"
#include "core/report/headroom.hpp"

namespace sfgm {
namespace {

std::string p_text(double p) {
  if (p < 1e-4) return "<0.0001";
  return fixed_decimals(p, 4);
}

std::string verdict_text(int direction) { return direction > 0 ? "**better**" : direction < 0 ? "**worse**" : "-"; }

int direction_of(bool success_better, bool success_worse, bool smooth_better, bool smooth_worse,
                 bool heading_better = false, bool heading_worse = false) {
  const bool better = success_better || smooth_better || heading_better;
  const bool worse = success_worse || smooth_worse || heading_worse;
  return better && !worse ? 1 : worse && !better ? -1 : 0;
}

std::vector<std::string> scenario_order(const std::vector<TrialResult>& trials) {
  std::vector<std::string> order;
  for (const TrialResult& t : trials)
    if (std::find(order.begin(), order.end(), t.scenario) == order.end()) order.push_back(t.scenario);
  return order;
}

struct Rates {  // one method on one scenario
  double success_percent = 0.0, smoothness_mean = 0.0, heading_mean_deg = 0.0;
  bool present = false;
};
Rates rates_of(const std::vector<TrialResult>& trials, const std::string& scenario, const std::string& method) {
  Rates r;
  int n = 0;
  for (const TrialResult& t : trials)
    if (t.scenario == scenario && t.method == method) {
      ++n;
      r.success_percent += t.metrics.success ? 1.0 : 0.0;
      r.smoothness_mean += t.metrics.smoothness;
      r.heading_mean_deg += t.metrics.heading_change_mean_deg;
    }
  if (n == 0) return r;
  r.present = true;
  r.success_percent *= 100.0 / n;
  r.smoothness_mean /= n;
  r.heading_mean_deg /= n;
  return r;
}

std::string baseline_label(const std::string& baseline, const PolicyUnderTest& p) {
  return markdown_cell(baseline == p.tuned_method ? p.tuned_label : baseline);
}

std::string interval_text(const MeanInterval& m, int decimals = 2) {
  return fixed_decimals(m.mean, decimals) + " [" + fixed_decimals(m.low(), decimals) + ", " +
         fixed_decimals(m.high(), decimals) + "]";
}

void per_policy_section(std::ostringstream& o, const std::vector<TrialResult>& trials, const SignificanceConfig& config,
                        const PolicyUnderTest& policy) {
  SignificanceConfig one = config;
  one.policies = {policy};
  const std::vector<PairedComparison> c = policy_comparisons(trials, one);
  if (c.empty()) return;
  const bool heading = config.heading_smoothness;
  const std::vector<Verdict> v = judge(c, config.alpha, heading);
  o << "\n### " << markdown_cell(policy.method) << "\n\n"
    << "Holm-Bonferroni over m = " << (heading ? 3 : 2) * c.size() << " tests (" << c.size()
    << (heading ? " comparisons x success, smoothness and heading change" : " comparisons x success and smoothness")
    << "), family-wise alpha = " << fixed_decimals(config.alpha) << ".\n\n"
    << "| scenario | against | success: only policy / only baseline | McNemar p | adjusted | smoothness difference "
       "[95 % CI] | t p | adjusted | "
    << (heading ? "heading change difference (deg) [95 % CI] | t p | adjusted | verdict "
                  "|\n|---|---|---|---|---|---|---|---|---|"
                  "---|---|---|\n"
                : "verdict |\n|---|---|---|---|---|---|---|---|---|\n");
  for (std::size_t i = 0; i < c.size(); ++i) {
    const PairedComparison& p = c[i];
    o << "| " << markdown_cell(p.scenario) << " | " << baseline_label(p.baseline, policy) << " | " << p.only_method
      << " / " << p.only_baseline << " | " << p_text(p.success_mcnemar_p) << " | " << p_text(v[i].success_p_adjusted)
      << " | " << fixed_decimals(p.smoothness_difference_mean) << " ["
      << fixed_decimals(p.smoothness_difference_mean - p.smoothness_difference_ci95) << ", "
      << fixed_decimals(p.smoothness_difference_mean + p.smoothness_difference_ci95) << "] | "
      << p_text(p.smoothness_difference_p) << " | " << p_text(v[i].smoothness_p_adjusted) << " | ";
    if (heading)
      o << fixed_decimals(p.heading_difference_mean) << " ["
        << fixed_decimals(p.heading_difference_mean - p.heading_difference_ci95) << ", "
        << fixed_decimals(p.heading_difference_mean + p.heading_difference_ci95) << "] | "
        << p_text(p.heading_difference_p) << " | " << p_text(v[i].heading_p_adjusted) << " | ";
    o << verdict_text(v[i].direction) << " |\n";
  }
  // The target: better than the mid levels AND the tuned levels on a scenario, worse on none.
  std::map<std::string, std::map<std::string, int>> by_scenario;
  for (std::size_t i = 0; i < c.size(); ++i) by_scenario[c[i].scenario][c[i].baseline] = v[i].direction;
  int both = 0, worse = 0;
  for (const auto& [scenario, d] : by_scenario) {
    const auto mid = d.find("fixed-mid");
    const auto tuned = policy.tuned_method.empty() ? d.end() : d.find(policy.tuned_method);
    if (mid != d.end() && tuned != d.end() && mid->second > 0 && tuned->second > 0) ++both;
    for (const auto& [baseline, direction] : d) worse += direction < 0 ? 1 : 0;
  }
  o << "\nBetter than both fixed-mid and its tuned-fixed on " << both << " of " << by_scenario.size()
    << " scenarios; significantly worse in " << worse << " comparisons.\n";
  if (!policy.tuned_method.empty())
    o << headroom_markdown(policy_headroom(trials, config, policy), policy, config.alpha);
}

void across_seeds_section(std::ostringstream& o, const std::vector<TrialResult>& trials,
                          const SignificanceConfig& config) {
  const std::vector<std::string> scenarios = scenario_order(trials);
  o << "\n## Across training seeds (" << config.policies.size() << " seeds)\n\n"
    << "Per seed: success % / mean smoothness of the policy and of the fixed levels tuned for that seed.\n\n"
    << "| scenario | seed | ql-sfgm success % | ql-sfgm smoothness | tuned success % | tuned smoothness |\n"
       "|---|---|---|---|---|---|\n";
  for (const std::string& s : scenarios)
    for (const PolicyUnderTest& p : config.policies) {
      const Rates q = rates_of(trials, s, p.method), t = rates_of(trials, s, p.tuned_method);
      o << "| " << markdown_cell(s) << " | " << p.seed << " | " << fixed_decimals(q.success_percent, 1) << " | "
        << fixed_decimals(q.smoothness_mean) << " | " << (t.present ? fixed_decimals(t.success_percent, 1) : "-")
        << " | " << (t.present ? fixed_decimals(t.smoothness_mean) : "-") << " |\n";
    }

  o << "\nMean over seeds with its 95 % Student-t interval (n = " << config.policies.size() << " seeds, "
    << config.policies.size() - 1
    << " degrees of freedom); the shared baselines do not depend on the "
       "training seed.\n\n| scenario | method | success % | smoothness |\n|---|---|---|---|\n";
  for (const std::string& s : scenarios) {
    std::vector<double> qs, qm, ts, tm;
    for (const PolicyUnderTest& p : config.policies) {
      const Rates q = rates_of(trials, s, p.method), t = rates_of(trials, s, p.tuned_method);
      qs.push_back(q.success_percent);
      qm.push_back(q.smoothness_mean);
      if (t.present) ts.push_back(t.success_percent), tm.push_back(t.smoothness_mean);
    }
    o << "| " << markdown_cell(s) << " | ql-sfgm | " << interval_text(mean_interval(qs), 1) << " | "
      << interval_text(mean_interval(qm)) << " |\n";
    if (!ts.empty())
      o << "| " << markdown_cell(s) << " | tuned-fixed | " << interval_text(mean_interval(ts), 1) << " | "
        << interval_text(mean_interval(tm)) << " |\n";
    for (const std::string& b : config.shared_baselines) {
      const Rates r = rates_of(trials, s, b);
      if (r.present)
        o << "| " << markdown_cell(s) << " | " << markdown_cell(b) << " | " << fixed_decimals(r.success_percent, 1)
          << " | " << fixed_decimals(r.smoothness_mean) << " |\n";
    }
  }

  // The seed is the unit: per seed, the policy's rate minus the baseline's on the same trials.
  struct Row {
    std::string scenario, baseline;
    MeanInterval success, smoothness, heading;
  };
  const bool heading = config.heading_smoothness;
  std::vector<Row> rows;
  std::vector<std::string> baselines = config.shared_baselines;
  baselines.push_back("tuned-fixed");
  for (const std::string& s : scenarios)
    for (const std::string& b : baselines) {
      Row r{s, b, {}, {}, {}};
      std::vector<double> ds, dm, dh;
      for (const PolicyUnderTest& p : config.policies) {
        const std::string against = b == "tuned-fixed" ? p.tuned_method : b;
        const Rates q = rates_of(trials, s, p.method), x = rates_of(trials, s, against);
        if (!q.present || !x.present) continue;
        ds.push_back(q.success_percent - x.success_percent);
        dm.push_back(q.smoothness_mean - x.smoothness_mean);
        dh.push_back(q.heading_mean_deg - x.heading_mean_deg);
      }
      if (ds.size() < 2) continue;
      r.success = mean_interval(ds);
      r.smoothness = mean_interval(dm);
      r.heading = mean_interval(dh);
      rows.push_back(r);
    }
  if (rows.empty()) return;
  const std::size_t k = heading ? 3 : 2;  // tests per comparison
  std::vector<double> p;
  for (const Row& r : rows) {
    p.push_back(r.success.p_value), p.push_back(r.smoothness.p_value);
    if (heading) p.push_back(r.heading.p_value);
  }
  const std::vector<double> adjusted = holm_adjusted(p);
  o << "\nDifference policy minus baseline per seed, mean over seeds [95 % t interval], one-sample t test of 0; "
       "Holm-Bonferroni over m = "
    << p.size() << " tests (" << rows.size()
    << (heading ? " comparisons x success, smoothness and heading change" : " comparisons x success and smoothness")
    << "), family-wise alpha = " << fixed_decimals(config.alpha) << ".\n\n"
    << "| scenario | against | success difference (points) | p | adjusted | smoothness difference | p | adjusted | "
    << (heading ? "heading change difference (deg) | p | adjusted | verdict "
                  "|\n|---|---|---|---|---|---|---|---|---|---|---|"
                  "---|\n"
                : "verdict |\n|---|---|---|---|---|---|---|---|---|\n");
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const Row& r = rows[i];
    const double as = adjusted[k * i], am = adjusted[k * i + 1], ah = heading ? adjusted[k * i + 2] : 1.0;
    const int d = direction_of(as < config.alpha && r.success.mean > 0, as < config.alpha && r.success.mean < 0,
                               am < config.alpha && r.smoothness.mean < 0, am < config.alpha && r.smoothness.mean > 0,
                               ah < config.alpha && r.heading.mean < 0, ah < config.alpha && r.heading.mean > 0);
    o << "| " << markdown_cell(r.scenario) << " | " << markdown_cell(r.baseline) << " | " << interval_text(r.success, 1)
      << " | " << p_text(r.success.p_value) << " | " << p_text(as) << " | " << interval_text(r.smoothness) << " | "
      << p_text(r.smoothness.p_value) << " | " << p_text(am) << " | ";
    if (heading) o << interval_text(r.heading) << " | " << p_text(r.heading.p_value) << " | " << p_text(ah) << " | ";
    o << verdict_text(d) << " |\n";
  }
}

}  // namespace

std::vector<std::string> baselines_of(const SignificanceConfig& config, const PolicyUnderTest& policy) {
  std::vector<std::string> baselines = config.shared_baselines;
  if (!policy.tuned_method.empty())
    baselines.insert(baselines.begin() + std::min<std::size_t>(1, baselines.size()), policy.tuned_method);
  return baselines;
}

std::vector<PairedComparison> policy_comparisons(const std::vector<TrialResult>& trials,
                                                 const SignificanceConfig& config) {
  std::vector<PairedComparison> out;
  for (const PolicyUnderTest& p : config.policies) {
    std::vector<PairedComparison> mine;
    for (const std::string& b : baselines_of(config, p)) {
      const std::vector<PairedComparison> c = compare_paired(trials, p.method, b);
      mine.insert(mine.end(), c.begin(), c.end());
    }
    // Scenario by scenario, the baselines in their order.
    const std::vector<std::string> order = scenario_order(trials);
    std::stable_sort(mine.begin(), mine.end(), [&](const PairedComparison& a, const PairedComparison& b) {
      return std::find(order.begin(), order.end(), a.scenario) < std::find(order.begin(), order.end(), b.scenario);
    });
    out.insert(out.end(), mine.begin(), mine.end());
  }
  return out;
}

std::vector<Verdict> judge(const std::vector<PairedComparison>& c, double alpha, bool heading_smoothness) {
  const std::size_t k = heading_smoothness ? 3 : 2;  // tests per comparison
  std::vector<double> p;
  for (const PairedComparison& x : c) {
    p.push_back(x.success_mcnemar_p), p.push_back(x.smoothness_difference_p);
    if (heading_smoothness) p.push_back(x.heading_difference_p);
  }
  const std::vector<double> adjusted = holm_adjusted(p);
  std::vector<Verdict> out(c.size());
  for (std::size_t i = 0; i < c.size(); ++i) {
    Verdict& v = out[i];
    v.success_p_adjusted = adjusted[k * i];
    v.smoothness_p_adjusted = adjusted[k * i + 1];
    if (heading_smoothness) v.heading_p_adjusted = adjusted[k * i + 2];
    const bool s = v.success_p_adjusted < alpha, m = v.smoothness_p_adjusted < alpha;
    const bool h = v.heading_p_adjusted < alpha;
    v.direction = direction_of(s && c[i].only_method > c[i].only_baseline, s && c[i].only_method < c[i].only_baseline,
                               m && c[i].smoothness_difference_mean < 0, m && c[i].smoothness_difference_mean > 0,
                               h && c[i].heading_difference_mean < 0, h && c[i].heading_difference_mean > 0);
  }
  return out;
}

std::string significance_markdown(const std::vector<TrialResult>& trials, const SignificanceConfig& config) {
  std::ostringstream o;
  o << "\n## Significance (same trials, corrected for multiple comparisons)\n\n"
       "Success: exact two-sided McNemar test on the trials only one of the two methods completes "
       "(binomial with p = 1/2 on the discordant pairs). Smoothness: paired Student-t test and 95 % interval of "
       "the per-trial difference (negative: the policy makes fewer sudden turns). Verdict after Holm-Bonferroni: "
       "better / worse at the family-wise level, '-' otherwise. One family per policy.\n";
  for (const PolicyUnderTest& p : config.policies) per_policy_section(o, trials, config, p);
  if (config.policies.size() >= 2) across_seeds_section(o, trials, config);
  return o.str();
}

}  // namespace sfgm
