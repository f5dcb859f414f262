#pragma once
// Procedural scenario families (docs/SCENARIO.md, "Generated families"): corridors with
// turns, doorways between rooms, open plazas with a crowd, counter-flow corridors and the
// paper's three kinds. Each scenario is a pure function of (family, seed, index): the same
// call gives the same file on every machine, and every scenario it returns passes the
// loader's checks and has a planned path from the robot to the goal.
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/base/scenario.hpp"
#include "core/gen/tiers.hpp"

namespace sfgm {

// `recorded` is drawn from a track file (core/gen/recorded_episodes.hpp), not procedurally:
// it is in no kAllFamilies, and family_from_name does not give it.
enum class ScenarioFamily { corridor, doorway, plaza, counterflow, indoor, outdoor, narrow, recorded };

inline constexpr ScenarioFamily kAllFamilies[] = {
    ScenarioFamily::corridor, ScenarioFamily::doorway, ScenarioFamily::plaza, ScenarioFamily::counterflow,
    ScenarioFamily::indoor,   ScenarioFamily::outdoor, ScenarioFamily::narrow};

std::string_view family_name(ScenarioFamily family);
std::optional<ScenarioFamily> family_from_name(std::string_view name);

struct GeneratorLimits {
  double min_start_goal_m = 6.0;  // straight-line robot start to goal
  double max_start_goal_m = 25.0;
  int max_attempts = 200;  // draws tried before giving up on one index
  // Optional: a draw this refuses is dropped and drawn again (sfgm generate passes the check
  // that some method can solve it; docs/SCENARIO.md, "Difficulty tiers").
  std::function<bool(const Scenario&)> solvable;
};

// Scenario `index` of `family` for `seed` in `tier`, named "<family>_<index, 3 digits>" (easy)
// or "<family>_<m|h|s><index>" (medium, hard, stress: the names of tiers differ, so one
// evaluation can hold several). Throws std::runtime_error if no valid, reachable draw is
// found within max_attempts. Easy is the generator as it always was, byte for byte.
Scenario generate_scenario(ScenarioFamily family, std::uint64_t seed, int index, const GeneratorLimits& limits = {},
                           Tier tier = Tier::easy);
std::vector<Scenario> generate_family(ScenarioFamily family, int count, std::uint64_t seed,
                                      const GeneratorLimits& limits = {}, Tier tier = Tier::easy);

// The family a scenario was generated in, read from its name ("doorway_004" -> doorway,
// "recorded_002" -> recorded); nothing for hand-made scenarios.
std::optional<ScenarioFamily> family_of(const std::string& scenario_name);

}  // namespace sfgm
