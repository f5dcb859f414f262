#pragma once
// The file name a Save as dialog proposes for a scenario: the file it came from, else its name
// made a file name ("T junction (office)" -> "T_junction_office.json"). Headless.
#include <string>

#include "core/base/scenario.hpp"

namespace sfgm::editor {

// `path`: the scenario's file ("" when it has none). Returns a path: `path` itself when set,
// else a bare file name in the directory the dialog opens in.
std::string proposed_scenario_file(const Scenario& scenario, const std::string& path);

}  // namespace sfgm::editor
