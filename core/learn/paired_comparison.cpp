#include "core/learn/paired_comparison.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "core/learn/statistics.hpp"

namespace sfgm {

double student_t95(int degrees) {
  // Table values for 1..30 degrees of freedom; the normal quantile beyond.
  static constexpr double kTable[] = {12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262, 2.228,
                                      2.201,  2.179, 2.160, 2.145, 2.131, 2.120, 2.110, 2.101, 2.093, 2.086,
                                      2.080,  2.074, 2.069, 2.064, 2.060, 2.056, 2.052, 2.048, 2.045, 2.042};
  if (degrees < 1) return 0.0;
  if (degrees <= 30) return kTable[degrees - 1];
  return 1.96;
}

std::vector<PairedComparison> compare_paired(const std::vector<TrialResult>& trials, const std::string& method,
                                             const std::string& baseline) {
  std::vector<std::string> order;
  for (const TrialResult& t : trials)
    if (std::find(order.begin(), order.end(), t.scenario) == order.end()) order.push_back(t.scenario);

  std::vector<PairedComparison> out;
  for (const std::string& scenario : order) {
    std::map<int, const TrialResult*> a, b;
    for (const TrialResult& t : trials) {
      if (t.scenario != scenario) continue;
      if (t.method == method) a[t.trial] = &t;
      if (t.method == baseline) b[t.trial] = &t;
    }
    PairedComparison c;
    c.scenario = scenario;
    c.method = method;
    c.baseline = baseline;
    std::vector<double> differences, heading_differences, spl_differences;
    for (const auto& [trial, x] : a) {
      const auto y = b.find(trial);
      if (y == b.end()) continue;
      const int dx = x->metrics.smoothness, dy = y->second->metrics.smoothness;
      differences.push_back(static_cast<double>(dx - dy));
      heading_differences.push_back(x->metrics.heading_change_mean_deg - y->second->metrics.heading_change_mean_deg);
      spl_differences.push_back(x->metrics.spl - y->second->metrics.spl);
      c.smoother += dx < dy;
      c.equal += dx == dy;
      c.rougher += dx > dy;
      const bool sx = x->metrics.success, sy = y->second->metrics.success;
      c.both_succeed += sx && sy;
      c.only_method += sx && !sy;
      c.only_baseline += !sx && sy;
      c.neither += !sx && !sy;
    }
    c.pairs = static_cast<int>(differences.size());
    if (c.pairs == 0) continue;
    const MeanInterval d = mean_interval(differences);
    c.smoothness_difference_mean = d.mean;
    c.smoothness_difference_ci95 = d.half_width;
    c.smoothness_difference_p = d.p_value;
    const MeanInterval h = mean_interval(heading_differences);
    c.heading_difference_mean = h.mean;
    c.heading_difference_ci95 = h.half_width;
    c.heading_difference_p = h.p_value;
    const MeanInterval l = mean_interval(spl_differences);
    c.spl_difference_mean = l.mean;
    c.spl_difference_ci95 = l.half_width;
    c.spl_difference_p = l.p_value;
    c.success_mcnemar_p = mcnemar_exact_p(c.only_method, c.only_baseline);
    out.push_back(c);
  }
  return out;
}

}  // namespace sfgm
