#pragma once
// The tuned baseline: offline black-box tuning of one fixed level set (the "GA-tuned" prior
// work), scored on episodes played like evaluation trials (evaluation.hpp). docs/LEARNING.md,
// "Tuned baseline".
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/base/cancel.hpp"
#include "core/base/scenario.hpp"
#include "core/model/parameters.hpp"
#include "core/sim/plan_cache.hpp"

namespace sfgm {

// Offline black-box tuning of one fixed level set (the GA-tuned prior work), tuned on the
// learner's own training scenarios. Score of a level set on the tuning episodes:
// 100 x success rate - mean smoothness - 0.1 x mean episode time (- heading_weight x mean
// heading change in degrees, when set). Tuning episode i plays
// scenario i mod n with seed index i / n, for i < min(n x episodes_per_scenario,
// max_episodes_per_candidate); a cap m below n plays scenarios floor(i x n / m), seed index
// 0, spread over the whole curriculum. Every candidate meets the same episodes.
enum class TuningMethod : std::uint8_t {
  cmaes,        // pagmo2 CMA-ES on the unit cube, level = 1 + round(24 x); the mid levels start in its population
  sga,          // pagmo2 simple genetic algorithm on the integer levels
  random_local  // the mid levels, random_candidates uniform draws, local_rounds mutations of the best
};
std::optional<TuningMethod> tuning_method_from_name(const std::string& name);  // cmaes, sga, random-local
struct TuningConfig {
  TuningMethod method = TuningMethod::cmaes;
  int budget = 1000;           // candidate evaluations (pagmo methods)
  int population = 16;         // pagmo population size
  double cmaes_sigma0 = 0.3;   // initial CMA-ES step, in units of the level range
  int random_candidates = 24;  // random-local only
  int local_rounds = 24;       // random-local only
  int episodes_per_scenario = 3;
  int max_episodes_per_candidate = 30;  // caps the cost on a large curriculum (0: no cap)
  // Score also minus this x the mean filtered heading change per episode in degrees (the
  // secondary smoothness measure, `sfgm train --tune-heading-weight`): 0, the default, keeps the score above.
  double heading_weight = 0.0;
  std::uint64_t seed = 7;
  int threads = 2;
  std::shared_ptr<PlanCache> plan_cache;  // shared by all candidates (tune_fixed_levels makes one)
  const CancelFlag* cancel = nullptr;     // checked between episodes of a candidate
};
struct TunedLevels {
  ParameterLevels levels{};
  double score = 0.0;
  double success_percent = 0.0;
  int candidates_scored = 0;  // distinct level sets scored
  int evaluations = 0;        // candidate evaluations, repeated level sets included
  std::string method = "random search + local mutation";
};
// The tuning episodes of a candidate as (scenario index, seed index) pairs, in play order.
std::vector<std::pair<std::size_t, int>> tuning_episodes(std::size_t scenario_count, const TuningConfig& config);
double score_fixed_levels(const std::vector<Scenario>& scenarios, const ParameterLevels& levels,
                          const TuningConfig& config, double* success_percent = nullptr);
TunedLevels tune_fixed_levels(const std::vector<Scenario>& scenarios, const TuningConfig& config);  // tuning.cpp

}  // namespace sfgm
