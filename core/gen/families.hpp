#pragma once
// One draw of a scenario family from the building blocks of generator_parts.hpp; the caller
// (generate_scenario) names it, checks it and retries with a new draw if it is unusable.
#include "core/gen/generator_parts.hpp"
#include "core/gen/scenario_generator.hpp"
#include "core/gen/tiers.hpp"

namespace sfgm::generation {

// The tier's widths (easy: the family's own ranges); its crowd and reactions are apply_tier's.
Scenario draw_family(ScenarioFamily family, Draw& d, const TierSpec& tier);

}  // namespace sfgm::generation
