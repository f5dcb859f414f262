#pragma once
// Trial results made by hand for the report's statistics tests: only what the paired tests read.
#include <string>

#include "core/learn/evaluation.hpp"

namespace sfgm::test {

inline TrialResult trial(const std::string& scenario, const std::string& method, int index, int sudden_turns,
                         bool success) {
  TrialResult t;
  t.scenario = scenario;
  t.method = method;
  t.trial = index;
  t.metrics.smoothness = sudden_turns;
  t.metrics.success = success;
  return t;
}

}  // namespace sfgm::test
