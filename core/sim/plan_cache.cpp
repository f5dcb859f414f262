#include "core/sim/plan_cache.hpp"

#include <cstring>

#include "core/sim/obstacle_geometry.hpp"

namespace sfgm {
namespace {

void add_number(std::vector<std::uint64_t>& key, double v) {
  std::uint64_t bits = 0;
  std::memcpy(&bits, &v, sizeof bits);
  key.push_back(bits);
}

// The bits of every input the occupancy grid uses: bounds, cell size, obstacle outlines and kinds.
std::vector<std::uint64_t> map_key(const Scenario& s, double cell_m) {
  std::vector<std::uint64_t> key;
  for (const double v : {s.bounds.min.x(), s.bounds.min.y(), s.bounds.max.x(), s.bounds.max.y(), cell_m})
    add_number(key, v);
  for (const Obstacle& o : s.obstacles) {
    const std::vector<Vec2> outline = obstacle_outline(o);
    key.push_back((static_cast<std::uint64_t>(o.index()) << 2) | (obstacle_is_closed(o) ? 2u : 0u) |
                  (obstacle_is_solid(o) ? 1u : 0u));
    key.push_back(outline.size());
    for (const Vec2& p : outline) {
      add_number(key, p.x());
      add_number(key, p.y());
    }
  }
  return key;
}

// The map's key followed by the two points and the search's settings.
std::vector<std::uint64_t> plan_key(std::vector<std::uint64_t> key, const Vec2& from, const Vec2& to,
                                    const PlannerConfig& c) {
  for (const double v : {from.x(), from.y(), to.x(), to.y(), c.clearance_m, c.comfort_m, c.wall_cost})
    add_number(key, v);
  return key;
}

// The value under `key`, made by `make` outside the lock by the first thread that asks; the
// others wait for that one's result. `made` counts the makings; the map is emptied at `cap`.
template <class Value, class Make>
Value once(std::mutex& mutex, std::map<std::vector<std::uint64_t>, std::shared_future<Value>>& cache,
           std::vector<std::uint64_t> key, std::size_t cap, std::size_t& made, const Make& make) {
  std::promise<Value> promise;
  std::unique_lock<std::mutex> lock(mutex);
  if (const auto hit = cache.find(key); hit != cache.end()) {
    const std::shared_future<Value> pending = hit->second;
    lock.unlock();  // wait for the thread making it without holding the others up
    return pending.get();
  }
  if (cache.size() >= cap) cache.clear();  // futures already handed out stay valid
  cache.emplace(std::move(key), promise.get_future().share());
  ++made;
  lock.unlock();
  try {
    Value value = make();
    promise.set_value(value);
    return value;
  } catch (...) {
    promise.set_exception(std::current_exception());
    throw;
  }
}

}  // namespace

PlanCache::Grid PlanCache::grid(const Scenario& scenario, double cell_m) {
  return once<Grid>(mutex_, grids_, map_key(scenario, cell_m), kMaxGrids, built_,
                    [&] { return std::make_shared<const OccupancyGrid>(build_occupancy_grid(scenario, cell_m)); });
}

std::optional<Path> PlanCache::plan(const Scenario& scenario, const Vec2& from, const Vec2& to,
                                    const PlannerConfig& config) {
  return once<std::optional<Path>>(mutex_, plans_, plan_key(map_key(scenario, config.cell_m), from, to, config),
                                   kMaxPlans, made_,
                                   [&] { return plan_path(*grid(scenario, config.cell_m), from, to, config); });
}

std::shared_ptr<const SightLines> PlanCache::sight_lines(const Scenario& scenario) {
  // map_key's cell size is the grid's; 0 marks the sight lines (their own map of entries anyway).
  return once<std::shared_ptr<const SightLines>>(
      mutex_, sights_, map_key(scenario, 0.0), kMaxSights, sights_built_,
      [&] { return std::make_shared<const SightLines>(scenario.obstacles, scenario.bounds); });
}

std::shared_ptr<const NarrowPassageLayout> PlanCache::narrow_passages(const Scenario& scenario, const Path& path,
                                                                      double pass_width_m) {
  std::vector<std::uint64_t> key = map_key(scenario, 0.0);
  add_number(key, pass_width_m);
  key.push_back(path.points.size());
  for (const Vec2& p : path.points) {
    add_number(key, p.x());
    add_number(key, p.y());
  }
  return once<std::shared_ptr<const NarrowPassageLayout>>(
      mutex_, layouts_, std::move(key), kMaxLayouts, layouts_measured_, [&] {
        return std::make_shared<const NarrowPassageLayout>(
            measure_narrow_passages(path, *sight_lines(scenario), pass_width_m));
      });
}

std::size_t PlanCache::sight_lines_built() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return sights_built_;
}

std::size_t PlanCache::layouts_measured() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return layouts_measured_;
}

std::size_t PlanCache::plans_made() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return made_;
}

std::size_t PlanCache::grids_built() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return built_;
}

}  // namespace sfgm
