#include "core/report/tier_report.hpp"

#include <algorithm>
#include <sstream>

#include "core/base/text_format.hpp"
#include "core/io/text_escape.hpp"
#include "core/learn/statistics.hpp"
#include "core/report/family_summary.hpp"
#include "core/report/headroom.hpp"
#include "core/report/scenario_density.hpp"

namespace sfgm {
namespace {

// One row per (family, method) of a tier's pooled trials, in first-seen order.
std::string tier_table(const std::vector<TrialResult>& pooled) {
  std::ostringstream o;
  o << "| family | method | trials | success % [95 % Wilson] | spl [95 % t] | time ratio | min TTC (s) | near "
       "misses | people's extra time (s) | give ways | partner max lag (m) | wait (s) | smoothness |\n"
       "|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const MethodSummary& m : summarise(pooled)) {
    std::vector<double> spl;
    for (const TrialResult& t : pooled)
      if (t.scenario == m.scenario && t.method == m.method) spl.push_back(t.metrics.spl);
    const Proportion p = wilson_interval(m.successes, m.trials);
    const MeanInterval s = mean_interval(spl);
    o << "| " << markdown_cell(m.scenario) << " | " << markdown_cell(m.method) << " | " << m.trials << " | "
      << fixed_decimals(m.success_percent, 1) << " [" << fixed_decimals(100.0 * p.low, 1) << ", "
      << fixed_decimals(100.0 * p.high, 1) << "] | " << fixed_decimals(s.mean, 3) << " [" << fixed_decimals(s.low(), 3)
      << ", " << fixed_decimals(s.high(), 3) << "] | "
      << (m.successes ? fixed_decimals(m.time_ratio_mean) : std::string("-")) << " | "
      << fixed_decimals(m.min_ttc_mean_s) << " | " << fixed_decimals(m.near_misses_mean) << " | "
      << fixed_decimals(m.ped_extra_time_mean_s) << " | " << fixed_decimals(m.give_ways_mean) << " | "
      << fixed_decimals(m.partner_max_lag_mean_m) << " | " << fixed_decimals(m.wait_time_mean_s) << " | "
      << fixed_decimals(m.smoothness_mean) << " |\n";
  }
  return o.str();
}

std::string density_line(const std::map<std::string, ScenarioTag>& tags, const std::string& tier) {
  double lo = 1e300, hi = 0.0, sum = 0.0;
  int n = 0;
  for (const auto& [name, tag] : tags) {
    if (tag.tier != tier) continue;
    lo = std::min(lo, tag.density_per_m2);
    hi = std::max(hi, tag.density_per_m2);
    sum += tag.density_per_m2;
    ++n;
  }
  if (n == 0) return "";
  return std::to_string(n) + (n == 1 ? " scenario" : " scenarios") + ", crowd density " + fixed_decimals(sum / n, 3) +
         " people per m^2 of free floor (" + fixed_decimals(lo, 3) + "-" + fixed_decimals(hi, 3) + ")";
}

std::vector<TrialResult> trials_of_tier(const std::vector<TrialResult>& trials,
                                        const std::map<std::string, ScenarioTag>& tags, const std::string& tier) {
  std::vector<TrialResult> own;
  for (const TrialResult& t : trials) {
    const auto at = tags.find(t.scenario);
    if (at != tags.end() && at->second.tier == tier) own.push_back(t);
  }
  return own;
}

}  // namespace

std::map<std::string, ScenarioTag> scenario_tags(const std::vector<Scenario>& scenarios) {
  std::map<std::string, ScenarioTag> out;
  for (const Scenario& s : scenarios) out[s.name] = {tier_label(s), family_label(s.name), crowd_density_per_m2(s)};
  return out;
}

std::vector<std::string> tier_order(const std::map<std::string, ScenarioTag>& tags) {
  std::vector<std::string> names;
  for (const auto& [name, tag] : tags) names.push_back(tag.tier);
  return ordered_tiers(names);
}

std::string tiers_markdown(const std::vector<TrialResult>& trials, const std::map<std::string, ScenarioTag>& tags,
                           int trials_per_scenario, const SignificanceConfig& significance) {
  std::ostringstream o;
  o << "# Results per tier and family\n\n"
       "A scenario's tier is its \"tier\" key (scenario format 3; none, as in every version 1 and 2 file, counts as "
       "easy), its family the generator's family in its name (a hand-made scenario is its own family). Each "
       "family's trials are pooled within its tier. Success: % of trials with its 95 % Wilson interval; spl: mean "
       "with its 95 % Student-t interval; the other measures are means over all trials (time ratio over the "
       "successful ones), defined in docs/RECORDING.md, \"Metrics\". Each tier's headroom uses report.md's tests "
       "(exact McNemar, paired t, Holm-Bonferroni) with each family as one scenario. The figure `density.svg` shows "
       "success and spl against the crowd density.\n";
  for (const std::string& tier : tier_order(tags)) {
    const std::vector<TrialResult> pooled = pool_by_family(trials_of_tier(trials, tags, tier), trials_per_scenario);
    o << "\n## Tier " << markdown_cell(tier) << "\n\n" << density_line(tags, tier) << ".\n\n" << tier_table(pooled);
    for (const PolicyUnderTest& policy : significance.policies) {
      o << "\n### Headroom of the " << markdown_cell(tier) << " tier against " << markdown_cell(policy.method)
        << "'s baselines\n\nEach family's trials of this tier pooled: a 'scenario' below is a family.\n";
      o << headroom_markdown(policy_headroom(pooled, significance, policy), policy, significance.alpha);
    }
  }
  return o.str();
}

std::string tier_significance_markdown(const std::vector<TrialResult>& trials,
                                       const std::map<std::string, ScenarioTag>& tags, int trials_per_scenario,
                                       const SignificanceConfig& significance) {
  std::ostringstream o;
  o << "# Significance per tier and family\n\n"
       "report.md's paired tests once per tier: the trials of that tier only, each family's trials pooled (a "
       "'scenario' below is a family, paired across methods trial by trial as in family-significance.md), and "
       "each tier's tests corrected as their own Holm-Bonferroni family.\n";
  for (const std::string& tier : tier_order(tags)) {
    const std::vector<TrialResult> pooled = pool_by_family(trials_of_tier(trials, tags, tier), trials_per_scenario);
    std::string section = significance_markdown(pooled, significance);
    // One level down: each tier's section sits under its own heading.
    for (std::size_t at = section.find("\n#"); at != std::string::npos; at = section.find("\n#", at + 2))
      section.insert(at + 1, "#");
    o << "\n## Tier " << markdown_cell(tier) << "\n" << section;
  }
  return o.str();
}

}  // namespace sfgm
