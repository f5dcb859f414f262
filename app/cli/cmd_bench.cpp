// `sfgm bench`: headless throughput with the full LRF, against a naive Box2D program on the
// same scenario in the same run (so the ratio holds on a busy machine), optionally with the
// share of time per stage of a decision.
#include <sys/resource.h>
#include <time.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>

#include "app/cli/commands.hpp"
#include "app/cli/lrf_option.hpp"
#include "app/cli/option_range.hpp"
#include "app/cli/scenario_arg.hpp"
#include "core/base/source_dir.hpp"
#include "core/gen/crowd_plaza.hpp"
#include "core/io/scenario_io.hpp"
#include "core/sim/episode.hpp"
#include "core/sim/naive_world.hpp"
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

// This thread's processor time: on a shared machine, the wall time less the waits for a core.
double thread_cpu_s() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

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
    const double cpu_start = thread_cpu_s();
    do {
      if (!episode_ || episode_->done()) {
        if (episode_) simulated_s += episode_->world().time_s();
        episode_.emplace(scenario_, static_cast<std::uint64_t>(++episodes), config_);
        episode_->set_profile(profile_);
      }
      for (int i = 0; i < 16 && !episode_->done(); ++i, ++decisions) episode_->step(decision_);
    } while (seconds_since(start) < slice_s);
    wall_s += seconds_since(start);
    cpu_s += thread_cpu_s() - cpu_start;
  }
  double simulated_total_s() const { return simulated_s + (episode_ ? episode_->world().time_s() : 0.0); }
  int substeps() const { return physics_substeps(config_.decision_period_s, config_.physics_step_s); }

  long decisions = 0;
  int episodes = 0;
  double wall_s = 0.0, cpu_s = 0.0, simulated_s = 0.0;

 private:
  const Scenario& scenario_;
  EpisodeConfig config_;
  Decision decision_ = Decision::of_levels(mid_levels());
  StageProfile* profile_ = nullptr;
  std::optional<Episode> episode_;
};

// The naive program: a plain Box2D world of every body (core/sim/naive_world.hpp), two world
// steps and one b2World::RayCast closest-hit cast per beam each decision; the people walk at
// their speed on circles so the bodies stay awake. No pedestrian model, partner, forces,
// planner or learning.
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
        world_->scan(lrf_, scenario_.lrf.noise_stddev_m, rng_, scan_);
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
  std::optional<NaiveWorld> world_;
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
  std::string people_sweep_text;  // "25,50,...": the crowd sizes of the sweep (empty: the scenario files)
  double density_per_m2 = 0.1;
  std::uint64_t sweep_seed = 1;
  std::string save_plazas;  // a directory: each plaza also written there as plaza_<n>.json
};

// Each stage's share of the runner's wall time, and the rest as "other".
nlohmann::json stage_shares(const StageProfile& profile, double wall_s) {
  nlohmann::json shares = nlohmann::json::object();
  double staged = 0.0;
  for (std::size_t i = 0; i < kStageCount; ++i) {
    shares[std::string(stage_name(static_cast<Stage>(i)))] = profile.seconds[i] / wall_s;
    staged += profile.seconds[i];
  }
  shares["other"] = std::max(0.0, 1.0 - staged / wall_s);
  return shares;
}

void print_shares(const nlohmann::json& shares) {
  std::cout << "    ";
  for (const auto& [stage, share] : shares.items())
    std::cout << stage << " " << std::setprecision(1) << 100.0 * share.get<double>() << "%  ";
  std::cout << "\n";
}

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
    if (o.profile) row["profile"] = stage_shares(profile, ours.wall_s);
    out[name] = row;
    if (!o.json) {
      std::cout << std::left << std::setw(16) << name << std::right << std::fixed << std::setprecision(0)
                << std::setw(12) << rtf << std::setw(14) << rate << std::setw(14) << naive_rate << std::setprecision(2)
                << std::setw(9) << rate / naive_rate << "x" << std::setw(10) << ours.episodes << std::setprecision(1)
                << std::setw(10) << peak_rss_mib() << "\n";
      if (o.profile) print_shares(row["profile"]);
    }
  }
  if (o.json) std::cout << out.dump(2) << "\n";
}

// The exponent k of cost ~ n^k: least squares of log(seconds per decision) on log(people),
// over the sizes from 50 to 400 people (all of them when fewer than two are in that range).
double cost_exponent(const std::vector<std::pair<int, double>>& sizes, int& low, int& high) {
  std::vector<std::pair<int, double>> fit;
  for (const auto& s : sizes)
    if (s.first >= 50 && s.first <= 400) fit.push_back(s);
  if (fit.size() < 2) fit = sizes;
  double mx = 0, my = 0;
  for (const auto& [n, cost] : fit) mx += std::log(n), my += std::log(cost);
  mx /= static_cast<double>(fit.size()), my /= static_cast<double>(fit.size());
  double sxy = 0, sxx = 0;
  for (const auto& [n, cost] : fit) {
    sxy += (std::log(n) - mx) * (std::log(cost) - my);
    sxx += (std::log(n) - mx) * (std::log(n) - mx);
  }
  low = fit.front().first, high = fit.back().first;
  return sxx > 0.0 ? sxy / sxx : 0.0;
}

// "25,50,100" -> {25, 50, 100}; each a whole number of people from 1 to 100,000.
std::vector<int> sweep_sizes(const std::string& text) {
  std::vector<int> sizes;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ',');) {
    std::size_t used = 0;
    int n = 0;
    try {
      n = std::stoi(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != item.size() || n < 1 || n > 100000)
      throw CLI::ValidationError("--people-sweep",
                                 "'" + item + "' in '" + text + "' is not a number of people from 1 to 100000");
    sizes.push_back(n);
  }
  if (sizes.empty()) throw CLI::ValidationError("--people-sweep", "no crowd size given");
  std::sort(sizes.begin(), sizes.end());
  return sizes;
}

// --people-sweep: one seeded plaza of free walkers per size (core/gen/crowd_plaza.hpp), our
// program only, `--seconds` each.
void people_sweep(const BenchOptions& o, const std::vector<int>& sizes) {
  nlohmann::json rows = nlohmann::json::array();
  std::vector<std::pair<int, double>> costs;
  if (!o.json)
    std::cout << std::right << std::setw(7) << "people" << std::setw(10) << "plaza m" << std::setw(13) << "real-time x"
              << std::setw(14) << "decisions/s" << std::setw(14) << "us/decision" << std::setw(14) << "x per CPU s"
              << "\n";
  for (int people : sizes) {
    const Scenario scenario = generation::crowd_plaza({people, o.density_per_m2, o.sweep_seed});
    if (!o.save_plazas.empty()) {  // e.g. to open one in the studio
      std::filesystem::create_directories(o.save_plazas);
      save_scenario(scenario, std::filesystem::path(o.save_plazas) / (scenario.name + ".json"));
    }
    StageProfile profile;
    EpisodeRunner ours(scenario, o.lrf, o.profile ? &profile : nullptr);
    ours.run_for(o.seconds);
    const double rate = static_cast<double>(ours.decisions) / ours.wall_s;
    const double rtf = ours.simulated_total_s() / ours.wall_s;
    const double side = scenario.bounds.max.x() - scenario.bounds.min.x();
    costs.emplace_back(static_cast<int>(scenario.people.size()), 1.0 / rate);
    nlohmann::json row = {{"people", scenario.people.size()},
                          {"plaza_side_m", side},
                          {"real_time_factor", rtf},
                          {"decisions_per_s", rate},
                          {"seconds_per_decision", 1.0 / rate},
                          {"episodes", ours.episodes},
                          {"decisions", ours.decisions},
                          {"wall_s", ours.wall_s},
                          {"cpu_s", ours.cpu_s},
                          {"real_time_factor_per_cpu_s", ours.simulated_total_s() / ours.cpu_s}};
    if (o.profile) row["profile"] = stage_shares(profile, ours.wall_s);
    if (!o.json) {
      std::cout << std::setw(7) << scenario.people.size() << std::fixed << std::setprecision(1) << std::setw(10) << side
                << std::setprecision(0) << std::setw(13) << rtf << std::setw(14) << rate << std::setprecision(1)
                << std::setw(14) << 1e6 / rate << std::setprecision(0) << std::setw(14)
                << ours.simulated_total_s() / ours.cpu_s << "\n";
      if (o.profile) print_shares(row["profile"]);
    }
    rows.push_back(row);
  }
  int low = 0, high = 0;
  const double exponent = costs.size() >= 2 ? cost_exponent(costs, low, high) : 0.0;
  if (o.json) {
    std::cout << nlohmann::json({{"density_per_m2", o.density_per_m2},
                                 {"seed", o.sweep_seed},
                                 {"sizes", rows},
                                 {"cost_exponent", exponent},
                                 {"exponent_people", {low, high}}})
                     .dump(2)
              << "\n";
  } else if (costs.size() >= 2) {
    std::cout << "cost per decision grows like n^" << std::setprecision(2) << exponent << " (least squares on log-log, "
              << low << "-" << high << " people)\n";
  }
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
  cmd->add_option(
      "--people-sweep", o->people_sweep_text,
      "Crowd sizes, e.g. 25,50,100,200,400: a seeded open plaza of that many free walkers each, with the "
      "real-time factor, decisions/s and the exponent of the cost per decision (instead of scenario files)");
  cmd->add_option("--density", o->density_per_m2, "People per m^2 of the sweep's plazas (default 0.1)")
      ->check(number_in(0.001, 2.0));
  cmd->add_option("--sweep-seed", o->sweep_seed, "Seed of the sweep's plazas (default 1)");
  cmd->add_option("--save-plazas", o->save_plazas, "Also write each plaza of the sweep to DIR/plaza_<people>.json");
  cmd->callback([o] {
    if (o->people_sweep_text.empty()) return bench(*o);
    if (!o->files.empty())
      throw CLI::ValidationError("--people-sweep", "draws its own plazas: give no scenario files with it");
    people_sweep(*o, sweep_sizes(o->people_sweep_text));
  });
}

}  // namespace sfgm::cli
