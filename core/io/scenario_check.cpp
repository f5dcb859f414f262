// Checks on a well-formed scenario (docs/SCENARIO.md, "Checks"): the values and shapes
// first (scenario_check_values.cpp), then the geometry of starts, goal and routes against
// the obstacles and the bounds (scenario_check_geometry.cpp). Locations are the JSON
// pointers of the file format.
#include <cmath>
#include <string>

#include "core/io/scenario_io.hpp"
#include "core/io/scenario_issue_log.hpp"

namespace sfgm {
namespace scenario_detail {

// Looks up each ancestor and the first entry below, so the cost does not grow with the
// number of problems found (a thousand overlapping people stay fast).
bool IssueLog::usable(const std::string& p) const {
  if (skip_.empty()) return true;
  if (p.empty() || skip_.count("") != 0) return false;
  for (std::size_t slash = p.size(); slash != std::string::npos && slash > 0; slash = p.rfind('/', slash - 1))
    if (skip_.count(p.substr(0, slash)) != 0) return false;
  const auto below = skip_.lower_bound(p + "/");
  return below == skip_.end() || below->compare(0, p.size() + 1, p + "/") != 0;
}

void IssueLog::error(const std::string& at, const std::string& message) {
  issues_.push_back({file_, at, 0, 0, message});
  skip_.insert(at);
}

void IssueLog::finite(double v, const std::string& at) {
  if (usable(at) && !std::isfinite(v)) error(at, "number is not finite");
}

void IssueLog::finite(const Vec2& v, const std::string& at) {
  finite(v.x(), at + "/0");
  finite(v.y(), at + "/1");
}

void IssueLog::in_range(double v, const std::string& at, double low, bool low_inclusive, double high) {
  if (!usable(at)) return;
  if (!std::isfinite(v)) {
    error(at, "number is not finite");
  } else if (low_inclusive ? v < low : v <= low) {
    error(at,
          "must be " + std::string(low_inclusive ? ">= " : "> ") + format_number(low) + ", got " + format_number(v));
  } else if (v > high) {
    error(at, "must be <= " + format_number(high) + ", got " + format_number(v));
  }
}

std::vector<ScenarioIssue> check_scenario_except(const Scenario& scenario, const std::string& source_name,
                                                 const std::set<std::string>& unreadable) {
  IssueLog log(source_name, unreadable);
  check_values(scenario, log);
  check_geometry(scenario, log);
  check_crowd_tracks(scenario, log);
  return log.take_issues();
}

}  // namespace scenario_detail

std::vector<ScenarioIssue> check_scenario(const Scenario& scenario, const std::string& source_name) {
  return scenario_detail::check_scenario_except(scenario, source_name, {});
}

}  // namespace sfgm
