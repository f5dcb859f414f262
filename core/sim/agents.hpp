#pragma once
// The agents' plain state, as the world reports it and frames record it: who a body is,
// where it is, what touched what. No Box2D here, so recordings, drawing and the editor can
// read agents without the physics engine.
#include <cstdint>

#include "core/base/vec2.hpp"

namespace sfgm {

enum class BodyKind : std::uint8_t { robot, partner, person, obstacle };

struct BodyRef {
  BodyKind kind = BodyKind::obstacle;
  int index = 0;  // person index, obstacle index; 0 for robot and partner
};

struct CollisionEvent {
  double time_s = 0.0;
  BodyRef a, b;  // a is the robot whenever the robot is involved
  Vec2 point{0, 0};
};

struct AgentState {
  Vec2 position{0, 0};
  Vec2 velocity{0, 0};
  double heading_rad = 0.0;
  double radius_m = 0.25;
};

}  // namespace sfgm
