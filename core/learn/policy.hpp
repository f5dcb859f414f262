#pragma once
// A trained policy in memory: the training configuration, seed, scenarios, progress, the tuned
// baseline and the learner's tables; what a policy file holds (core/io/policy_io.hpp writes
// and reads it) and what resuming a training needs.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/base/scenario.hpp"
#include "core/learn/evaluation.hpp"
#include "core/learn/trainer.hpp"

namespace sfgm {

struct ScenarioRef {
  std::string name;
  std::uint64_t fingerprint = 0;  // scenario_fingerprint
  bool operator==(const ScenarioRef& o) const { return name == o.name && fingerprint == o.fingerprint; }
};

struct Policy {
  TrainingConfig config;
  std::uint64_t seed = 0;
  std::vector<ScenarioRef> scenarios;
  std::vector<EpisodeSummary> history;  // training progress: history.size() episodes done
  std::optional<TunedLevels> tuned_baseline;
  QLearner learner;
};

// Names and fingerprints of `scenarios`, in order.
std::vector<ScenarioRef> scenario_refs(const std::vector<Scenario>& scenarios);

Policy policy_from_trainer(const Trainer& trainer);  // copies the trainer's tables
// Rebuilds a trainer that continues `policy` exactly; throws FileError naming `source_name`
// when the scenarios (names and fingerprints, in order) are not those the policy was trained on.
Trainer resume_trainer(Policy policy, std::vector<Scenario> scenarios, const std::string& source_name);

}  // namespace sfgm
