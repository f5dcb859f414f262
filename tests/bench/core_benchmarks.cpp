// Google Benchmark micro-benchmarks of the hot paths (speed targets live here and in
// `sfgm bench`, never in timed tests). Run: build/tests/sfgm_benchmarks
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <string>

#include "core/base/source_dir.hpp"
#include "core/gen/crowd_plaza.hpp"
#include "core/io/scenario_io.hpp"
#include "core/sim/crowd_neighbours.hpp"
#include "core/sim/episode.hpp"
#include "core/sim/narrow_passages.hpp"
#include "core/sim/path_planner.hpp"
#include "core/sim/plan_cache.hpp"
#include "core/sim/sight_lines.hpp"
#include "core/sim/stage_profile.hpp"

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
  sfgm::Mt19937_64 rng(1);
  for (auto _ : state) {
    scanner.scan(world, 0.01, &rng, scan);
    benchmark::DoNotOptimize(scan.ranges_m.data());
  }
  state.SetItemsProcessed(state.iterations() * model.beam_count);
}
BENCHMARK(BM_LrfScanUrg04lx);

// The range noise of a scan whose 683 beams all hit (a corridor): 342 Gaussian pairs.
void BM_LrfRangeNoise(benchmark::State& state) {
  const sfgm::LrfModel model = sfgm::lrf_model(sfgm::LrfPreset::urg_04lx);
  const std::vector<float> fraction(static_cast<std::size_t>(model.beam_count), 0.25f);
  sfgm::LrfScan scan;
  scan.hit_kinds.assign(fraction.size(), sfgm::HitKind::obstacle);
  sfgm::lrf_detail::NoisePairs pairs;
  sfgm::Mt19937_64 rng(1);
  for (auto _ : state) {
    sfgm::lrf_detail::finish_ranges_batched(model, fraction, 0.01, &rng, scan, pairs);
    benchmark::DoNotOptimize(scan.ranges_m.data());
  }
  state.SetItemsProcessed(state.iterations() * model.beam_count);
}
BENCHMARK(BM_LrfRangeNoise);

// The reference: one b2World::RayCast closest-hit cast per beam.
void BM_LrfReferenceScanUrg04lx(benchmark::State& state) {
  const sfgm::Scenario s = shipped("test_outdoor");
  const sfgm::World world(s);
  const sfgm::LrfModel model = sfgm::lrf_model(sfgm::LrfPreset::urg_04lx);
  sfgm::LrfScan scan;
  sfgm::Mt19937_64 rng(1);
  for (auto _ : state) {
    sfgm::reference_scan(world, model, 0.01, &rng, scan);
    benchmark::DoNotOptimize(scan.ranges_m.data());
  }
  state.SetItemsProcessed(state.iterations() * model.beam_count);
}
BENCHMARK(BM_LrfReferenceScanUrg04lx);

// A decision of the 20 x 20 m bench workload (4 boxes, 10 free persons), and the naive
// program's decision on it (two Box2D steps and the reference scan): their ratio is what
// `sfgm bench` reports.
sfgm::Scenario bench_workload() {
  return sfgm::load_scenario(sfgm::source_dir() / "scenarios" / "bench" / "bench_20x20.json");
}

void BM_DecisionStep20x20(benchmark::State& state) {
  const sfgm::Scenario s = bench_workload();
  sfgm::EpisodeConfig config;
  config.record_frames = false;
  const sfgm::Decision p = sfgm::Decision::of_levels(sfgm::mid_levels());
  std::uint64_t seed = 1;
  auto episode = std::make_unique<sfgm::Episode>(s, seed, config);
  for (auto _ : state) {
    if (episode->done()) episode = std::make_unique<sfgm::Episode>(s, ++seed, config);
    episode->step(p);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_DecisionStep20x20);

void BM_NaiveDecision20x20(benchmark::State& state) {
  const sfgm::Scenario s = bench_workload();
  const sfgm::LrfModel model = sfgm::lrf_model(s.lrf.preset);
  auto world = std::make_unique<sfgm::World>(s);
  sfgm::LrfScan scan;
  sfgm::Mt19937_64 rng(1);
  int steps = 0;
  for (auto _ : state) {
    if (++steps > 600) world = std::make_unique<sfgm::World>(s), steps = 0;
    for (int i = 0; i < world->person_count(); ++i)
      world->command_person(i, 1.2 * sfgm::unit_from_angle(0.7 * world->time_s() + i));
    world->command_robot(0.5, 0.3);
    world->step(0.05);
    world->step(0.05);
    sfgm::reference_scan(*world, model, s.lrf.noise_stddev_m, &rng, scan);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_NaiveDecision20x20);

// A decision of one shipped test scenario (0 test_outdoor, 1 test_narrow, 2 test_indoor).
void BM_DecisionStep(benchmark::State& state) {
  const char* names[] = {"test_outdoor", "test_narrow", "test_indoor"};
  const sfgm::Scenario s = shipped(names[state.range(0)]);
  sfgm::EpisodeConfig config;
  config.record_frames = false;
  config.plan_cache = std::make_shared<sfgm::PlanCache>();  // as `sfgm bench` runs them
  const sfgm::Decision d = sfgm::Decision::of_levels(sfgm::mid_levels());
  std::uint64_t seed = 1;
  auto episode = std::make_unique<sfgm::Episode>(s, seed, config);
  for (auto _ : state) {
    if (episode->done()) episode = std::make_unique<sfgm::Episode>(s, ++seed, config);
    episode->step(d);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_DecisionStep)->Arg(0)->Arg(1)->Arg(2);

// One physics step of test_outdoor's ten people (the pedestrian model alone, on the world as
// 5 s into an episode; Episode::advance calls it twice a decision).
void BM_CrowdStepOutdoor(benchmark::State& state) {
  const sfgm::Scenario s = shipped("test_outdoor");
  sfgm::EpisodeConfig config;
  config.record_frames = false;
  sfgm::Episode episode(s, 1, config);
  const sfgm::Decision d = sfgm::Decision::of_levels(sfgm::mid_levels());
  for (int i = 0; i < 50 && !episode.done(); ++i) episode.step(d);
  sfgm::Crowd crowd = episode.crowd();
  sfgm::Mt19937_64 rng(1);
  for (auto _ : state) benchmark::DoNotOptimize(crowd.update(episode.world(), config.physics_step_s, rng).data());
  state.SetItemsProcessed(state.iterations() * s.people.size());
}
BENCHMARK(BM_CrowdStepOutdoor);

// `sfgm bench --people-sweep`'s workload: a decision of a seeded open plaza of range(0) free
// walkers at 0.1 per m^2 (the full LRF). The cost per decision should grow about linearly.
void BM_DecisionPeopleSweep(benchmark::State& state) {
  const sfgm::Scenario s = sfgm::generation::crowd_plaza({static_cast<int>(state.range(0)), 0.1, 1});
  sfgm::EpisodeConfig config;
  config.record_frames = false;
  config.plan_cache = std::make_shared<sfgm::PlanCache>();
  const sfgm::Decision d = sfgm::Decision::of_levels(sfgm::mid_levels());
  std::uint64_t seed = 1;
  auto episode = std::make_unique<sfgm::Episode>(s, seed, config);
  for (auto _ : state) {
    if (episode->done()) episode = std::make_unique<sfgm::Episode>(s, ++seed, config);
    episode->step(d);
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["people"] = static_cast<double>(s.people.size());
}
BENCHMARK(BM_DecisionPeopleSweep)->Arg(25)->Arg(50)->Arg(100)->Arg(200)->Arg(400);

// One update of the pedestrian model alone on that plaza, 5 s into an episode: a decision of one
// physics step (its pair terms, then one sub-step's own terms).
void BM_CrowdStepPeopleSweep(benchmark::State& state) {
  const sfgm::Scenario s = sfgm::generation::crowd_plaza({static_cast<int>(state.range(0)), 0.1, 1});
  sfgm::EpisodeConfig config;
  config.record_frames = false;
  sfgm::Episode episode(s, 1, config);
  const sfgm::Decision d = sfgm::Decision::of_levels(sfgm::mid_levels());
  for (int i = 0; i < 50 && !episode.done(); ++i) episode.step(d);
  sfgm::Crowd crowd = episode.crowd();
  sfgm::Mt19937_64 rng(1);
  for (auto _ : state) benchmark::DoNotOptimize(crowd.update(episode.world(), config.physics_step_s, rng).data());
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(s.people.size()));
}
BENCHMARK(BM_CrowdStepPeopleSweep)->Arg(25)->Arg(50)->Arg(100)->Arg(200)->Arg(400);

// The crowd's neighbour lists alone (CrowdNeighbours::build, once per crowd update) on that
// plaza from 5 s into an episode: 64 snapshots a decision apart, in turn, each with the people,
// speed bounds and area the crowd hands it (one snapshot over and over would let the branch
// predictors learn it).
void BM_CrowdNeighboursBuild(benchmark::State& state) {
  const sfgm::Scenario s = sfgm::generation::crowd_plaza({static_cast<int>(state.range(0)), 0.1, 1});
  sfgm::EpisodeConfig config;
  config.record_frames = false;
  sfgm::Episode episode(s, 1, config);
  const sfgm::Decision d = sfgm::Decision::of_levels(sfgm::mid_levels());
  const sfgm::PedestrianModel model;
  std::vector<double> speed_bounds;
  for (const sfgm::PersonSpec& p : s.people)
    speed_bounds.push_back(p.speed_mps * std::max(1.0, model.yield_speed_share));
  std::vector<std::vector<sfgm::SocialAgent>> snapshots;
  for (int i = 0; i < 50 + 64 && !episode.done(); ++i) {
    episode.step(d);
    if (i < 50) continue;
    std::vector<sfgm::SocialAgent>& people = snapshots.emplace_back();
    for (int k = 0; k < episode.world().person_count(); ++k) {
      const sfgm::AgentState& p = episode.world().person(k);
      people.push_back({p.position, p.velocity, p.radius_m});
    }
  }
  if (snapshots.empty()) {
    state.SkipWithError("the episode ended within 5 s");
    return;
  }
  sfgm::CrowdNeighbours near;
  std::size_t next = 0, pairs = 0;
  for (auto _ : state) {
    near.build(snapshots[next], speed_bounds, model, s.bounds);
    next = next + 1 == snapshots.size() ? 0 : next + 1;
    pairs += near.pair_count();
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(s.people.size()));
  state.counters["pairs"] = static_cast<double>(pairs) / static_cast<double>(state.iterations());
}
BENCHMARK(BM_CrowdNeighboursBuild)->Arg(50)->Arg(100)->Arg(200)->Arg(400);

void BM_PlanPath(benchmark::State& state) {
  const sfgm::Scenario s = shipped("test_narrow");
  for (auto _ : state) benchmark::DoNotOptimize(sfgm::plan_path(s, s.robot_start.position, s.goal.position));
}
BENCHMARK(BM_PlanPath);

// A profiled decision of test_indoor, as `sfgm bench --profile` times it: the counters are each
// stage's share of the loop's wall time and "other", what no stage claims (set-up, recording;
// measured 0.08-0.17 of it on test_indoor). The stages are meant to cover the decision: other
// well under half.
void BM_ProfiledDecision(benchmark::State& state) {
  const sfgm::Scenario s = shipped("test_indoor");
  sfgm::EpisodeConfig config;
  config.record_frames = false;
  config.plan_cache = std::make_shared<sfgm::PlanCache>();
  const sfgm::Decision d = sfgm::Decision::of_levels(sfgm::mid_levels());
  sfgm::StageProfile profile;
  std::uint64_t seed = 1;
  auto episode = std::make_unique<sfgm::Episode>(s, seed, config);
  episode->set_profile(&profile);
  const auto start = std::chrono::steady_clock::now();
  for (auto _ : state) {
    if (episode->done()) {
      episode = std::make_unique<sfgm::Episode>(s, ++seed, config);
      episode->set_profile(&profile);
    }
    episode->step(d);
  }
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  double staged_s = 0.0;
  for (std::size_t i = 0; i < sfgm::kStageCount; ++i) {
    state.counters[std::string(sfgm::stage_name(static_cast<sfgm::Stage>(i)))] = profile.seconds[i] / wall_s;
    staged_s += profile.seconds[i];
  }
  state.counters["other"] = std::max(0.0, 1.0 - staged_s / wall_s);
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_ProfiledDecision);

// An episode's set-up on a plan cache that already holds the scenario's plans, sight lines and
// narrow passages (every trial of an evaluation after the first), and what the set-up built
// for itself before they were shared: the sight-line grid and the path's narrow passages
// (0 test_narrow, 1 test_outdoor). Their ratio is the share of a trial's set-up saved.
void BM_EpisodeSetUpSharedCache(benchmark::State& state) {
  const sfgm::Scenario s = shipped(state.range(0) == 0 ? "test_narrow" : "test_outdoor");
  sfgm::EpisodeConfig config;
  config.plan_cache = std::make_shared<sfgm::PlanCache>();
  std::uint64_t seed = 1;
  const sfgm::Episode warm(s, seed, config);
  for (auto _ : state) benchmark::DoNotOptimize(sfgm::Episode(s, ++seed, config).decisions());
}
BENCHMARK(BM_EpisodeSetUpSharedCache)->Arg(0)->Arg(1);

void BM_GuideRulesMapsBuilt(benchmark::State& state) {
  const sfgm::Scenario s = shipped(state.range(0) == 0 ? "test_narrow" : "test_outdoor");
  const sfgm::Episode episode(s, 1);
  for (auto _ : state) {
    const sfgm::SightLines sight(s.obstacles, s.bounds);
    benchmark::DoNotOptimize(
        sfgm::measure_narrow_passages(episode.planned_path(), sight, episode.config().pass_width_m).stretches.size());
  }
}
BENCHMARK(BM_GuideRulesMapsBuilt)->Arg(0)->Arg(1);

}  // namespace

BENCHMARK_MAIN();
