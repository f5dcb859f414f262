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

struct Rates {  // one method on one scenario
  double success_percent = 0.0, smoothness_mean = 0.0, heading_mean_deg = 0.0, spl_mean = 0.0;
  bool present = false;
};

// The measures tested with a paired t beside success's McNemar test, in the tables' order:
// sudden turns always, the heading change and spl when asked for. `sign` is +1 where a higher
// value is better (spl), -1 where a lower one is.
struct TMeasure {
  const char* column;  // the table's header of its difference
  double PairedComparison::*mean;
  double PairedComparison::*ci95;
  double PairedComparison::*p;
  double Verdict::*adjusted;
  double Rates::*rate;  // its per-method mean on a scenario, for the differences across seeds
  int sign;
  int decimals;
};
std::vector<TMeasure> t_measures(bool heading, bool spl) {
  std::vector<TMeasure> out = {{"smoothness difference", &PairedComparison::smoothness_difference_mean,
                                &PairedComparison::smoothness_difference_ci95,
                                &PairedComparison::smoothness_difference_p, &Verdict::smoothness_p_adjusted,
                                &Rates::smoothness_mean, -1, 2}};
  if (heading)
    out.push_back({"heading change difference (deg)", &PairedComparison::heading_difference_mean,
                   &PairedComparison::heading_difference_ci95, &PairedComparison::heading_difference_p,
                   &Verdict::heading_p_adjusted, &Rates::heading_mean_deg, -1, 2});
  if (spl)
    out.push_back({"spl difference", &PairedComparison::spl_difference_mean, &PairedComparison::spl_difference_ci95,
                   &PairedComparison::spl_difference_p, &Verdict::spl_p_adjusted, &Rates::spl_mean, +1, 3});
  return out;
}
std::vector<TMeasure> t_measures(const SignificanceConfig& config) {
  return t_measures(config.heading_smoothness, config.spl);
}

// "success and smoothness", "success, smoothness and spl", ...
std::string measures_text(const std::vector<TMeasure>& t) {
  std::vector<std::string> names = {"success"};
  for (const TMeasure& m : t) {
    const std::string c = m.column;
    names.push_back(c.substr(0, c.find(" difference")));
  }
  std::string out;
  for (std::size_t i = 0; i < names.size(); ++i)
    out += (i == 0 ? "" : i + 1 == names.size() ? " and " : ", ") + names[i];
  return out;
}

// +1 better in some measure and worse in none, -1 the reverse, 0 otherwise; each entry of
// `effects` is +1 (significantly better), -1 (significantly worse) or 0.
int direction_of(const std::vector<int>& effects) {
  const bool better = std::find(effects.begin(), effects.end(), 1) != effects.end();
  const bool worse = std::find(effects.begin(), effects.end(), -1) != effects.end();
  return better && !worse ? 1 : worse && !better ? -1 : 0;
}
int effect_of(double adjusted_p, double alpha, double signed_difference) {
  if (!(adjusted_p < alpha)) return 0;
  return signed_difference > 0 ? 1 : signed_difference < 0 ? -1 : 0;
}

// Holm-Bonferroni over every test of a table, given and returned row by row (a row's success
// test, then its t measures' in t_measures's order).
std::vector<std::vector<double>> holm_by_row(const std::vector<std::vector<double>>& p) {
  std::vector<double> flat;
  for (const std::vector<double>& row : p) flat.insert(flat.end(), row.begin(), row.end());
  const std::vector<double> adjusted = holm_adjusted(flat);
  std::vector<std::vector<double>> out;
  auto at = adjusted.begin();
  for (const std::vector<double>& row : p) {
    out.emplace_back(at, at + static_cast<std::ptrdiff_t>(row.size()));
    at += static_cast<std::ptrdiff_t>(row.size());
  }
  return out;
}

// The header's columns after a table's five leading ones: each t measure's difference (its
// name, then `interval`), its p (`p_name`) and adjusted p, then the verdict; and the separator row.
void t_measure_header(std::ostringstream& o, const std::vector<TMeasure>& t, const char* interval, const char* p_name) {
  for (const TMeasure& m : t) o << m.column << interval << " | " << p_name << " | adjusted | ";
  o << "verdict |\n|---|---|---|---|---|";
  for (std::size_t k = 0; k < t.size(); ++k) o << "---|---|---|";
  o << "---|\n";
}

std::vector<std::string> scenario_order(const std::vector<TrialResult>& trials) {
  std::vector<std::string> order;
  for (const TrialResult& t : trials)
    if (std::find(order.begin(), order.end(), t.scenario) == order.end()) order.push_back(t.scenario);
  return order;
}

Rates rates_of(const std::vector<TrialResult>& trials, const std::string& scenario, const std::string& method) {
  Rates r;
  int n = 0;
  for (const TrialResult& t : trials)
    if (t.scenario == scenario && t.method == method) {
      ++n;
      r.success_percent += t.metrics.success ? 1.0 : 0.0;
      r.smoothness_mean += t.metrics.smoothness;
      r.heading_mean_deg += t.metrics.heading_change_mean_deg;
      r.spl_mean += t.metrics.spl;
    }
  if (n == 0) return r;
  r.present = true;
  r.success_percent *= 100.0 / n;
  r.smoothness_mean /= n;
  r.heading_mean_deg /= n;
  r.spl_mean /= n;
  return r;
}

std::string baseline_label(const std::string& baseline, const PolicyUnderTest& p) {
  return markdown_cell(baseline == p.tuned_method ? p.tuned_label : baseline);
}

std::string interval_text(double mean, double half_width, int decimals) {
  return fixed_decimals(mean, decimals) + " [" + fixed_decimals(mean - half_width, decimals) + ", " +
         fixed_decimals(mean + half_width, decimals) + "]";
}
std::string interval_text(const MeanInterval& m, int decimals = 2) {
  return interval_text(m.mean, m.half_width, decimals);
}

void per_policy_section(std::ostringstream& o, const std::vector<TrialResult>& trials, const SignificanceConfig& config,
                        const PolicyUnderTest& policy) {
  SignificanceConfig one = config;
  one.policies = {policy};
  const std::vector<PairedComparison> c = policy_comparisons(trials, one);
  if (c.empty()) return;
  const std::vector<TMeasure> t = t_measures(config);
  const std::vector<Verdict> v = judge(c, config.alpha, config.heading_smoothness, config.spl);
  o << "\n### " << markdown_cell(policy.method) << "\n\n"
    << "Holm-Bonferroni over m = " << (1 + t.size()) * c.size() << " tests (" << c.size() << " comparisons x "
    << measures_text(t) << "), family-wise alpha = " << fixed_decimals(config.alpha) << ".\n\n"
    << "| scenario | against | success: only policy / only baseline | McNemar p | adjusted | ";
  t_measure_header(o, t, " [95 % CI]", "t p");
  for (std::size_t i = 0; i < c.size(); ++i) {
    const PairedComparison& p = c[i];
    o << "| " << markdown_cell(p.scenario) << " | " << baseline_label(p.baseline, policy) << " | " << p.only_method
      << " / " << p.only_baseline << " | " << p_text(p.success_mcnemar_p) << " | " << p_text(v[i].success_p_adjusted)
      << " | ";
    for (const TMeasure& m : t)
      o << interval_text(p.*m.mean, p.*m.ci95, m.decimals) << " | " << p_text(p.*m.p) << " | "
        << p_text(v[i].*m.adjusted) << " | ";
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

// The seed is the unit: per seed, the policy's rate minus the baseline's on the same trials;
// the mean over seeds, its t interval and a one-sample t test of 0, Holm over the table.
void seed_difference_table(std::ostringstream& o, const std::vector<TrialResult>& trials,
                           const SignificanceConfig& config, const std::vector<std::string>& scenarios) {
  struct Row {
    std::string scenario, baseline;
    MeanInterval success;
    std::vector<MeanInterval> t;  // by t_measures' order
  };
  const std::vector<TMeasure> t = t_measures(config);
  std::vector<Row> rows;
  std::vector<std::string> baselines = config.shared_baselines;
  baselines.push_back("tuned-fixed");
  for (const std::string& s : scenarios)
    for (const std::string& b : baselines) {
      std::vector<double> ds;
      std::vector<std::vector<double>> dt(t.size());
      for (const PolicyUnderTest& p : config.policies) {
        const std::string against = b == "tuned-fixed" ? p.tuned_method : b;
        const Rates q = rates_of(trials, s, p.method), x = rates_of(trials, s, against);
        if (!q.present || !x.present) continue;
        ds.push_back(q.success_percent - x.success_percent);
        for (std::size_t k = 0; k < t.size(); ++k) dt[k].push_back(q.*t[k].rate - x.*t[k].rate);
      }
      if (ds.size() < 2) continue;
      Row r{s, b, mean_interval(ds), {}};
      for (const std::vector<double>& d : dt) r.t.push_back(mean_interval(d));
      rows.push_back(r);
    }
  if (rows.empty()) return;
  std::vector<std::vector<double>> p;
  for (const Row& r : rows) {
    p.push_back({r.success.p_value});
    for (const MeanInterval& m : r.t) p.back().push_back(m.p_value);
  }
  const std::vector<std::vector<double>> adjusted = holm_by_row(p);
  o << "\nDifference policy minus baseline per seed, mean over seeds [95 % t interval], one-sample t test of 0; "
       "Holm-Bonferroni over m = "
    << (1 + t.size()) * rows.size() << " tests (" << rows.size() << " comparisons x " << measures_text(t)
    << "), family-wise alpha = " << fixed_decimals(config.alpha) << ".\n\n"
    << "| scenario | against | success difference (points) | p | adjusted | ";
  t_measure_header(o, t, "", "p");
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const Row& r = rows[i];
    std::vector<int> effects = {effect_of(adjusted[i][0], config.alpha, r.success.mean)};
    o << "| " << markdown_cell(r.scenario) << " | " << markdown_cell(r.baseline) << " | " << interval_text(r.success, 1)
      << " | " << p_text(r.success.p_value) << " | " << p_text(adjusted[i][0]) << " | ";
    for (std::size_t j = 0; j < t.size(); ++j) {
      const double a = adjusted[i][1 + j];
      effects.push_back(effect_of(a, config.alpha, t[j].sign * r.t[j].mean));
      o << interval_text(r.t[j], t[j].decimals) << " | " << p_text(r.t[j].p_value) << " | " << p_text(a) << " | ";
    }
    o << verdict_text(direction_of(effects)) << " |\n";
  }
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

  seed_difference_table(o, trials, config, scenarios);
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

std::vector<Verdict> judge(const std::vector<PairedComparison>& c, double alpha, bool heading_smoothness, bool spl) {
  const std::vector<TMeasure> t = t_measures(heading_smoothness, spl);
  std::vector<std::vector<double>> p;
  for (const PairedComparison& x : c) {
    p.push_back({x.success_mcnemar_p});
    for (const TMeasure& m : t) p.back().push_back(x.*m.p);
  }
  const std::vector<std::vector<double>> adjusted = holm_by_row(p);
  std::vector<Verdict> out(c.size());
  for (std::size_t i = 0; i < c.size(); ++i) {
    Verdict& v = out[i];
    v.success_p_adjusted = adjusted[i][0];
    std::vector<int> effects = {effect_of(v.success_p_adjusted, alpha, c[i].only_method - c[i].only_baseline)};
    for (std::size_t j = 0; j < t.size(); ++j) {
      v.*t[j].adjusted = adjusted[i][1 + j];
      effects.push_back(effect_of(v.*t[j].adjusted, alpha, t[j].sign * (c[i].*t[j].mean)));
    }
    v.direction = direction_of(effects);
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
