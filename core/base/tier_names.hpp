#pragma once
// The difficulty tiers' names and order (docs/SCENARIO.md, "Tiers"): the names a scenario's
// "tier" key may take, and the order every grouping by tier lists them in (the evaluation's
// tier report, the training's validation per tier).
#include <algorithm>
#include <array>
#include <string>
#include <vector>

#include "core/base/scenario.hpp"

namespace sfgm {

inline constexpr std::array<const char*, 4> kTierNames = {"easy", "medium", "hard", "stress"};

// A scenario's tier for a grouping: its "tier" key, "easy" when it has none (every version 1
// and 2 file, the easy tier's draws, hand-made scenarios).
inline std::string tier_label(const Scenario& scenario) { return scenario.tier.empty() ? "easy" : scenario.tier; }

// Each name of `names` once: the known tiers in kTierNames's order, then any other name, sorted.
inline std::vector<std::string> ordered_tiers(const std::vector<std::string>& names) {
  std::vector<std::string> known, other;
  for (const char* tier : kTierNames)
    if (std::find(names.begin(), names.end(), tier) != names.end()) known.push_back(tier);
  for (const std::string& name : names)
    if (std::find(kTierNames.begin(), kTierNames.end(), name) == kTierNames.end() &&
        std::find(other.begin(), other.end(), name) == other.end())
      other.push_back(name);
  std::sort(other.begin(), other.end());
  known.insert(known.end(), other.begin(), other.end());
  return known;
}

}  // namespace sfgm
