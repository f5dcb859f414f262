#pragma once
// `sfgm evaluate --by-tier`: the results grouped by difficulty tier, then family, for each
// method (success with its Wilson interval, spl with its t interval, the benchmark measures),
// each tier's headroom bound with its families pooled, and the density figure's points.
// docs/LEARNING.md, "Tiers".
#include <map>
#include <string>
#include <vector>

#include "core/base/scenario.hpp"
#include "core/base/tier_names.hpp"
#include "core/learn/evaluation.hpp"
#include "core/report/significance_report.hpp"

namespace sfgm {

struct ScenarioTag {
  std::string tier, family;
  double density_per_m2 = 0.0;  // crowd_density_per_m2
};
std::map<std::string, ScenarioTag> scenario_tags(const std::vector<Scenario>& scenarios);

// The tiers in the report's order: easy, medium, hard, stress, then any other name sorted.
std::vector<std::string> tier_order(const std::map<std::string, ScenarioTag>& tags);

std::string tiers_markdown(const std::vector<TrialResult>& trials, const std::map<std::string, ScenarioTag>& tags,
                           int trials_per_scenario, const SignificanceConfig& significance);

// The report's paired tests (significance_report.hpp) once per tier, each on that tier's trials
// with each family pooled as one scenario: the per-tier, per-family verdicts a target such as
// "better on 3 of the hard tier's 7 families" is read from, each tier its own Holm family.
std::string tier_significance_markdown(const std::vector<TrialResult>& trials,
                                       const std::map<std::string, ScenarioTag>& tags, int trials_per_scenario,
                                       const SignificanceConfig& significance);

}  // namespace sfgm
