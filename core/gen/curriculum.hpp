#pragma once
// A training curriculum of generated scenarios (core/gen): N scenarios per family from a
// seed of their own, which the trainer samples one per episode. docs/LEARNING.md, "Curriculum".
#include <cstdint>
#include <string>
#include <vector>

#include "core/base/scenario.hpp"
#include "core/gen/scenario_generator.hpp"

namespace sfgm {

struct CurriculumSpec {
  std::vector<ScenarioFamily> families;
  int per_family = 20;
  std::uint64_t seed = 0;  // generator seed
};

// "corridor,doorway,plaza,counterflow,paper": family names, "paper" standing for the paper's
// three (indoor, outdoor, narrow), "all" for every family. Throws std::invalid_argument
// naming an unknown family; duplicates are dropped.
std::vector<ScenarioFamily> parse_families(const std::string& list);

// The generator seed of a training seed's curriculum: its own stream, so it is never the
// validation set's seed by accident (scenarios/validation/ was generated with seed 1).
std::uint64_t curriculum_seed(std::uint64_t training_seed);

// per_family scenarios of every family, family by family, in index order.
std::vector<Scenario> curriculum_scenarios(const CurriculumSpec& spec);

}  // namespace sfgm
