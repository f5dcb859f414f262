#pragma once
// The global path is planned once per scenario, not every episode: it depends only on the
// static map, the start, the goal and the planner settings, so episodes of one scenario
// (training, evaluation trials, tuning candidates) share it. Keyed by the exact bits of
// everything plan_path reads, so a cached plan is the very plan plan_path would make and
// trajectories stay bit-identical; an edited scenario has another key. The occupancy grid is
// kept per map too, so the plans on one map (e0's path and the measures' shortest path) build
// it once. So are the obstacles' sight-line grid (SightLines) and the path's narrow passages
// (NarrowPassageLayout): they depend only on the map and the plan, so an evaluation builds
// them once per scenario, not once per trial. Thread-safe, for the parallel evaluation: a thread that asks for a plan
// or a grid being made waits for it instead of making it again. Owned by whoever runs the episodes (no global cache).
#include <cstddef>
#include <cstdint>
#include <future>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <vector>

#include "core/sim/narrow_passages.hpp"
#include "core/sim/path_planner.hpp"
#include "core/sim/sight_lines.hpp"

namespace sfgm {

class PlanCache {
 public:
  std::optional<Path> plan(const Scenario& scenario, const Vec2& from, const Vec2& to, const PlannerConfig& config);
  std::size_t plans_made() const;   // paths searched so far (the misses)
  std::size_t grids_built() const;  // occupancy grids built so far
  // The sight-line grid of the scenario's obstacles and bounds.
  std::shared_ptr<const SightLines> sight_lines(const Scenario& scenario);
  // The narrow passages of `path` on the scenario's map (its sight lines) for this passing width.
  std::shared_ptr<const NarrowPassageLayout> narrow_passages(const Scenario& scenario, const Path& path,
                                                             double pass_width_m);
  std::size_t sight_lines_built() const;  // sight-line grids built so far
  std::size_t layouts_measured() const;   // narrow-passage layouts measured so far

 private:
  using Key = std::vector<std::uint64_t>;
  using Grid = std::shared_ptr<const OccupancyGrid>;
  Grid grid(const Scenario& scenario, double cell_m);

  static constexpr std::size_t kMaxPlans = 1024;  // a generated curriculum of many scenarios stays bounded
  static constexpr std::size_t kMaxGrids = 2;     // up to 16 MB each; an episode plans on at most two maps
  static constexpr std::size_t kMaxSights = 8;    // up to 4 MB of offsets each; one per scenario
  static constexpr std::size_t kMaxLayouts = 64;  // a sample per 0.1 m of path each
  mutable std::mutex mutex_;
  std::map<Key, std::shared_future<std::optional<Path>>> plans_;
  std::map<Key, std::shared_future<Grid>> grids_;
  std::map<Key, std::shared_future<std::shared_ptr<const SightLines>>> sights_;
  std::map<Key, std::shared_future<std::shared_ptr<const NarrowPassageLayout>>> layouts_;
  std::size_t made_ = 0, built_ = 0, sights_built_ = 0, layouts_measured_ = 0;
};

}  // namespace sfgm
