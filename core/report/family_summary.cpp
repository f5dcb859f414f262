#include "core/report/family_summary.hpp"

#include <cstdio>
#include <map>

#include "core/gen/scenario_generator.hpp"
#include "core/io/text_escape.hpp"

namespace sfgm {

std::string family_label(const std::string& scenario_name) {
  const std::optional<ScenarioFamily> f = family_of(scenario_name);
  return f ? std::string(family_name(*f)) : scenario_name;
}

std::vector<TrialResult> pool_by_family(const std::vector<TrialResult>& trials, int trials_per_scenario) {
  std::map<std::string, std::map<std::string, int>> position;  // family -> scenario -> k
  std::vector<TrialResult> out;
  out.reserve(trials.size());
  for (const TrialResult& t : trials) {
    const std::string family = family_label(t.scenario);
    auto& scenarios = position[family];
    const int k = scenarios.emplace(t.scenario, static_cast<int>(scenarios.size())).first->second;
    TrialResult r;
    r.scenario = family;
    r.method = t.method;
    r.trial = k * trials_per_scenario + t.trial;
    r.seed = t.seed;
    r.metrics = t.metrics;
    r.outcome = t.outcome;
    out.push_back(std::move(r));
  }
  return out;
}

std::vector<FamilySummary> summarise_families(const std::vector<TrialResult>& trials) {
  std::vector<FamilySummary> out;
  std::vector<double> personal_sum;
  for (const TrialResult& t : trials) {
    const std::optional<ScenarioFamily> f = family_of(t.scenario);
    const std::string family = f ? std::string(family_name(*f)) : t.scenario;
    std::size_t k = 0;
    while (k < out.size() && !(out[k].family == family && out[k].method == t.method)) ++k;
    if (k == out.size()) {
      out.push_back({});
      out.back().family = family;
      out.back().method = t.method;
      personal_sum.push_back(0.0);
    }
    FamilySummary& s = out[k];
    ++s.trials;
    s.successes += t.metrics.success ? 1 : 0;
    s.robot_arrived += t.outcome.robot_arrived ? 1 : 0;
    s.partner_arrived += t.outcome.partner_arrived ? 1 : 0;
    const std::string& cause = t.outcome.failure_cause;
    s.collisions += cause == "collision";
    s.partner_lost += cause == "partner_lost";
    s.left_behind += cause == "left_behind";
    s.deadlocks += cause == "deadlock";
    s.timeouts += cause == "timeout";
    personal_sum[k] += t.outcome.personal_edge_time_s;
  }
  for (std::size_t k = 0; k < out.size(); ++k)
    out[k].personal_edge_time_mean_s = out[k].trials ? personal_sum[k] / out[k].trials : 0.0;
  return out;
}

std::string families_markdown(const std::vector<FamilySummary>& rows) {
  std::string md =
      "| family | method | trials | success % | no collision % | robot arrived | partner arrived | collision | "
      "partner lost | left behind | timeout | deadlock | personal space s |\n"
      "|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  char numbers[256];  // the names go around snprintf, so no name is ever cut short
  for (const FamilySummary& r : rows) {
    std::snprintf(numbers, sizeof numbers, " | %d | %.1f | %.1f | %d | %d | %d | %d | %d | %d | %d | %.2f |\n",
                  r.trials, r.success_percent(), r.collision_free_percent(), r.robot_arrived, r.partner_arrived,
                  r.collisions, r.partner_lost, r.left_behind, r.timeouts, r.deadlocks, r.personal_edge_time_mean_s);
    md += "| " + markdown_cell(r.family) + " | " + markdown_cell(r.method) + numbers;
  }
  return md;
}

}  // namespace sfgm
