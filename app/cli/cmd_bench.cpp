// `sfgm bench`: headless throughput with the full LRF, against a naive Box2D program on the
// same scenario in the same run (so the ratio holds on a busy machine), optionally with the
// share of time per stage of a decision.
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <optional>

#include "app/cli/commands.hpp"
#include "app/cli/lrf_option.hpp"
#include "app/cli/option_range.hpp"
#include "app/cli/scenario_arg.hpp"
#include "core/base/source_dir.hpp"
#include "core/sim/episode.hpp"
#include "core/sim/stage_profile.hpp"

namespace sfgm::cli {
namespace {

using Clock = std::chrono::steady_clock;

double peak_rss_mib() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_maxrss) / 1024.0;  // ru_maxrss is in KiB on Linux
}

double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

// Fixed-parameter episodes (seeds 1, 2, ...), run in slices.
class EpisodeRunner {
 public:
  EpisodeRunner(const Scenario& scenario, LrfMethod lrf, StageProfile* profile) : scenario_(scenario) {
    config_.record_frames = false;  // throughput of the simulation, not of recording
    config_.lrf_method = lrf;
    // Episodes of one scenario share its global path, as in training and evaluation.
    config_.plan_cache = std::make_shared<PlanCache>();
    profile_ = profile;
  }
  void run_for(double slice_s) {
    const auto start = Clock::now();
    do {
      if (!episode_ || episode_->done()) {
        if (episode_) simulated_s += episode_->world().time_s();
        episode_.emplace(scenario_, static_cast<std::uint64_t>(++episodes), config_);
        episode_->set_profile(profile_);
      }
      for (int i = 0; i < 16 && !episode_->done(); ++i, ++decisions) episode_->step(decision_);
    } while (seconds_since(start) < slice_s);
    wall_s += seconds_since(start);
  }
  double simulated_total_s() const { return simulated_s + (episode_ ? episode_->world().time_s() : 0.0); }
  int substeps() const { return static_cast<int>(std::lround(config_.decision_period_s / config_.physics_step_s)); }

  long decisions = 0;
  int episodes = 0;
  double wall_s = 0.0, simulated_s = 0.0;

 private:
  const Scenario& scenario_;
  EpisodeConfig config_;
  Decision decision_ = Decision::of_levels(mid_levels());
  StageProfile* profile_ = nullptr;
  std::optional<Episode> episode_;
};

// The naive program: the same Box2D world, two world steps and one b2World::RayCast
// closest-hit cast per beam each decision; the people walk at their speed on circles so the
// bodies stay awake. No pedestrian model, partner, forces, planner or learning.
class NaiveRunner {
 public:
  explicit NaiveRunner(const Scenario& scenario) : scenario_(scenario), lrf_(lrf_model(scenario.lrf.preset)) {}
  void run_for(double slice_s) {
    const auto start = Clock::now();
    const long limit = std::lround(scenario_.time_limit_s / 0.1);
    do {
      for (int i = 0; i < 16; ++i, ++decisions) {
        if (!world_ || steps_ >= limit) world_.emplace(scenario_), steps_ = 0;
        const double t = world_->time_s();
        // The scenario's people only: replayed ones (format 3) stay out of the naive world.
        for (int p = 0; p < static_cast<int>(scenario_.people.size()); ++p)
          world_->command_person(
              p, scenario_.people[static_cast<std::size_t>(p)].speed_mps * unit_from_angle(0.7 * t + p));
        world_->command_robot(0.5, 0.3);
        world_->step(0.05);
        world_->step(0.05);
        reference_scan(*world_, lrf_, scenario_.lrf.noise_stddev_m, &rng_, scan_);
        ++steps_;
      }
    } while (seconds_since(start) < slice_s);
    wall_s += seconds_since(start);
  }
  long decisions = 0;
  double wall_s = 0.0;

 private:
  const Scenario& scenario_;
  LrfModel lrf_;
  std::optional<World> world_;
  long steps_ = 0;
  std::mt19937_64 rng_{1};
  LrfScan scan_;
};

struct BenchOptions {
  bool json = false;
  bool profile = false;
  double seconds = 1.0;
  LrfMethod lrf = LrfMethod::analytic;
  std::vector<std::string> files;
};

std::vector<std::string> default_files() {
  std::vector<std::string> list;
  for (const auto& dir : {data_dir() / "scenarios", data_dir() / "scenarios" / "bench"})
    for (const auto& entry : std::filesystem::directory_iterator(dir))
      if (entry.path().extension() == ".json") list.push_back(entry.path().string());
  std::sort(list.begin(), list.end());
  return list;
}

void bench(const BenchOptions& o) {
  const std::vector<std::string> list = o.files.empty() ? default_files() : o.files;
  nlohmann::json out = nlohmann::json::object();
  if (!o.json)
    std::cout << std::left << std::setw(16) << "scenario" << std::right << std::setw(12) << "real-time x"
              << std::setw(14) << "decisions/s" << std::setw(14) << "naive dec/s" << std::setw(10) << "ratio"
              << std::setw(10) << "episodes" << std::setw(10) << "peak MiB"
              << "\n";
  for (const std::string& file : list) {
    const Scenario scenario = load_scenario_or_exit(file);
    StageProfile profile;
    EpisodeRunner ours(scenario, o.lrf, o.profile ? &profile : nullptr);
    NaiveRunner naive(scenario);
    // Interleaved slices: both see the same load on a busy machine.
    constexpr int kSlices = 10;
    for (int s = 0; s < kSlices; ++s) {
      ours.run_for(0.5 * o.seconds / kSlices);
      naive.run_for(0.5 * o.seconds / kSlices);
    }
    const std::string name = std::filesystem::path(file).stem().string();
    const double rate = static_cast<double>(ours.decisions) / ours.wall_s;
    const double naive_rate = static_cast<double>(naive.decisions) / naive.wall_s;
    const double rtf = ours.simulated_total_s() / ours.wall_s;
    nlohmann::json row = {{"real_time_factor", rtf},
                          {"steps_per_s", rate},
                          {"naive_steps_per_s", naive_rate},
                          {"ratio_to_naive", rate / naive_rate},
                          {"physics_steps_per_s", rate * ours.substeps()},
                          {"episodes", ours.episodes},
                          {"decisions", ours.decisions},
                          {"wall_s", ours.wall_s},
                          {"naive_wall_s", naive.wall_s},
                          {"lrf", std::string(lrf_preset_name(scenario.lrf.preset))},
                          {"lrf_method", o.lrf == LrfMethod::box2d ? "box2d" : "analytic"},
                          {"peak_rss_mib", peak_rss_mib()}};
    if (o.profile) {
      nlohmann::json shares = nlohmann::json::object();
      double staged = 0.0;
      for (std::size_t i = 0; i < kStageCount; ++i) {
        shares[std::string(stage_name(static_cast<Stage>(i)))] = profile.seconds[i] / ours.wall_s;
        staged += profile.seconds[i];
      }
      shares["other"] = std::max(0.0, 1.0 - staged / ours.wall_s);
      row["profile"] = shares;
    }
    out[name] = row;
    if (!o.json) {
      std::cout << std::left << std::setw(16) << name << std::right << std::fixed << std::setprecision(0)
                << std::setw(12) << rtf << std::setw(14) << rate << std::setw(14) << naive_rate << std::setprecision(2)
                << std::setw(9) << rate / naive_rate << "x" << std::setw(10) << ours.episodes << std::setprecision(1)
                << std::setw(10) << peak_rss_mib() << "\n";
      if (o.profile) {
        std::cout << "    ";
        for (const auto& [stage, share] : row["profile"].items())
          std::cout << stage << " " << std::setprecision(1) << 100.0 * share.get<double>() << "%  ";
        std::cout << "\n";
      }
    }
  }
  if (o.json) std::cout << out.dump(2) << "\n";
}

}  // namespace

void add_bench_command(CLI::App& app) {
  auto o = std::make_shared<BenchOptions>();
  auto* cmd = app.add_subcommand(
      "bench", "Headless throughput with the full LRF, and the ratio to a naive Box2D program in the same run");
  cmd->add_flag("--json", o->json, "One JSON object keyed by scenario name");
  cmd->add_flag("--profile", o->profile, "Share of time per stage of a decision (scan, pedestrians, ...)");
  cmd->add_option("--seconds", o->seconds, "Wall time per scenario, half of it for the naive program (default 1 s)")
      ->check(number_in(0.001, 3600));
  add_lrf_reference_option(cmd, o->lrf);
  cmd->add_option("scenarios", o->files, "Scenario files (default: scenarios/*.json and scenarios/bench/*.json)");
  cmd->callback([o] { bench(*o); });
}

}  // namespace sfgm::cli
