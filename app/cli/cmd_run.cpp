// `sfgm run SCENARIO`: one episode with fixed parameters; prints the metrics.
#include <iostream>

#include "app/cli/commands.hpp"
#include "app/cli/scenario_arg.hpp"
#include "core/io/output_path.hpp"
#include "core/sim/episode.hpp"
#include "core/learn/metrics.hpp"
#include "core/io/parameters_io.hpp"
#include "core/io/trajectory_io.hpp"

namespace sfgm::cli {
namespace {

struct RunOptions {
  std::string scenario;
  std::string params;
  std::uint64_t seed = 0;
  bool seed_given = false;
  std::string record;
  bool json = false;
};

void run(const RunOptions& o) {
  if (!o.record.empty()) check_output_path(o.record, {o.scenario});
  const Scenario scenario = load_scenario_or_exit(o.scenario);
  const SfgmParameters parameters = o.params.empty() ? default_parameters() : load_parameters(o.params);
  const std::uint64_t seed = o.seed_given ? o.seed : scenario.seed;
  const Trajectory trajectory = run_fixed_episode(scenario, seed, parameters);
  const EpisodeMetrics metrics = compute_metrics(trajectory);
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
  auto* cmd = app.add_subcommand("run", "Run one episode with fixed SFGM parameters and print its metrics");
  cmd->add_option("scenario", options->scenario, "Scenario JSON file")->required()->check(CLI::ExistingFile);
  cmd->add_option("--params", options->params, "Parameter JSON file (default: level 13 of 25 for all 12)")
      ->check(CLI::ExistingFile);
  cmd->add_option_function<std::uint64_t>(
      "--seed", [options](std::uint64_t s) { options->seed = s, options->seed_given = true; },
      "Random seed (default: the scenario's)");
  cmd->add_option("--record", options->record, "Write the trajectory as JSON Lines (docs/RECORDING.md)");
  cmd->add_flag("--json", options->json, "Print the metrics as one JSON object");
  cmd->callback([options] { run(*options); });
}

}  // namespace sfgm::cli
