// The offline tuning of one fixed level set (the GA-tuned prior work), with a packaged
// optimiser: pagmo2's CMA-ES (default) or simple genetic algorithm (in the module that
// core/learn/tuning_module.hpp loads), or the earlier random search + local mutation.
// docs/LEARNING.md, "Tuned baseline".
#include "core/learn/tuning.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <random>
#include <stdexcept>

#include "core/base/parallel_for.hpp"
#include "core/base/seed.hpp"
#include "core/learn/evaluation.hpp"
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

std::vector<std::pair<std::size_t, int>> tuning_episodes(std::size_t scenario_count, const TuningConfig& config) {
  const std::size_t all = scenario_count * static_cast<std::size_t>(config.episodes_per_scenario);
  const std::size_t n = config.max_episodes_per_candidate > 0
                            ? std::min(all, static_cast<std::size_t>(config.max_episodes_per_candidate))
                            : all;
  std::vector<std::pair<std::size_t, int>> out;
  if (n < scenario_count) {
    // A cap below the curriculum's size: spread the episodes evenly over it (a generated
    // curriculum lists its families one after another, so its first n would be one or two
    // families only).
    for (std::size_t i = 0; i < n; ++i) out.emplace_back(i * scenario_count / n, 0);
    return out;
  }
  for (std::size_t i = 0; i < n; ++i) out.emplace_back(i % scenario_count, static_cast<int>(i / scenario_count));
  return out;
}

double score_fixed_levels(const std::vector<Scenario>& scenarios, const ParameterLevels& levels,
                          const TuningConfig& config, double* success_percent) {
  const Method m = fixed_levels_method(levels, "candidate");
  const std::vector<std::pair<std::size_t, int>> episodes = tuning_episodes(scenarios.size(), config);
  std::vector<EpisodeMetrics> metrics(episodes.size());
  parallel_for(
      metrics.size(), config.threads,
      [&](std::size_t i) {
        const Scenario& s = scenarios[episodes[i].first];
        const int k = episodes[i].second;
        // Tuning seeds are a stream of their own: never the evaluation trials' seeds. Every
        // candidate meets the very same episodes (common random numbers).
        EpisodeConfig settings;
        settings.plan_cache = config.plan_cache;
        metrics[i] = run_trial(s, m, k, trial_seed(mix_seed(config.seed, 0x7475ULL), s.name, k), settings).metrics;
      },
      config.cancel);
  double successes = 0, smooth = 0, time = 0, heading = 0;
  for (const EpisodeMetrics& e : metrics) {
    successes += e.success ? 1 : 0;
    smooth += e.smoothness;
    time += e.time_s;
    heading += e.heading_change_mean_deg;
  }
  const double n = static_cast<double>(metrics.size());
  if (success_percent) *success_percent = 100.0 * successes / n;
  const double score = 100.0 * successes / n - smooth / n - 0.1 * time / n;
  return config.heading_weight > 0.0 ? score - config.heading_weight * heading / n : score;
}

}  // namespace sfgm
