#pragma once
// The people's bodies: discs that move by the velocities the crowd (or a replay) gives them,
// outside the rigid-body engine (docs/MODEL.md, "People's bodies"). After each step's move the
// overlaps of people with the obstacles, the robot, the partner and each other are undone by
// moving the people apart, as position-based crowd simulators do, and the velocity a person
// keeps is the motion he made. Contacts that begin are reported as the engine's contact
// listener reports the rigid bodies' ones. A crowd costs the people's count times the few
// neighbours each can touch, instead of a rigid-body engine's broad phase, islands and
// solver for every walker.
#include <cstdint>
#include <vector>

#include "core/base/scenario.hpp"
#include "core/sim/agents.hpp"
#include "core/sim/wall_geometry.hpp"

namespace sfgm {

struct PersonBody {
  Vec2 position{0, 0};
  Vec2 velocity{0, 0};  // commanded before a step; the motion made after it
  double radius_m = 0.25;
  bool present = true;     // false: parked far away, out of every contact and scan
  bool kinematic = false;  // replayed: goes to `target` each step, nothing pushes him
  Vec2 target{0, 0};
};

// The rigid bodies the people can touch besides the obstacles, as they stand after the
// engine's step: the robot's box and the partner's disc. Neither is pushed by the people.
struct GuidedBodies {
  bool robot_present = true;
  Pose robot{{0, 0}, 0.0};
  double robot_half_length_m = 0.0, robot_half_width_m = 0.0;
  bool partner_present = true;
  Vec2 partner{0, 0};
  double partner_radius_m = 0.25;
};

// The robot's box as the contacts test it: centre, axes, half sides and the radius of the
// circle round it.
struct RobotBox {
  bool present = false;
  Vec2 centre{0, 0}, axis{1, 0}, side{0, 1};
  double half_length_m = 0.0, half_width_m = 0.0, bound_m = 0.0;
};

class PeopleBodies {
 public:
  explicit PeopleBodies(const Scenario& scenario);

  std::vector<PersonBody>& bodies() { return bodies_; }
  const std::vector<PersonBody>& bodies() const { return bodies_; }

  // Moves every present person by dt_s, undoes the overlaps, sets each velocity to the motion
  // made, and appends the contacts that began (a is the robot, else the partner, else the
  // person of lower index; the obstacle is always b) at `time_s` to `events`.
  void step(double dt_s, double time_s, const GuidedBodies& guided, std::vector<CollisionEvent>& events);

 private:
  void find_close_pairs();
  void separate_pair(std::size_t i, std::size_t j);
  // Person i out of the robot, the partner and the obstacles (a replayed one stays), and what
  // he touches then into found_.
  void settle(std::size_t i, const GuidedBodies& guided, const RobotBox& robot, double time_s);
  // The people's pairs that touch into found_, then the contacts that began into `events`.
  void record_contacts(double time_s, std::vector<CollisionEvent>& events);

  const Scenario* scenario_;  // the World's, which owns this
  WallGeometry walls_;
  std::vector<PersonBody> bodies_;
  std::vector<Vec2> from_;  // where each stood before the step's move
  // Pairs of present people close enough to touch, lower index first, in ascending order.
  std::vector<std::pair<int, int>> close_;
  std::vector<int> by_x_;  // the people by x at the last step (find_close_pairs)
  // What touched at the end of the last step, as sorted keys (contact_key in people_bodies.cpp).
  std::vector<std::uint64_t> touching_, touching_now_;
  struct Found {
    std::uint64_t key = 0;
    CollisionEvent event;
  };
  std::vector<Found> found_;  // this step's contacts, before they are sorted
};

}  // namespace sfgm
