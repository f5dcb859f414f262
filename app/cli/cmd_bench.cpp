// `sfgm bench`: headless throughput with the full LRF on each shipped scenario.
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>

#include "core/base/source_dir.hpp"
#include "app/cli/commands.hpp"
#include "app/cli/scenario_arg.hpp"
#include "core/sim/episode.hpp"

namespace sfgm::cli {
namespace {

double peak_rss_mib() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_maxrss) / 1024.0;  // ru_maxrss is in KiB on Linux
}

struct BenchResult {
  double simulated_s = 0.0;
  double wall_s = 0.0;
  long decisions = 0;
  long physics_steps = 0;
  int episodes = 0;
};

// Runs fixed-parameter episodes (seeds 1, 2, ...) until `min_wall_s` has passed.
BenchResult bench_scenario(const Scenario& scenario, double min_wall_s) {
  EpisodeConfig config;
  config.record_frames = false;  // throughput of the simulation, not of recording
  const Decision decision = Decision::of_levels(mid_levels());
  BenchResult r;
  const auto start = std::chrono::steady_clock::now();
  do {
    Episode episode(scenario, static_cast<std::uint64_t>(r.episodes + 1), config);
    while (!episode.done()) episode.step(decision);
    r.simulated_s += episode.world().time_s();
    r.decisions += episode.decisions();
    ++r.episodes;
    r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  } while (r.wall_s < min_wall_s);
  const int substeps = static_cast<int>(std::lround(config.decision_period_s / config.physics_step_s));
  r.physics_steps = r.decisions * substeps;
  return r;
}

}  // namespace

void add_bench_command(CLI::App& app) {
  auto json = std::make_shared<bool>(false);
  auto seconds = std::make_shared<double>(1.0);
  auto files = std::make_shared<std::vector<std::string>>();
  auto* cmd = app.add_subcommand("bench", "Headless throughput with the full LRF on each shipped scenario");
  cmd->add_flag("--json", *json, "One JSON object keyed by scenario name");
  cmd->add_option("--seconds", *seconds, "Wall time per scenario (default 1 s)")->check(CLI::PositiveNumber);
  cmd->add_option("scenarios", *files, "Scenario files (default: every scenarios/*.json)");
  cmd->callback([json, seconds, files] {
    std::vector<std::string> list = *files;
    if (list.empty()) {
      for (const auto& entry : std::filesystem::directory_iterator(sfgm::data_dir() / "scenarios"))
        if (entry.path().extension() == ".json") list.push_back(entry.path().string());
      std::sort(list.begin(), list.end());
    }
    nlohmann::json out = nlohmann::json::object();
    if (!*json)
      std::cout << std::left << std::setw(16) << "scenario" << std::right << std::setw(14) << "real-time x"
                << std::setw(16) << "decisions/s" << std::setw(16) << "physics st/s" << std::setw(10) << "episodes"
                << std::setw(12) << "peak MiB" << "\n";
    for (const std::string& file : list) {
      const Scenario scenario = load_scenario_or_exit(file);
      const BenchResult r = bench_scenario(scenario, *seconds);
      const std::string name = std::filesystem::path(file).stem().string();
      const double rtf = r.simulated_s / r.wall_s;
      const double steps = static_cast<double>(r.decisions) / r.wall_s;
      const double physics = static_cast<double>(r.physics_steps) / r.wall_s;
      out[name] = {{"real_time_factor", rtf}, {"steps_per_s", steps}, {"physics_steps_per_s", physics},
                   {"episodes", r.episodes}, {"simulated_s", r.simulated_s}, {"wall_s", r.wall_s},
                   {"lrf", std::string(lrf_preset_name(scenario.lrf.preset))}, {"peak_rss_mib", peak_rss_mib()}};
      if (!*json)
        std::cout << std::left << std::setw(16) << name << std::right << std::fixed << std::setprecision(0)
                  << std::setw(14) << rtf << std::setw(16) << steps << std::setw(16) << physics << std::setw(10)
                  << r.episodes << std::setprecision(1) << std::setw(12) << peak_rss_mib() << "\n";
    }
    if (*json) std::cout << out.dump(2) << "\n";
  });
}

}  // namespace sfgm::cli
