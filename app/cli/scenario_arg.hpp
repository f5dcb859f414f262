#pragma once
// Loading a scenario for a subcommand: prints every problem and exits non-zero.
#include <cstdlib>
#include <iostream>
#include <string>

#include "core/io/scenario_io.hpp"

namespace sfgm::cli {

inline Scenario load_scenario_or_exit(const std::string& file) {
  try {
    return load_scenario(file);
  } catch (const FileError& e) {
    for (const ScenarioIssue& issue : e.issues()) std::cerr << issue.str() << "\n";
    std::exit(1);
  }
}

}  // namespace sfgm::cli
