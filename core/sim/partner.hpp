#pragma once
// The guided partner (Sec. IV-B): follows the robot from behind at a random speed in
// [0, max] re-drawn at random moments, steering round obstacles; the head turns by one
// of three models drawn per episode. Exposes the features rho, alpha, beta.
#include <cmath>
#include <cstddef>
#include <deque>
#include <random>

#include "core/base/mt19937_64.hpp"
#include "core/base/scenario.hpp"
#include "core/model/forces.hpp"
#include "core/sim/pedestrians.hpp"

namespace sfgm {

class World;

enum class HeadModel { look_at_robot, sinusoidal, sigmoid_turn };

struct PartnerFeatures {
  double rho_m = 0.0;  // distance robot-partner
  // Relative angles in (-pi, pi]: 0 = walking towards / looking at the robot, pi = away.
  double alpha_rad = 0.0;               // walking direction - bearing(partner -> robot)
  double beta_rad = 0.0;                // head direction - bearing(partner -> robot)
  double phi_rad = 0.0;                 // world bearing of the partner seen from the robot
  double movement_direction_rad = 0.0;  // world angle
  double head_direction_rad = 0.0;      // world angle
  double speed_mps = 0.0;
};

struct PartnerBehaviour {
  HeadModel head_model = HeadModel::look_at_robot;
  double head_start_s = 0.0;        // when the sinusoid / sigmoid begins
  double head_amplitude_rad = 0.0;  // sinusoid amplitude or sigmoid target offset
  double head_period_s = 4.0;       // sinusoid period
  double head_steepness = 2.0;      // sigmoid steepness, 1/s
};

// How the partner walks; the defaults are the project's reading of Sec. IV-B (docs/MODEL.md).
struct PartnerModel {
  double relaxation_time_s = 0.5;
  double stop_distance_m = 1.0;       // never walks towards the robot when closer than this
  double slow_down_range_m = 0.6;     // full speed beyond stop_distance + this
  double breadcrumb_spacing_m = 0.2;  // the robot's path, sampled every this
  double breadcrumb_reach_m = 0.35;   // a breadcrumb this close counts as reached,
  double breadcrumb_abreast_m = 1.0;  // and one this close once he is abreast of it
  std::size_t max_breadcrumbs = 5000;
  double speed_interval_min_s = 2.0;  // a new speed is drawn after U[min, max] seconds
  double speed_interval_max_s = 6.0;
  double moving_threshold_mps = 0.05;  // slower than this keeps the last movement direction
  double robot_clearance_m = 0.3;      // passing clearance when the robot comes at him
  // Head models, drawn per episode.
  double head_start_max_s = 8.0;  // t0 ~ U[0, max]
  double sinusoid_amplitude_min_rad = 30.0 * kPi / 180.0;
  double sinusoid_amplitude_max_rad = 80.0 * kPi / 180.0;
  double sinusoid_period_min_s = 2.0;
  double sinusoid_period_max_s = 6.0;
  double sigmoid_offset_min_rad = 45.0 * kPi / 180.0;  // |offset|, either side
  double sigmoid_offset_max_rad = 120.0 * kPi / 180.0;
  double sigmoid_steepness_min = 1.5;  // 1/s
  double sigmoid_steepness_max = 3.0;
  // Stop-and-look pauses (format 3, PartnerBehaviourSpec): he looks this far aside, either side.
  double look_aside_min_rad = 45.0 * kPi / 180.0;
  double look_aside_max_rad = 90.0 * kPi / 180.0;
  PedestrianModel social;  // wall and people repulsion, as for the other people
};

class Partner {
 public:
  Partner(const Scenario& scenario, Mt19937_64& rng, PartnerModel model = {});
  // Replaces the drawn head model (tests, the studio's "what if").
  void set_behaviour(const PartnerBehaviour& behaviour) { behaviour_ = behaviour; }
  // The head's angle from the line partner -> robot at time t (0 before head_start_s).
  double head_offset_rad(double time_s) const;
  const PartnerModel& model() const { return model_; }
  const std::deque<Vec2>& robot_trail() const { return robot_trail_; }

  // The partner's velocity for the next physics step; updates speed draws and head.
  Vec2 update(const World& world, double dt_s, Mt19937_64& rng);

  PartnerFeatures features(const World& world) const;
  PartnerObservation observation(const World& world) const;
  // The same from features(world) already taken (Episode::sense has them: no second pass).
  PartnerObservation observation(const World& world, const PartnerFeatures& features) const;
  const PartnerBehaviour& behaviour() const { return behaviour_; }
  double commanded_speed_mps() const { return speed_mps_; }
  // In a stop-and-look pause at this time (format 3): he stands and looks aside.
  bool pausing(double time_s) const { return time_s >= pause_start_s_ && time_s < pause_end_s_; }

 private:
  PartnerSpec spec_;  // a copy: the partner never dangles on a moved scenario
  PartnerModel model_;
  WallGeometry walls_;
  PartnerBehaviour behaviour_;
  double speed_mps_ = 0.0;
  double next_speed_change_s_ = 0.0;
  // Stop-and-look pauses (only when the scenario asks for them): the present or next one.
  void draw_next_pause(double after_s, Mt19937_64& rng);
  double pause_start_s_ = INFINITY;
  double pause_end_s_ = INFINITY;
  double look_aside_rad_ = 0.0;
  // The way he last walked: his last commanded velocity above the moving threshold (at first,
  // towards the robot). Its angle, the movement direction, is taken when features() reads it,
  // not on every physics step (an atan2 a step saved; the same atan2 of the same vector).
  Vec2 last_walk_{1.0, 0.0};
  double movement_direction_rad() const { return angle_of(last_walk_); }
  Vec2 velocity_{0, 0};
  std::deque<Vec2> robot_trail_;  // breadcrumbs: the partner walks the robot's path
};

}  // namespace sfgm
