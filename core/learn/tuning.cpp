// The offline tuning of one fixed level set (the GA-tuned prior work), with a packaged
// optimiser: pagmo2's CMA-ES (default) or simple genetic algorithm (in the module that
// core/learn/tuning_module.hpp loads), or the earlier random search + local mutation.
// docs/LEARNING.md, "Tuned baseline".
#include <algorithm>
#include <cmath>
#include <memory>
#include <random>
#include <stdexcept>

#include "core/learn/evaluation.hpp"
#include "core/learn/trainer.hpp"
#include "core/learn/tuning_module.hpp"

namespace sfgm {
namespace {

TunedLevels pagmo_search(const std::vector<Scenario>& scenarios, const TuningConfig& config) {
  const PagmoSearchFunction search = load_pagmo_search();
  PagmoSearchRequest request;
  request.cmaes = config.method == TuningMethod::cmaes;
  request.seed = static_cast<unsigned>(mix_seed(config.seed, 0x7061676dULL) & 0xffffffffULL);
  request.population = static_cast<unsigned>(std::max(4, config.population));
  request.budget = config.budget;
  request.cmaes_sigma0 = config.cmaes_sigma0;
  request.start = mid_levels();
  request.score = [&](const ParameterLevels& levels, double* success) {
    return score_fixed_levels(scenarios, levels, config, success);
  };
  PagmoSearchResult found;
  search(&request, &found);
  TunedLevels best;
  best.levels = found.levels;
  best.score = found.score;
  best.success_percent = found.success_percent;
  best.candidates_scored = found.candidates_scored;
  best.evaluations = found.evaluations;
  best.method = std::string(request.cmaes ? "CMA-ES" : "genetic algorithm (SGA)") + " (pagmo2), " +
                std::to_string(found.evaluations) + " evaluations, " + std::to_string(found.candidates_scored) +
                " distinct level sets";
  if (config.heading_weight > 0.0) best.method += ", heading weight " + std::to_string(config.heading_weight);
  return best;
}

TunedLevels random_local_search(const std::vector<Scenario>& scenarios, const TuningConfig& config) {
  std::mt19937_64 rng(mix_seed(config.seed, 0x74756e65ULL));
  std::uniform_int_distribution<int> level(1, kLevelCount);
  TunedLevels best;
  best.levels = mid_levels();
  best.score = score_fixed_levels(scenarios, best.levels, config, &best.success_percent);
  best.candidates_scored = 1;
  auto consider = [&](const ParameterLevels& candidate) {
    double success = 0.0;
    const double score = score_fixed_levels(scenarios, candidate, config, &success);
    ++best.candidates_scored;
    if (score > best.score) {
      best.levels = candidate;
      best.score = score;
      best.success_percent = success;
    }
  };
  for (int c = 0; c < config.random_candidates; ++c) {
    ParameterLevels candidate{};
    for (int& l : candidate) l = level(rng);
    consider(candidate);
  }
  std::uniform_int_distribution<int> how_many(1, 3), which(0, static_cast<int>(kParameterCount) - 1), step(-3, 3);
  for (int r = 0; r < config.local_rounds; ++r) {
    ParameterLevels candidate = best.levels;
    const int moves = how_many(rng);
    for (int k = 0; k < moves; ++k) {
      int& l = candidate[static_cast<std::size_t>(which(rng))];
      l = std::clamp(l + step(rng), 1, kLevelCount);
    }
    consider(candidate);
  }
  best.evaluations = best.candidates_scored;
  return best;
}

}  // namespace

std::optional<TuningMethod> tuning_method_from_name(const std::string& name) {
  if (name == "cmaes") return TuningMethod::cmaes;
  if (name == "sga") return TuningMethod::sga;
  if (name == "random-local") return TuningMethod::random_local;
  return std::nullopt;
}

TunedLevels tune_fixed_levels(const std::vector<Scenario>& scenarios, const TuningConfig& config) {
  if (scenarios.empty()) throw std::invalid_argument("tuning needs at least one scenario");
  TuningConfig c = config;
  if (!c.plan_cache) c.plan_cache = std::make_shared<PlanCache>();
  if (c.method == TuningMethod::random_local) return random_local_search(scenarios, c);
  return pagmo_search(scenarios, c);
}

}  // namespace sfgm
