#include "app/studio/core/global_path_cache.hpp"

#include "core/sim/path_planner.hpp"

namespace sfgm::studio {

const std::vector<Vec2>& GlobalPathCache::path_for(const Scenario& scenario) {
  const Key key{&scenario, scenario.robot_start.position, scenario.goal.position, scenario.obstacles.size()};
  if (valid_ && key == key_) return points_;
  key_ = key;
  valid_ = true;
  points_.clear();
  if (auto path = plan_path(scenario, scenario.robot_start.position, scenario.goal.position)) points_ = path->points;
  return points_;
}

}  // namespace sfgm::studio
