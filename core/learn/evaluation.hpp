#pragma once
// Evaluation (Sec. IV-D): greedy-policy trials and the baselines on the very same trials,
// run on a fixed number of threads with results that do not depend on it. docs/LEARNING.md.
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/base/cancel.hpp"
#include "core/base/scenario.hpp"
#include "core/learn/guide_outcome.hpp"
#include "core/learn/metrics.hpp"
#include "core/learn/parameter_source.hpp"
#include "core/learn/qlearning.hpp"
#include "core/sim/episode.hpp"

namespace sfgm {

// Seed of trial `trial` on the scenario named `scenario_name`: the same for every method.
std::uint64_t trial_seed(std::uint64_t seed, const std::string& scenario_name, int trial);

struct TrialResult {
  std::string scenario;
  std::string method;
  int trial = 0;
  std::uint64_t seed = 0;
  EpisodeMetrics metrics;
  GuideOutcome outcome;
  std::vector<Vec2> robot_path;  // one point per frame, for the report's figures
  std::vector<Vec2> partner_path;
};

struct EvaluationConfig {
  int trials = 30;  // the paper's 30 trials per scenario
  std::uint64_t seed = 1;
  int threads = 2;
  double parameter_blend_time_s = EpisodeConfig{}.parameter_blend_time_s;  // the policy's (0: no blending)
  const CancelFlag* cancel = nullptr;  // checked between trials (core/base/cancel.hpp)
  // Called after each finished trial with (trials done, trials in all), one call at a time,
  // from the thread that ran it (`sfgm evaluate`'s progress line); null: not called.
  std::function<void(std::size_t, std::size_t)> progress;
};

// Every (scenario, method, trial); ordered by scenario, then method, then trial.
std::vector<TrialResult> evaluate(const std::vector<Scenario>& scenarios, const std::vector<Method>& methods,
                                  const EvaluationConfig& config);
// Slots [begin, end) of evaluate()'s result (of evaluation_size() in all), the same results:
// a part of an evaluation run elsewhere (the Python module's Dask sweep).
std::vector<TrialResult> evaluate_trials(const std::vector<Scenario>& scenarios, const std::vector<Method>& methods,
                                         const EvaluationConfig& config, std::size_t begin, std::size_t end);
std::size_t evaluation_size(const std::vector<Scenario>& scenarios, const std::vector<Method>& methods,
                            const EvaluationConfig& config);
// One trial on the calling thread; scans are never recorded. ped_extra_time_s is computed when
// the people's route-end times alone are given (route_end_times_alone for this seed, as
// evaluate() passes them; the same for every method), else left at 0.
TrialResult run_trial(const Scenario& scenario, const Method& method, int trial, std::uint64_t seed,
                      EpisodeConfig config = {}, const std::vector<double>* alone_route_end_s = nullptr);

struct MethodSummary {
  std::string scenario, method;
  int trials = 0, successes = 0;
  double success_percent = 0.0;
  double smoothness_mean = 0.0, smoothness_std = 0.0;  // Table III, over all trials
  double time_mean_s = 0.0;                            // over successful trials (0 if none)
  double path_length_mean_m = 0.0, min_person_distance_mean_m = 0.0;
  double intimate_time_mean_s = 0.0, personal_time_mean_s = 0.0;
  double partner_distance_mean_m = 0.0, partner_comfort_share_mean = 0.0;
  double mean_jerk_mps3 = 0.0;
  int collisions = 0, partner_lost = 0, timeouts = 0;
  // The benchmark's measures, means over all trials (time_ratio: over the successful ones).
  double spl_mean = 0.0, time_ratio_mean = 0.0, min_ttc_mean_s = 0.0, near_misses_mean = 0.0;
  double ped_extra_time_mean_s = 0.0, give_ways_mean = 0.0, partner_max_lag_mean_m = 0.0, wait_time_mean_s = 0.0;
};
std::vector<MethodSummary> summarise(const std::vector<TrialResult>& trials);

}  // namespace sfgm
