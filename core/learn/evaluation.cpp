#include "core/learn/evaluation.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <mutex>
#include <thread>

#include "core/base/fnv1a.hpp"
#include "core/base/parallel_for.hpp"
#include "core/base/seed.hpp"
#include "core/sim/crowd_alone.hpp"

namespace sfgm {

std::uint64_t trial_seed(std::uint64_t seed, const std::string& scenario_name, int trial) {
  const std::uint64_t h = fnv1a64(scenario_name.data(), scenario_name.size());
  return mix_seed(seed, h, static_cast<std::uint64_t>(trial));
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

}  // namespace sfgm
