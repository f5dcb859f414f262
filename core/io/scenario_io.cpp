// Loading the scenario file (docs/SCENARIO.md): strict JSON (json_reader.hpp), the fields
// (scenario_read.cpp), then the geometric checks (scenario_check.cpp). Every problem is
// collected, none stops the reading early except a wrong "format" or "version".
#include "core/io/scenario_io.hpp"

#include <set>
#include <utility>

#include "core/io/crowd_tracks_load.hpp"
#include "core/io/scenario_io_detail.hpp"
#include "core/io/scenario_limits.hpp"

namespace sfgm {
namespace {

std::string read_scenario_file(const std::filesystem::path& file) {
  return read_text_file(file.string(), kMaxScenarioFileBytes);
}

// Version 3: the recorded tracks, read from the scenario's folder once their entries are
// well formed; their problems join the scenario's (the editor can still open the file).
void read_crowd_tracks(Scenario& scenario, const std::string& source_name, std::vector<ScenarioIssue>& issues) {
  if (scenario.crowd_tracks.empty()) return;
  for (const ScenarioIssue& issue : issues)
    if (issue.pointer.rfind("/crowd_tracks", 0) == 0) return;
  for (ScenarioIssue& issue :
       load_crowd_tracks(scenario, std::filesystem::path(source_name).parent_path(), source_name))
    issues.push_back(std::move(issue));
}

}  // namespace

Scenario parse_scenario(const std::string& json_text, const std::string& source_name) {
  std::vector<ScenarioIssue> geometric;
  Scenario scenario = parse_scenario_for_editing(json_text, source_name, geometric);
  if (!geometric.empty()) throw ScenarioError(std::move(geometric));
  return scenario;
}

Scenario load_scenario(const std::filesystem::path& file) {
  return parse_scenario(read_scenario_file(file), file.string());
}

Scenario parse_scenario_for_editing(const std::string& json_text, const std::string& source_name,
                                    std::vector<ScenarioIssue>& geometric_issues) {
  // Only reading problems are fatal here; geometric ones are handed back to the editor.
  Scenario scenario;
  JsonReader reader(source_name);
  const std::optional<nlohmann::json> root = reader.parse(json_text);
  const bool readable =
      root && scenario_detail::read_scenario_value(reader, *root, nlohmann::json::json_pointer(), scenario);
  std::vector<ScenarioIssue> geometric;
  if (readable) geometric = scenario_detail::check_scenario_except(scenario, source_name, reader.unreadable());
  const bool read_well = readable && reader.ok();
  if (read_well) read_crowd_tracks(scenario, source_name, geometric);
  std::vector<ScenarioIssue> issues = reader.take_issues(std::move(geometric));
  if (!read_well) throw ScenarioError(std::move(issues));  // the same report as parse_scenario
  geometric_issues = std::move(issues);
  return scenario;
}

Scenario load_scenario_for_editing(const std::filesystem::path& file, std::vector<ScenarioIssue>& geometric_issues) {
  return parse_scenario_for_editing(read_scenario_file(file), file.string(), geometric_issues);
}

}  // namespace sfgm
