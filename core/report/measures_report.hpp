#pragma once
// The report's table of the benchmark's measures (docs/RECORDING.md, "Metrics"), one row per
// scenario (or group) and method, means over the trials.
#include <string>
#include <vector>

#include "core/learn/evaluation.hpp"

namespace sfgm {

// The table's header line and separator, then one row per summary; `first_column` names what
// a summary's `scenario` holds (scenario, family ...).
std::string measures_table(const std::vector<MethodSummary>& summaries, const std::string& first_column = "scenario");
// "## Benchmark measures" with a one-line key and measures_table.
std::string measures_markdown(const std::vector<MethodSummary>& summaries);

}  // namespace sfgm
