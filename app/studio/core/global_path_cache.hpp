#pragma once
// The global path e0 follows, for episodes the studio shows but does not run (recordings,
// the training's live view): planned once per scenario, as the episode plans it at its
// start (Episode: plan_path from the robot's start to the goal), and kept.
#include <vector>

#include "core/base/scenario.hpp"

namespace sfgm::studio {

class GlobalPathCache {
 public:
  // Empty when the goal is unreachable (e0 then aims straight at it).
  const std::vector<Vec2>& path_for(const Scenario& scenario);

 private:
  struct Key {
    const Scenario* scenario = nullptr;
    Vec2 start{0, 0}, goal{0, 0};
    std::size_t obstacles = 0;
    bool operator==(const Key& o) const {
      return scenario == o.scenario && start == o.start && goal == o.goal && obstacles == o.obstacles;
    }
  };
  Key key_;
  bool valid_ = false;
  std::vector<Vec2> points_;
};

}  // namespace sfgm::studio
