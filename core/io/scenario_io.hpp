#pragma once
// The versioned scenario file ("format": "sfgm-scenario", "version": 1; docs/SCENARIO.md).
// Loading validates everything and reports each problem with the file, the JSON location
// and what is wrong; nothing is silently defaulted. Saving is atomic.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/base/scenario.hpp"
#include "core/io/json_reader.hpp"

namespace sfgm {

// One problem of a scenario: the reader's FileIssue (core/base/file_error.hpp); a refused
// scenario throws FileError carrying them all.
using ScenarioIssue = FileIssue;

Scenario load_scenario(const std::filesystem::path& file);  // throws FileError
Scenario parse_scenario(const std::string& json_text, const std::string& source_name);
// For the editor: like parse_scenario, but a file that reads well and only fails the geometric
// checks is returned (its problems in *geometric_issues) so the user can fix it; syntax and
// structure problems still throw FileError.
Scenario parse_scenario_for_editing(const std::string& json_text, const std::string& source_name,
                                    std::vector<ScenarioIssue>& geometric_issues);
Scenario load_scenario_for_editing(const std::filesystem::path& file, std::vector<ScenarioIssue>& geometric_issues);

// Geometric checks on a well-formed scenario (start inside an obstacle, goal outside the
// bounds, ...). load_scenario runs these too; the editor runs them while editing.
std::vector<ScenarioIssue> check_scenario(const Scenario& scenario, const std::string& source_name);

nlohmann::json scenario_to_json(const Scenario& scenario);
std::string scenario_text(const Scenario& scenario);  // exactly what save_scenario writes
void save_scenario(const Scenario& scenario, const std::filesystem::path& file);

}  // namespace sfgm
