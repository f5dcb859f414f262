#pragma once
// The policy file's JSON header (docs/LEARNING.md, "Policy file"), written and read field by
// field: every value is checked against its type and range and a refusal names the key.
// Internal to policy_io.cpp.
#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/io/policy_io.hpp"

namespace sfgm::policy_detail {

struct PolicyHeader {
  TrainingConfig config;
  std::uint64_t seed = 0;
  std::vector<ScenarioRef> scenarios;
  std::vector<EpisodeSummary> history;
  std::optional<TunedLevels> tuned_baseline;
  std::size_t visited_states = 0;  // at most kStateCount
  int tables = 0;
};

nlohmann::json header_to_json(const PolicyHeader& header);
// Throws FileError naming the file, line, column and key of every problem.
PolicyHeader read_policy_header(const std::string& text, const std::string& source, std::size_t first_line);

}  // namespace sfgm::policy_detail
