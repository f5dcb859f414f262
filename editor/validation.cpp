#include "editor/validation.hpp"

#include <algorithm>
#include <cstdlib>
#include <exception>

#include "core/io/scenario_io.hpp"

namespace sfgm::editor {
namespace {

// The n-th path component of a JSON pointer ("/a/b/c", n = 1 -> "b"); empty when absent.
std::string component(const std::string& pointer, std::size_t n) {
  std::size_t start = 0;
  for (std::size_t i = 0; i <= n; ++i) {
    if (start >= pointer.size() || pointer[start] != '/') return {};
    const std::size_t next = pointer.find('/', start + 1);
    if (i == n) return pointer.substr(start + 1, next == std::string::npos ? std::string::npos : next - start - 1);
    start = next == std::string::npos ? pointer.size() : next;
  }
  return {};
}

std::optional<std::size_t> index_of(const std::string& text) {
  if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos) return std::nullopt;
  return static_cast<std::size_t>(std::strtoull(text.c_str(), nullptr, 10));
}

// The episode's global path (Episode's constructor): round the standing people, else through them.
std::optional<Path> plan_as_the_episode(const Scenario& scenario, const PlannerConfig& planner) {
  const Vec2 from = scenario.robot_start.position, to = scenario.goal.position;
  if (!has_standing_people(scenario)) return plan_path(scenario, from, to, planner);
  std::optional<Path> path = plan_path(with_standing_people(scenario), from, to, planner);
  return path ? path : plan_path(scenario, from, to, planner);
}

double distance_to_path(const Path& path, const Vec2& p) {
  double best = path.points.empty() ? 0.0 : (path.points.front() - p).norm();
  for (std::size_t i = 1; i < path.points.size(); ++i) {
    const Vec2 a = path.points[i - 1], ab = path.points[i] - a;
    const double t = ab.squaredNorm() > 0.0 ? std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0) : 0.0;
    best = std::min(best, (a + t * ab - p).norm());
  }
  return best;
}

// A path planned round a standing person keeps the clearance from his disc; one closer than
// half of it went through him (every way round was closed).
void flag_people_on_path(const Scenario& scenario, const Path& path, const PlannerConfig& planner,
                         ValidationReport& report) {
  for (std::size_t i = 0; i < scenario.people.size(); ++i) {
    const PersonSpec& p = scenario.people[i];
    if (p.kind != PersonKind::static_person) continue;
    if (distance_to_path(path, p.start) >= p.radius_m + 0.5 * planner.clearance_m) continue;
    report.people_on_path.push_back(i);
    report.warnings.push_back({"/people/" + std::to_string(i),
                               (p.name.empty() ? std::string("a standing person") : p.name) +
                                   " stands on the robot's only way to the goal: the global path runs through him, "
                                   "and the robot must get past on its social forces alone",
                               ItemRef{ItemKind::person, i, 0}});
  }
}

}  // namespace

std::optional<ItemRef> item_at_pointer(const std::string& pointer) {
  const std::string head = component(pointer, 0);
  if (head == "robot") return ItemRef{ItemKind::robot, 0, 0};
  if (head == "goal") return ItemRef{ItemKind::goal, 0, 0};
  if (head == "partner") return ItemRef{ItemKind::partner, 0, 0};
  const auto i = index_of(component(pointer, 1));
  if (!i) return std::nullopt;
  if (head == "obstacles") return ItemRef{ItemKind::obstacle, *i, 0};
  if (head == "people") {
    if (component(pointer, 2) == "waypoints")
      if (const auto k = index_of(component(pointer, 3))) return ItemRef{ItemKind::waypoint, *i, *k};
    return ItemRef{ItemKind::person, *i, 0};
  }
  return std::nullopt;
}

ValidationReport validate_for_editing(const Scenario& scenario, const PlannerConfig& planner) {
  ValidationReport report;
  for (const ScenarioIssue& issue : check_scenario(scenario, "editor"))
    report.issues.push_back({issue.pointer, issue.message, item_at_pointer(issue.pointer)});
  try {
    report.path = plan_as_the_episode(scenario, planner);
  } catch (const std::exception& e) {
    report.issues.push_back(
        {"/goal/position", std::string("path search failed: ") + e.what(), ItemRef{ItemKind::goal, 0, 0}});
  }
  report.goal_reachable = report.path.has_value();
  if (report.path) flag_people_on_path(scenario, *report.path, planner, report);
  if (!report.goal_reachable)
    report.issues.push_back({"/goal/position",
                             "the goal cannot be reached from the robot start by a body of the robot's size "
                             "(no path with " +
                                 std::to_string(static_cast<int>(planner.clearance_m * 100.0 + 0.5)) + " cm clearance)",
                             ItemRef{ItemKind::goal, 0, 0}});
  return report;
}

}  // namespace sfgm::editor
