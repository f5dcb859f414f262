#pragma once
// The physical world, built from a Scenario: Box2D bodies for the robot, the partner and the
// static obstacles, and the people as discs of their own (people_bodies.hpp), which touch
// all of them. World moves bodies by the velocities it is given and records contacts; it
// decides nothing (see episode.hpp for the step loop). The LRF scans
// it (lrf_scan.hpp). Box2D's types are only declared here: its header is included by the
// sources of core/sim alone, so no header outside core/sim reaches it.
#include <cstdint>
#include <memory>
#include <optional>
#include <random>
#include <vector>

#include "core/base/scenario.hpp"
#include "core/model/lrf.hpp"
#include "core/sim/agents.hpp"
#include "core/sim/people_bodies.hpp"
#include "core/sim/robot_spec.hpp"

class b2Body;
class b2Fixture;
class b2World;

namespace sfgm {

struct RayHit {
  double fraction = 1.0;
  HitKind kind = HitKind::none;
};

// What a beam hitting this fixture sees (none for the robot's own body).
HitKind hit_kind_of(const b2Fixture& fixture);

class World {
 public:
  explicit World(const Scenario& scenario, RobotSpec robot = {});
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  // Differential drive: forward speed and turn rate, clamped to the P3DX limits.
  void command_robot(double forward_mps, double turn_rps);
  void command_partner(const Vec2& velocity);
  void command_person(int index, const Vec2& velocity);
  // A person who leaves the scene (a route's end, scenario format 2): the body is taken out of
  // the physics (no contacts, no LRF hits) and parked far outside the bounds, so every
  // distance-based term of the others falls to nothing. There is no way back.
  void remove_person(int index);
  // The robot and the partner taken out the same way (no contacts, no LRF hits, parked far
  // away): the people on their own, for the rerun ped_extra_time_s compares with.
  void remove_robot_and_partner();
  bool person_present(int index) const;
  // Replayed people (scenario format 3, crowd_tracks; core/sim/replayed_crowd.hpp) follow the
  // scenario's people, from index replayed_begin(), one per track of each entry's replay in
  // order. Their bodies are kinematic: they push and are seen, nothing pushes them. Each
  // starts absent (parked and out of the physics as a person who left).
  int replayed_begin() const { return static_cast<int>(scenario_.people.size()); }
  // The next step of dt_s moves kinematic person `index` to `to`, exactly, at velocity
  // (to - position) / dt_s.
  void move_kinematic(int index, const Vec2& to, double dt_s);
  // A replayed person enters the scene at `at`, or leaves it (parked as by remove_person).
  void set_person_present(int index, bool present, const Vec2& at = {0.0, 0.0});
  // What a step refreshes of the people's and partner's states: everything, all but the
  // people's headings (an atan2 each, read only by recorded frames and drawing), or all but
  // both their headings, for a caller that steps again before anyone reads them
  // (Episode::advance's sub-steps); refresh_headings() catches them up.
  enum class Headings : std::uint8_t { refresh, partner_only, keep };
  void step(double dt_s, Headings headings = Headings::refresh);
  void refresh_headings();

  double time_s() const { return time_s_; }
  AgentState robot() const;
  const AgentState& partner() const { return partner_state_; }
  const AgentState& person(int index) const { return people_states_.at(static_cast<std::size_t>(index)); }
  int person_count() const { return static_cast<int>(people_states_.size()); }
  const RobotSpec& robot_spec() const { return robot_spec_; }
  const Scenario& scenario() const { return scenario_; }
  const std::vector<CollisionEvent>& collisions() const { return collisions_; }

  // One Box2D ray cast, closest hit, people included. `ignore_robot` skips the robot's own body.
  RayHit ray_cast(const Vec2& from, const Vec2& to, bool ignore_robot = true) const;
  // The people's part of a cast from p1 to p2 (float, as Box2D takes it): Box2D's circle cast
  // on each present person; a nearer hit than `fraction` lowers it and sets `kind`.
  void people_ray_cast(float p1x, float p1y, float p2x, float p2y, float& fraction, HitKind& kind) const;

  // Distance from a point to the nearest static obstacle surface (exact geometry;
  // for pedestrians and validation, not for the robot, which senses through the LRF).
  double distance_to_obstacles(const Vec2& point, Vec2* closest = nullptr) const;
  bool point_in_obstacle(const Vec2& point, double clearance_m = 0.0) const;

  // The rigid bodies: obstacles, robot and partner (not the people).
  const b2World& physics() const { return *physics_; }

 private:
  class ContactRecorder;
  Scenario scenario_;
  RobotSpec robot_spec_;
  double robot_radius_m_;  // of the disc round its footprint, as robot() reports it
  std::unique_ptr<b2World> physics_;
  std::unique_ptr<ContactRecorder> contacts_;
  PeopleBodies people_;                         // reads scenario_, declared before it
  std::vector<std::unique_ptr<BodyRef>> tags_;  // fixture user data, owned here
  b2Body* robot_ = nullptr;
  b2Body* partner_ = nullptr;
  std::vector<b2Body*> obstacles_;
  std::vector<CollisionEvent> collisions_;
  std::vector<std::pair<Vec2, Vec2>> segments_;  // obstacle outlines, for exact distances
  std::vector<std::pair<Vec2, double>> circles_;
  double time_s_ = 0.0;
  void refresh_agent_states(Headings headings = Headings::refresh);  // once per step: read many times
  void park(int index);
  AgentState partner_state_;
  std::vector<AgentState> people_states_;
  double robot_forward_mps_ = 0.0;
  double robot_turn_rps_ = 0.0;
};

}  // namespace sfgm
