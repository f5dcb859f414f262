// Google Benchmark micro-benchmarks of the hot paths (speed targets live here and in
// `sfgm bench`, never in timed tests). Run: build/tests/sfgm_benchmarks
#include <benchmark/benchmark.h>

#include "core/base/source_dir.hpp"
#include "core/sim/episode.hpp"
#include "core/sim/path_planner.hpp"
#include "core/io/scenario_io.hpp"

namespace {

sfgm::Scenario shipped(const char* name) {
  return sfgm::load_scenario(sfgm::source_dir() / "scenarios" / (std::string(name) + ".json"));
}

void BM_LrfScanUrg04lx(benchmark::State& state) {
  const sfgm::Scenario s = shipped("test_outdoor");
  const sfgm::World world(s);
  const sfgm::LrfModel model = sfgm::lrf_model(sfgm::LrfPreset::urg_04lx);
  sfgm::LrfScanner scanner(world, model);
  sfgm::LrfScan scan;
  std::mt19937_64 rng(1);
  for (auto _ : state) {
    scanner.scan(world, 0.01, &rng, scan);
    benchmark::DoNotOptimize(scan.ranges_m.data());
  }
  state.SetItemsProcessed(state.iterations() * model.beam_count);
}
BENCHMARK(BM_LrfScanUrg04lx);

void BM_DecisionStep(benchmark::State& state) {
  const sfgm::Scenario s = shipped("test_outdoor");
  sfgm::EpisodeConfig config;
  config.record_frames = false;
  const sfgm::SfgmParameters p = sfgm::default_parameters();
  std::uint64_t seed = 1;
  auto episode = std::make_unique<sfgm::Episode>(s, seed, config);
  for (auto _ : state) {
    if (episode->done()) episode = std::make_unique<sfgm::Episode>(s, ++seed, config);
    episode->step(p);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_DecisionStep);

void BM_PlanPath(benchmark::State& state) {
  const sfgm::Scenario s = shipped("test_narrow");
  for (auto _ : state) benchmark::DoNotOptimize(sfgm::plan_path(s, s.robot_start.position, s.goal.position));
}
BENCHMARK(BM_PlanPath);

}  // namespace

BENCHMARK_MAIN();
