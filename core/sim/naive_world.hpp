#pragma once
// A plain Box2D program's world, the reference `sfgm bench` measures against: every body of
// a scenario in one b2World (the obstacles, the robot, the partner and each person a dynamic
// disc), moved by the velocities it is given, and an LRF scan of one b2World::RayCast
// closest-hit cast per beam. No pedestrian model, partner model, forces, planner or learning.
// Box2D's types are only declared here, as in world.hpp.
#include <memory>
#include <random>
#include <vector>

#include "core/base/scenario.hpp"
#include "core/model/lrf.hpp"
#include "core/sim/agents.hpp"
#include "core/sim/robot_spec.hpp"

class b2Body;
class b2World;

namespace sfgm {

class NaiveWorld {
 public:
  explicit NaiveWorld(const Scenario& scenario, RobotSpec robot = {});
  ~NaiveWorld();
  NaiveWorld(const NaiveWorld&) = delete;
  NaiveWorld& operator=(const NaiveWorld&) = delete;

  double time_s() const { return time_s_; }
  int person_count() const { return static_cast<int>(people_.size()); }
  void command_person(int index, const Vec2& velocity);
  // Forward speed and turn rate, as World::command_robot (without its clamp).
  void command_robot(double forward_mps, double turn_rps);
  void step(double dt_s);
  // The robot's LRF: one b2World::RayCast per beam, the robot's own body ignored, and the noise
  // drawn as reference_scan draws it.
  void scan(const LrfModel& model, double noise_stddev_m, std::mt19937_64& rng, LrfScan& out) const;

 private:
  std::unique_ptr<b2World> physics_;
  std::vector<std::unique_ptr<BodyRef>> tags_;
  b2Body* robot_ = nullptr;
  std::vector<b2Body*> people_;
  double forward_mps_ = 0.0, turn_rps_ = 0.0;
  double time_s_ = 0.0;
};

}  // namespace sfgm
