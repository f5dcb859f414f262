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

// One person's social-force terms of the pedestrian model (core/sim/pedestrians.hpp), per
// unit mass (m/s^2): what the studio's people-forces layer draws. Their sum is the
// acceleration the person's model applies.
struct PersonForces {
  Vec2 goal{0, 0};          // (headway v0 e - v) / tau: towards the current goal
  Vec2 people{0, 0};        // repulsion from the other people and the partner
  Vec2 robot{0, 0};         // repulsion from the robot (stronger, longer-ranged)
  Vec2 anticipation{0, 0};  // collision anticipation: stepping aside for whoever comes
  Vec2 walls{0, 0};         // repulsion from the walls and obstacles
};

// An outside hand on one person or the partner (the studio's drag to perturb, as the Box2D
// testbed's mouse joint): while set, every physics sub-step commands that agent towards
// `target_m` with velocity (target - position) / time_constant_s, at most max_speed_mps,
// instead of its own model. Its contacts are still resolved (Box2D for the partner, the
// people's bodies for a person), so it can push and be hit.
struct Hand {
  enum class Agent { person, partner };
  Agent agent = Agent::person;
  int person = 0;  // index into the scenario's people (agent == person)
  Vec2 target_m{0, 0};
  double time_constant_s = 0.15;
  double max_speed_mps = 3.0;
};

}  // namespace sfgm
