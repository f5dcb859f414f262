#pragma once
// Internals shared by the scenario reader (scenario_read.cpp, scenario_io.cpp), writer
// (scenario_save.cpp) and checker (scenario_check.cpp). Not part of the public contract; use
// scenario_io.hpp.
#include <cmath>
#include <set>
#include <string>
#include <vector>

#include "core/io/json_reader.hpp"
#include "core/io/scenario_io.hpp"

namespace sfgm::scenario_detail {

constexpr const char* kFormatName = "sfgm-scenario";
constexpr std::uint64_t kFormatVersion = 3;  // reads 1, 2 and 3

// The one conversion used by both reading and writing, so a degree value that the writer
// chose because it maps back to the same radians always does.
inline double degrees_to_radians(double deg) { return deg * (kPi / 180.0); }
inline double radians_to_degrees(double rad) { return rad * (180.0 / kPi); }

// Shortest decimal text that reads back as the same double (as nlohmann writes numbers).
std::string format_number(double value);

// Lengths in messages, to the millimetre.
inline std::string metres(double v) { return format_number(std::round(v * 1000.0) / 1000.0) + " m"; }

inline std::string point_text(const Vec2& p) { return "[" + format_number(p.x()) + ", " + format_number(p.y()) + "]"; }

inline std::string index_pointer(const std::string& list, std::size_t i) { return list + "/" + std::to_string(i); }

inline const char* type_name(const Obstacle& o) {
  switch (o.index()) {
    case 0:
      return "wall";
    case 1:
      return "box";
    case 2:
      return "polygon";
    default:
      return "circle";
  }
}

// Reads the scenario object `root` (at `at`: "" for a scenario file, "/scenario" inside a
// recording's header) into `s`; every problem goes to `r`. False when it is no sfgm-scenario
// version 1 at all (then the geometric checks cannot run).
bool read_scenario_value(JsonReader& r, const nlohmann::json& root, const nlohmann::json::json_pointer& at,
                         Scenario& s);

// check_scenario, skipping every check that reads a field at, above or below one of the
// JSON pointers in `unreadable` (fields the reader could not read keep their defaults and
// must not produce follow-on errors).
std::vector<ScenarioIssue> check_scenario_except(const Scenario& scenario, const std::string& source_name,
                                                 const std::set<std::string>& unreadable);

}  // namespace sfgm::scenario_detail
