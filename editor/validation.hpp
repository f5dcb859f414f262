#pragma once
// Validation while editing: the checks of `sfgm validate` (check_scenario) plus a
// reachability check (A* of core/sim/path_planner.hpp from the robot start to the goal for the
// robot's size). Each problem names the item it is about, so the viewport can flag it.
#include <optional>
#include <string>
#include <vector>

#include "core/base/scenario.hpp"
#include "core/sim/path_planner.hpp"
#include "editor/scene_items.hpp"

namespace sfgm::editor {

struct EditIssue {
  std::string location;  // JSON pointer, as `sfgm validate` prints it
  std::string message;
  std::optional<ItemRef> item;  // what to highlight; none for scenario-wide problems
};

struct ValidationReport {
  std::vector<EditIssue> issues;
  // What `sfgm validate` accepts but the user should know: standing people the only way to the
  // goal runs through (the robot then has to get past them on its social forces alone).
  std::vector<EditIssue> warnings;
  bool goal_reachable = false;
  // Start -> goal when reachable, for the viewport: planned as the episode plans it, round the
  // people who stand (core/sim/path_planner.hpp), or through them when they close every way.
  std::optional<Path> path;
  std::vector<std::size_t> people_on_path;  // standing people whose disc the path crosses
  bool ok() const { return issues.empty(); }
};

// The item a JSON pointer such as "/people/2/waypoints/1" refers to.
std::optional<ItemRef> item_at_pointer(const std::string& pointer);
ValidationReport validate_for_editing(const Scenario& scenario, const PlannerConfig& planner = {});

}  // namespace sfgm::editor
