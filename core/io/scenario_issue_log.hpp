#pragma once
// The list of problems one scenario check finds, with the rule that keeps a problem from
// being reported twice: once a JSON pointer is wrong (or was unreadable), no later check
// reads a field at, above or below it. Internal to the scenario checks.
#include <set>
#include <string>
#include <vector>

#include "core/io/scenario_io_detail.hpp"

namespace sfgm::scenario_detail {

class IssueLog {
 public:
  IssueLog(std::string file, std::set<std::string> unreadable) : file_(std::move(file)), skip_(std::move(unreadable)) {}

  // A pointer may be used when nothing at, above or below it was unreadable or wrong.
  bool usable(const std::string& pointer) const;
  void error(const std::string& at, const std::string& message);

  void finite(double v, const std::string& at);
  void finite(const Vec2& v, const std::string& at);
  // low < v <= high (low <= v with low_inclusive); not finite is its own message.
  void in_range(double v, const std::string& at, double low, bool low_inclusive, double high);
  void positive(double v, const std::string& at, double high) { in_range(v, at, 0.0, false, high); }

  std::vector<ScenarioIssue> take_issues() { return std::move(issues_); }

 private:
  std::string file_;
  std::set<std::string> skip_;
  std::vector<ScenarioIssue> issues_;
};

void check_values(const Scenario& s, IssueLog& log);
void check_geometry(const Scenario& s, IssueLog& log);
void check_crowd_tracks(const Scenario& s, IssueLog& log);  // scenario_check_tracks.cpp

}  // namespace sfgm::scenario_detail
