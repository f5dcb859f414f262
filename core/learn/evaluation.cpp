#include "core/learn/evaluation.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <iterator>
#include <mutex>
#include <stdexcept>
#include <string_view>
#include <thread>
#include <type_traits>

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
        alone[k] = route_end_times_alone(s, trial_seed(config.seed, s.name, trial), s.time_limit_s,
                                         defaults.decision_period_s, defaults.physics_step_s);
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

namespace {

// How each number of EpisodeMetrics::members() enters a method's summary: its mean over all
// trials, or over the successful ones. The other metrics are named below as not averaged;
// success, status and the collisions are counted in summarise itself.
struct MeanOf {
  const char* metric;
  double MethodSummary::*mean;
  bool successes_only;
};
constexpr MeanOf kMeans[] = {
    {"time_s", &MethodSummary::time_mean_s, true},
    {"smoothness", &MethodSummary::smoothness_mean, false},
    {"path_length_m", &MethodSummary::path_length_mean_m, false},
    {"min_person_distance_m", &MethodSummary::min_person_distance_mean_m, false},
    {"intimate_time_s", &MethodSummary::intimate_time_mean_s, false},
    {"personal_time_s", &MethodSummary::personal_time_mean_s, false},
    {"partner_distance_mean_m", &MethodSummary::partner_distance_mean_m, false},
    {"partner_comfort_share", &MethodSummary::partner_comfort_share_mean, false},
    {"mean_jerk_mps3", &MethodSummary::mean_jerk_mps3, false},
    {"spl", &MethodSummary::spl_mean, false},
    {"time_ratio", &MethodSummary::time_ratio_mean, true},
    {"min_ttc_s", &MethodSummary::min_ttc_mean_s, false},
    {"near_misses", &MethodSummary::near_misses_mean, false},
    {"ped_extra_time_s", &MethodSummary::ped_extra_time_mean_s, false},
    {"give_ways", &MethodSummary::give_ways_mean, false},
    {"partner_max_lag_m", &MethodSummary::partner_max_lag_mean_m, false},
    {"wait_time_s", &MethodSummary::wait_time_mean_s, false},
};
// Per trial only (trials.csv, the paired tests), or counted from the status instead.
constexpr std::string_view kNotAveraged[] = {"heading_change_mean_deg", "heading_change_std_deg",
                                             "partner_lost_events",     "frames",
                                             "non_robot_contacts",      "planned_path_m"};

const MeanOf* mean_of(std::string_view metric) {
  for (const MeanOf& m : kMeans)
    if (metric == m.metric) return &m;
  if (std::find(std::begin(kNotAveraged), std::end(kNotAveraged), metric) == std::end(kNotAveraged))
    throw std::logic_error("summarise: metric " + std::string(metric) + " is neither averaged nor named as not");
  return nullptr;
}

// Adds trial e's numbers to the sums of m (divided in summarise).
void add_to_sums(const EpisodeMetrics& e, MethodSummary& m) {
  for_each_metric_field([&](const auto& field) {
    using T = std::decay_t<decltype(e.*field.member)>;
    if constexpr (std::is_same_v<T, double> || std::is_same_v<T, int>) {
      const MeanOf* mean = mean_of(field.name);
      if (mean && (e.success || !mean->successes_only)) m.*mean->mean += e.*field.member;
    }
  });
}

}  // namespace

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
    add_to_sums(e, m);
    for (const auto& [kind, n] : e.collisions_by_kind) m.collisions += n;
    m.partner_lost += e.status == "partner_lost" ? 1 : 0;
    m.timeouts += e.status == "timeout" ? 1 : 0;
  }
  for (MethodSummary& m : out) {
    m.success_percent = 100.0 * m.successes / m.trials;
    for (const MeanOf& mean : kMeans) {
      const int n = mean.successes_only ? m.successes : m.trials;
      m.*mean.mean = n > 0 ? m.*mean.mean / n : 0.0;
    }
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
