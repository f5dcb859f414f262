#pragma once
// `sfgm evaluate` per family: success (robot at the goal with the partner arrived), the
// failure causes counted, the edge-to-edge personal-space time.
#include <string>
#include <vector>

#include "core/learn/evaluation.hpp"

namespace sfgm {

struct FamilySummary {
  std::string family, method;
  int trials = 0, successes = 0, robot_arrived = 0, partner_arrived = 0;
  int collisions = 0, partner_lost = 0, left_behind = 0, timeouts = 0, deadlocks = 0;
  double personal_edge_time_mean_s = 0.0;
  double success_percent() const { return trials ? 100.0 * successes / trials : 0.0; }
  double collision_free_percent() const { return trials ? 100.0 * (trials - collisions) / trials : 0.0; }
};

// Grouped by the family in the scenario name ("doorway_004"; hand-made scenarios are their own
// family), then method, in order of first appearance.
std::vector<FamilySummary> summarise_families(const std::vector<TrialResult>& trials);
std::string families_markdown(const std::vector<FamilySummary>& rows);

// The family a scenario's name belongs to ("doorway_004" -> doorway); a hand-made scenario is
// its own family.
std::string family_label(const std::string& scenario_name);
// The trials regrouped by family: trial t of the k-th scenario of a family becomes trial
// k x trials_per_scenario + t of the family (its `scenario` the family's name), so every
// method's trials still pair one to one and the paired tests run per family.
std::vector<TrialResult> pool_by_family(const std::vector<TrialResult>& trials, int trials_per_scenario);

}  // namespace sfgm
