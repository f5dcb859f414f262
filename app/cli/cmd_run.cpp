// `sfgm run SCENARIO`: one episode with fixed parameters, a trained policy or random levels;
// prints the metrics.
#include <algorithm>
#include <cmath>
#include <iostream>
#include <vector>

#include "app/cli/commands.hpp"
#include "app/cli/lrf_option.hpp"
#include "app/cli/option_range.hpp"
#include "app/cli/progress_line.hpp"
#include "app/cli/scenario_arg.hpp"
#include "core/io/output_path.hpp"
#include "core/io/parameters_io.hpp"
#include "core/io/policy_io.hpp"
#include "core/io/trajectory_io.hpp"
#include "core/learn/metrics.hpp"
#include "core/learn/parameter_source.hpp"
#include "core/sim/crowd_alone.hpp"
#include "core/sim/episode.hpp"

namespace sfgm::cli {
namespace {

struct RunOptions {
  std::string scenario;
  std::string params;
  std::string policy;
  bool random_levels = false;
  std::uint64_t seed = 0;
  bool seed_given = false;
  std::string record;
  bool json = false;
  bool progress = false;
  LrfMethod lrf = LrfMethod::analytic;
};

void run(const RunOptions& o) {
  if (!o.record.empty()) check_output_path(o.record, {o.scenario, o.params, o.policy});
  const Scenario scenario = load_scenario_or_exit(o.scenario);
  const std::uint64_t seed = o.seed_given ? o.seed : scenario.seed;
  std::unique_ptr<ParameterSource> source;
  if (!o.policy.empty()) {
    Policy policy = load_policy(o.policy);
    source = std::make_unique<GreedyPolicySource>(std::make_shared<const QLearner>(std::move(policy.learner)));
  } else if (o.random_levels) {
    source = std::make_unique<RandomSource>(seed);
  } else {
    source = std::make_unique<FixedSource>(
        Decision::of_parameters(o.params.empty() ? default_parameters() : load_parameters(o.params)));
  }
  EpisodeConfig config;
  config.lrf_method = o.lrf;
  // A long episode (an hour of a thousand people takes minutes) shows how far it is, on a
  // terminal or with --progress; the same loop as run_episode, so the same trajectory.
  const std::size_t total_s = static_cast<std::size_t>(std::ceil(scenario.time_limit_s));
  const auto seconds = [total_s](double t) { return std::min(total_s, static_cast<std::size_t>(std::max(0.0, t))); };
  Episode episode(scenario, seed, config);
  {
    ProgressLine line("episode", o.progress, "simulated s");
    while (!episode.done()) {
      const Frame& frame = episode.step(source->decide(episode.observation()));
      line.update(episode.done() ? total_s : seconds(frame.time_s), total_s);
    }
  }
  const Trajectory& trajectory = episode.trajectory();
  EpisodeMetrics metrics = compute_metrics(trajectory);
  std::vector<double> alone;
  {
    ProgressLine line("people alone (ped_extra_time_s)", o.progress, "simulated s");
    const EpisodeConfig defaults;
    alone = route_end_times_alone(scenario, seed, scenario.time_limit_s, defaults.decision_period_s,
                                  defaults.physics_step_s, [&](double t) { line.update(seconds(t), total_s); });
  }
  add_ped_extra_time(scenario, trajectory, alone, metrics);
  if (!o.record.empty()) write_trajectory(trajectory, scenario, o.record);
  if (o.json) {
    nlohmann::json j = metrics_to_json(metrics);
    j["scenario"] = scenario.name;
    j["seed"] = seed;
    j["frames"] = trajectory.frames.size();
    j["trajectory_hash"] = trajectory_hash(trajectory);
    std::cout << j.dump() << "\n";
  } else {
    std::cout << "scenario  " << scenario.name << " (" << o.scenario << "), seed " << seed << "\n"
              << metrics_table(metrics);
    if (!o.record.empty()) std::cout << "recorded  " << trajectory.frames.size() << " frames to " << o.record << "\n";
  }
}

}  // namespace

void add_run_command(CLI::App& app) {
  auto options = std::make_shared<RunOptions>();
  auto* cmd = app.add_subcommand("run", "Run one episode and print its metrics");
  cmd->add_option("scenario", options->scenario, "Scenario JSON file")->required()->check(CLI::ExistingFile);
  cmd->add_option("--params", options->params, "Parameter JSON file (default: level 13 of 25 for all 12)")
      ->check(CLI::ExistingFile);
  auto* policy =
      cmd->add_option("--policy", options->policy, "Trained policy: its greedy decisions instead of fixed parameters")
          ->check(CLI::ExistingFile);
  cmd->add_flag("--random-levels", options->random_levels,
                "Uniform random levels per state, from the seed (a baseline)")
      ->excludes(policy);
  cmd->get_option("--params")->excludes(policy);
  cmd->add_option_function<std::uint64_t>(
         "--seed", [options](std::uint64_t s) { options->seed = s, options->seed_given = true; },
         "Random seed (default: the scenario's)")
      ->check(seed_value());
  cmd->add_option("--record", options->record, "Write the trajectory as JSON Lines (docs/RECORDING.md)");
  cmd->add_flag("--json", options->json, "Print the metrics as one JSON object");
  cmd->add_flag("--progress", options->progress,
                "Show the episode's progress on stderr also when it is not a terminal (a log)");
  add_lrf_reference_option(cmd, options->lrf);
  cmd->callback([options] { run(*options); });
}

}  // namespace sfgm::cli
