#pragma once
// Loading a scenario for a subcommand: prints every problem and ends the command with status 1
// (ScenarioRejected, which main() turns into the exit status and the Python module into an
// exception carrying the problems).
#include <iostream>
#include <stdexcept>
#include <string>

#include "core/io/scenario_io.hpp"

namespace sfgm::cli {

// A scenario was refused; its problems were already printed. what(): the problems.
struct ScenarioRejected : std::runtime_error {
  using std::runtime_error::runtime_error;
};

inline Scenario load_scenario_or_exit(const std::string& file) {
  try {
    return load_scenario(file);
  } catch (const ScenarioError& e) {
    for (const ScenarioIssue& issue : e.issues()) std::cerr << issue.str() << "\n";
    throw ScenarioRejected(e.what());
  }
}

}  // namespace sfgm::cli
