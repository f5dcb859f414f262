#include "core/learn/policy.hpp"

#include "core/base/file_error.hpp"
#include "core/base/fnv1a.hpp"

namespace sfgm {

std::vector<ScenarioRef> scenario_refs(const std::vector<Scenario>& scenarios) {
  std::vector<ScenarioRef> refs;
  for (const Scenario& s : scenarios) refs.push_back({s.name, scenario_fingerprint(s)});
  return refs;
}

Policy policy_from_trainer(const Trainer& trainer) {
  return Policy{trainer.config(),  trainer.seed(), scenario_refs(trainer.scenarios()),
                trainer.history(), std::nullopt,   trainer.learner()};
}

Trainer resume_trainer(Policy policy, std::vector<Scenario> scenarios, const std::string& source_name) {
  const std::vector<ScenarioRef> given = scenario_refs(scenarios);
  if (given != policy.scenarios) {
    std::string what = "trained on scenarios [";
    for (std::size_t i = 0; i < policy.scenarios.size(); ++i)
      what += (i ? ", " : "") + policy.scenarios[i].name + " #" + hex64(policy.scenarios[i].fingerprint).substr(0, 8);
    what += "] but given [";
    for (std::size_t i = 0; i < given.size(); ++i)
      what += (i ? ", " : "") + given[i].name + " #" + hex64(given[i].fingerprint).substr(0, 8);
    throw FileError(source_name, what + "]: resume needs the same scenario files in the same order");
  }
  return Trainer(std::move(scenarios), policy.config, policy.seed, std::move(policy.learner),
                 std::move(policy.history));
}

}  // namespace sfgm
