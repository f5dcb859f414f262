#pragma once
// Internals shared by the scenario reader (scenario_io.cpp), writer (scenario_save.cpp) and
// checker (scenario_check.cpp). Not part of the public contract; use scenario_io.hpp.
#include <set>
#include <string>
#include <vector>

#include "core/io/scenario_io.hpp"

namespace sfgm::scenario_detail {

// The one conversion used by both reading and writing, so a degree value that the writer
// chose because it maps back to the same radians always does.
inline double degrees_to_radians(double deg) { return deg * (kPi / 180.0); }
inline double radians_to_degrees(double rad) { return rad * (180.0 / kPi); }

// Shortest decimal text that reads back as the same double (as nlohmann writes numbers).
std::string format_number(double value);

// check_scenario, skipping every check that reads a field at, above or below one of the
// JSON pointers in `unreadable` (fields the reader could not read keep their defaults and
// must not produce follow-on errors).
std::vector<ScenarioIssue> check_scenario_except(const Scenario& scenario, const std::string& source_name,
                                                 const std::set<std::string>& unreadable);

}  // namespace sfgm::scenario_detail
