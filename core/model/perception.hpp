#pragma once
// What the robot perceives of the others, as the model reads it: the closest dynamic obstacle
// (kappa) and the partner's position, walking and head directions. Plain data shared by the
// forces (eq. 2-15), the state (Table I) and the episode that senses them.
#include "core/base/vec2.hpp"

namespace sfgm {

struct DynamicObstacle {
  Vec2 position;
  double radius_m = 0.25;
};

struct PartnerObservation {
  Vec2 position;
  double movement_direction_rad = 0.0;  // world angle of the partner's walking direction
  double head_direction_rad = 0.0;      // world angle the partner's head points to
};

}  // namespace sfgm
