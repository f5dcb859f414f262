#pragma once
// Evaluation (Sec. IV-D): greedy-policy trials and the baselines on the very same trials,
// run on a fixed number of threads with results that do not depend on it; and the offline
// black-box tuning of one fixed parameter set (the "GA-tuned" prior work). docs/LEARNING.md.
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

// A method under evaluation: a name and, per trial, the source of its decisions.
struct Method {
  std::string name;  // "ql-sfgm", "fixed-mid", "tuned-fixed", "random-levels"
  SourceFactory source;
};

// The caller keeps `learner` alive while evaluating.
Method greedy_policy_method(const QLearner& learner, std::string name = "ql-sfgm");
Method fixed_levels_method(const ParameterLevels& levels, std::string name);
// Levels drawn uniformly from 1..25 per parameter and per state, from the trial's seed
// (RandomSource): the control for "does learning pick better levels than chance per state".
Method random_levels_method(std::string name = "random-levels");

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

// Runs fn(i) for i in [0, n) on `threads` threads (the caller's included); fn writes its
// result to slot i, so the outcome is independent of the thread count. Once `cancel` is
// set no new i is started, and Cancelled is thrown after the running ones end.
void parallel_for(std::size_t n, int threads, const std::function<void(std::size_t)>& fn,
                  const CancelFlag* cancel = nullptr);

}  // namespace sfgm
