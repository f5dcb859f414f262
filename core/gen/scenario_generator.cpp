// Scenario families by name, and the search for a valid, reachable draw. Every draw comes
// from one engine seeded from (seed, family, index, attempt), so a file is the same on every
// platform.
#include "core/gen/scenario_generator.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "core/gen/families.hpp"
#include "core/gen/tier_layer.hpp"
#include "core/io/scenario_io.hpp"
#include "core/sim/path_planner.hpp"

namespace sfgm {
namespace {

using generation::Draw;

std::uint64_t splitmix(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ULL;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
  return x ^ (x >> 31);
}

// Robot and partner can both reach the goal, the distance is in range, the loader accepts it.
std::optional<Path> usable(const Scenario& s, const GeneratorLimits& limits) {
  const double straight = (s.goal.position - s.robot_start.position).norm();
  if (straight < limits.min_start_goal_m || straight > limits.max_start_goal_m) return std::nullopt;
  if (!check_scenario(s, s.name).empty()) return std::nullopt;
  std::optional<Path> path = plan_path(s, s.robot_start.position, s.goal.position);
  if (!path || !plan_path(s, s.partner.start, s.goal.position)) return std::nullopt;
  return path;
}

}  // namespace

std::string_view family_name(ScenarioFamily family) {
  switch (family) {
    case ScenarioFamily::corridor:
      return "corridor";
    case ScenarioFamily::doorway:
      return "doorway";
    case ScenarioFamily::plaza:
      return "plaza";
    case ScenarioFamily::counterflow:
      return "counterflow";
    case ScenarioFamily::indoor:
      return "indoor";
    case ScenarioFamily::outdoor:
      return "outdoor";
    case ScenarioFamily::narrow:
      return "narrow";
    case ScenarioFamily::recorded:
      return "recorded";
  }
  return "corridor";
}

std::optional<ScenarioFamily> family_from_name(std::string_view name) {
  for (ScenarioFamily f : kAllFamilies)
    if (family_name(f) == name) return f;
  return std::nullopt;
}

std::optional<ScenarioFamily> family_of(const std::string& scenario_name) {
  const std::size_t underscore = scenario_name.rfind('_');
  if (underscore == std::string::npos) return std::nullopt;
  const std::string_view stem = std::string_view(scenario_name).substr(0, underscore);
  if (stem == family_name(ScenarioFamily::recorded)) return ScenarioFamily::recorded;
  return family_from_name(stem);
}

Scenario generate_scenario(ScenarioFamily family, std::uint64_t seed, int index, const GeneratorLimits& limits,
                           Tier tier) {
  if (family == ScenarioFamily::recorded)
    throw std::runtime_error("recorded episodes are drawn from a track file: sfgm generate recorded --tracks FILE");
  char name[64];
  const std::string family_text(family_name(family));
  if (tier == Tier::easy)
    std::snprintf(name, sizeof name, "%s_%03d", family_text.c_str(), index);
  else
    std::snprintf(name, sizeof name, "%s_%c%03d", family_text.c_str(), tier_name(tier).front(), index);
  const TierSpec spec = tier_spec(tier);
  for (int attempt = 0; attempt < limits.max_attempts; ++attempt) {
    const std::uint64_t stream =
        splitmix(splitmix(splitmix(seed) ^ static_cast<std::uint64_t>(family)) ^ static_cast<std::uint64_t>(index)) ^
        static_cast<std::uint64_t>(attempt);
    Draw d(splitmix(stream));
    Scenario s = generation::draw_family(family, d, spec);
    generation::apply_tier(s, d, spec);
    s.name = name;
    if (const std::optional<Path> path = usable(s, limits)) {
      // Room for a slow partner: about 4 s per metre of path beyond half a minute.
      s.time_limit_s = std::ceil(30.0 + 4.0 * path->length_m());
      if (!limits.solvable || limits.solvable(s)) return s;
    }
  }
  throw std::runtime_error(std::string(name) + ": no valid, reachable" + (limits.solvable ? ", solvable" : "") +
                           " draw in " + std::to_string(limits.max_attempts) + " attempts");
}

std::vector<Scenario> generate_family(ScenarioFamily family, int count, std::uint64_t seed,
                                      const GeneratorLimits& limits, Tier tier) {
  std::vector<Scenario> out;
  for (int i = 0; i < count; ++i) out.push_back(generate_scenario(family, seed, i, limits, tier));
  return out;
}

}  // namespace sfgm
