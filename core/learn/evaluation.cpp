#include "core/learn/evaluation.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <mutex>
#include <thread>

#include "core/base/fnv1a.hpp"
#include "core/learn/trainer.hpp"
#include "core/sim/crowd_alone.hpp"

namespace sfgm {

Method greedy_policy_method(const QLearner& learner, std::string name) {
  const QLearner* q = &learner;  // the caller keeps the learner alive while evaluating
  return {std::move(name), [q](std::uint64_t) { return std::make_unique<GreedyPolicySource>(*q); }};
}

Method fixed_levels_method(const ParameterLevels& levels, std::string name) {
  const Decision decision = Decision::of_levels(levels);
  return {std::move(name), [decision](std::uint64_t) { return std::make_unique<FixedSource>(decision); }};
}

Method random_levels_method(std::string name) {
  return {std::move(name), [](std::uint64_t seed) { return std::make_unique<RandomSource>(seed); }};
}

std::uint64_t trial_seed(std::uint64_t seed, const std::string& scenario_name, int trial) {
  const std::uint64_t h = fnv1a64(scenario_name.data(), scenario_name.size());
  return mix_seed(seed, h, static_cast<std::uint64_t>(trial));
}

void parallel_for(std::size_t n, int threads, const std::function<void(std::size_t)>& fn, const CancelFlag* cancel) {
  const int workers = std::max(1, std::min<int>(threads, static_cast<int>(n)));
  std::atomic<std::size_t> next{0};
  std::exception_ptr error;
  std::mutex error_mutex;
  auto work = [&] {
    for (std::size_t i = next++; i < n && !cancel_requested(cancel); i = next++) {
      try {
        fn(i);
      } catch (...) {
        std::lock_guard<std::mutex> lock(error_mutex);
        if (!error) error = std::current_exception();
      }
    }
  };
  std::vector<std::thread> pool;
  for (int w = 1; w < workers; ++w) pool.emplace_back(work);
  work();
  for (std::thread& t : pool) t.join();
  if (error) std::rethrow_exception(error);
  if (cancel_requested(cancel)) throw Cancelled();
}

TrialResult run_trial(const Scenario& scenario, const Method& method, int trial, std::uint64_t seed,
                      EpisodeConfig config, const std::vector<double>* alone_route_end_s) {
  config.record_scans = false;
  const std::unique_ptr<ParameterSource> source = method.source(seed);
  const Trajectory trajectory = run_episode(scenario, seed, *source, config);
  TrialResult r;
  r.scenario = scenario.name;
  r.method = method.name;
  r.trial = trial;
  r.seed = seed;
  r.metrics = compute_metrics(trajectory);
  if (alone_route_end_s) add_ped_extra_time(scenario, trajectory, *alone_route_end_s, r.metrics);
  r.outcome = guide_outcome(trajectory);
  for (const Frame& f : trajectory.frames) {
    r.robot_path.push_back(f.robot.position);
    r.partner_path.push_back(f.partner.position);
  }
  return r;
}

std::size_t evaluation_size(const std::vector<Scenario>& scenarios, const std::vector<Method>& methods,
                            const EvaluationConfig& config) {
  return scenarios.size() * methods.size() * static_cast<std::size_t>(config.trials);
}

std::vector<TrialResult> evaluate(const std::vector<Scenario>& scenarios, const std::vector<Method>& methods,
                                  const EvaluationConfig& config) {
  return evaluate_trials(scenarios, methods, config, 0, evaluation_size(scenarios, methods, config));
}

std::vector<TrialResult> evaluate_trials(const std::vector<Scenario>& scenarios, const std::vector<Method>& methods,
                                         const EvaluationConfig& config, std::size_t begin, std::size_t end) {
  const auto plans = std::make_shared<PlanCache>();  // one global path per scenario, not per trial
  const std::size_t trials = static_cast<std::size_t>(config.trials);
  const std::size_t per_scenario = methods.size() * trials;
  end = std::min(end, evaluation_size(scenarios, methods, config));
  std::vector<TrialResult> results(end > begin ? end - begin : 0);
  // The people on their own, once per (scenario, trial) among these slots: every method's trial
  // meets the same, and a part of an evaluation computes exactly the numbers the whole would.
  std::vector<std::vector<double>> alone(scenarios.size() * trials);
  std::vector<std::size_t> wanted;
  for (std::size_t i = begin; i < end; ++i) wanted.push_back((i / per_scenario) * trials + i % trials);
  std::sort(wanted.begin(), wanted.end());
  wanted.erase(std::unique(wanted.begin(), wanted.end()), wanted.end());
  const EpisodeConfig defaults;
  parallel_for(
      wanted.size(), config.threads,
      [&](std::size_t w) {
        const std::size_t k = wanted[w];
        const Scenario& s = scenarios[k / trials];
        const int trial = static_cast<int>(k % trials);
        alone[k] =
            route_end_times_alone(s, trial_seed(config.seed, s.name, trial), s.time_limit_s, defaults.physics_step_s);
      },
      config.cancel);
  std::mutex progress_mutex;
  std::size_t done = 0;
  parallel_for(
      results.size(), config.threads,
      [&](std::size_t slot) {
        const std::size_t i = begin + slot;
        const std::size_t scenario = i / per_scenario;
        const Scenario& s = scenarios[scenario];
        const Method& m = methods[(i % per_scenario) / trials];
        const int trial = static_cast<int>(i % trials);
        EpisodeConfig settings;
        settings.parameter_blend_time_s = config.parameter_blend_time_s;
        settings.plan_cache = plans;
        results[slot] = run_trial(s, m, trial, trial_seed(config.seed, s.name, trial), settings,
                                  &alone[scenario * trials + static_cast<std::size_t>(trial)]);
        if (config.progress) {
          const std::lock_guard<std::mutex> lock(progress_mutex);
          config.progress(++done, results.size());
        }
      },
      config.cancel);
  return results;
}

std::vector<MethodSummary> summarise(const std::vector<TrialResult>& trials) {
  std::vector<MethodSummary> out;
  auto find = [&](const TrialResult& t) -> MethodSummary& {
    for (MethodSummary& m : out)
      if (m.scenario == t.scenario && m.method == t.method) return m;
    out.push_back({});
    out.back().scenario = t.scenario;
    out.back().method = t.method;
    return out.back();
  };
  for (const TrialResult& t : trials) {
    MethodSummary& m = find(t);
    const EpisodeMetrics& e = t.metrics;
    ++m.trials;
    m.successes += e.success ? 1 : 0;
    m.smoothness_mean += e.smoothness;
    if (e.success) m.time_mean_s += e.time_s;
    m.path_length_mean_m += e.path_length_m;
    m.min_person_distance_mean_m += e.min_person_distance_m;
    m.intimate_time_mean_s += e.intimate_time_s;
    m.personal_time_mean_s += e.personal_time_s;
    m.partner_distance_mean_m += e.partner_distance_mean_m;
    m.partner_comfort_share_mean += e.partner_comfort_share;
    m.mean_jerk_mps3 += e.mean_jerk_mps3;
    m.spl_mean += e.spl;
    if (e.success) m.time_ratio_mean += e.time_ratio;
    m.min_ttc_mean_s += e.min_ttc_s;
    m.near_misses_mean += e.near_misses;
    m.ped_extra_time_mean_s += e.ped_extra_time_s;
    m.give_ways_mean += e.give_ways;
    m.partner_max_lag_mean_m += e.partner_max_lag_m;
    m.wait_time_mean_s += e.wait_time_s;
    for (const auto& [kind, n] : e.collisions_by_kind) m.collisions += n;
    m.partner_lost += e.status == "partner_lost" ? 1 : 0;
    m.timeouts += e.status == "timeout" ? 1 : 0;
  }
  for (MethodSummary& m : out) {
    const double n = m.trials;
    m.success_percent = 100.0 * m.successes / n;
    m.smoothness_mean /= n;
    m.time_mean_s = m.successes > 0 ? m.time_mean_s / m.successes : 0.0;
    m.path_length_mean_m /= n;
    m.min_person_distance_mean_m /= n;
    m.intimate_time_mean_s /= n;
    m.personal_time_mean_s /= n;
    m.partner_distance_mean_m /= n;
    m.partner_comfort_share_mean /= n;
    m.mean_jerk_mps3 /= n;
    m.spl_mean /= n;
    m.time_ratio_mean = m.successes > 0 ? m.time_ratio_mean / m.successes : 0.0;
    m.min_ttc_mean_s /= n;
    m.near_misses_mean /= n;
    m.ped_extra_time_mean_s /= n;
    m.give_ways_mean /= n;
    m.partner_max_lag_mean_m /= n;
    m.wait_time_mean_s /= n;
  }
  for (MethodSummary& m : out) {  // sample standard deviation of the smoothness counts
    double ss = 0.0;
    for (const TrialResult& t : trials)
      if (t.scenario == m.scenario && t.method == m.method)
        ss += (t.metrics.smoothness - m.smoothness_mean) * (t.metrics.smoothness - m.smoothness_mean);
    m.smoothness_std = m.trials > 1 ? std::sqrt(ss / (m.trials - 1)) : 0.0;
  }
  return out;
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
