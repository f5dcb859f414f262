#pragma once
// The versioned scenario file ("format": "sfgm-scenario", "version": 1; docs/SCENARIO.md).
// Loading validates everything and reports each problem with the file, the JSON location
// and what is wrong; nothing is silently defaulted. Saving is atomic.
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/base/scenario.hpp"

namespace sfgm {

struct ScenarioIssue {
  std::string file;      // as given by the caller
  std::string location;  // "line 12, column 5" or a JSON pointer such as "/people/1/speed_mps"
  std::string message;
  std::string str() const;  // "file: location: message"
};

class ScenarioError : public std::runtime_error {
 public:
  explicit ScenarioError(std::vector<ScenarioIssue> issues);
  const std::vector<ScenarioIssue>& issues() const { return issues_; }

 private:
  std::vector<ScenarioIssue> issues_;
};

Scenario load_scenario(const std::filesystem::path& file);  // throws ScenarioError
Scenario parse_scenario(const std::string& json_text, const std::string& source_name);
// For the editor: like parse_scenario, but a file that reads well and only fails the geometric
// checks is returned (its problems in *geometric_issues) so the user can fix it; syntax and
// structure problems still throw ScenarioError.
Scenario parse_scenario_for_editing(const std::string& json_text, const std::string& source_name,
                                    std::vector<ScenarioIssue>& geometric_issues);
Scenario load_scenario_for_editing(const std::filesystem::path& file, std::vector<ScenarioIssue>& geometric_issues);

// Geometric checks on a well-formed scenario (start inside an obstacle, goal outside the
// bounds, ...). load_scenario runs these too; the editor runs them while editing.
std::vector<ScenarioIssue> check_scenario(const Scenario& scenario, const std::string& source_name);

nlohmann::json scenario_to_json(const Scenario& scenario);
void save_scenario(const Scenario& scenario, const std::filesystem::path& file);

}  // namespace sfgm
