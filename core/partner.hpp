#pragma once
// The guided partner (Sec. IV-B): follows the robot from behind at a random speed in
// [0, max] re-drawn at random moments, steering round obstacles; the head turns by one
// of three models drawn per episode. Exposes the features rho, alpha, beta.
#include <deque>
#include <random>

#include "core/forces.hpp"
#include "core/scenario.hpp"

namespace sfgm {

class World;

enum class HeadModel { look_at_robot, sinusoidal, sigmoid_turn };

struct PartnerFeatures {
  double rho_m = 0.0;                   // distance robot-partner
  double alpha_rad = 0.0;               // walking direction vs the line partner->robot
  double beta_rad = 0.0;                // head direction vs the line partner->robot
  double phi_rad = 0.0;                 // convention of eq. (12)-(13), docs/MODEL.md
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

class Partner {
 public:
  Partner(const Scenario& scenario, std::mt19937_64& rng);

  // The partner's velocity for the next physics step; updates speed draws and head.
  Vec2 update(const World& world, double dt_s, std::mt19937_64& rng);

  PartnerFeatures features(const World& world) const;
  PartnerObservation observation(const World& world) const;
  const PartnerBehaviour& behaviour() const { return behaviour_; }
  double commanded_speed_mps() const { return speed_mps_; }
  double head_direction_rad() const { return head_direction_rad_; }

 private:
  const Scenario* scenario_;
  PartnerBehaviour behaviour_;
  double speed_mps_ = 0.0;
  double next_speed_change_s_ = 0.0;
  double head_direction_rad_ = 0.0;
  double movement_direction_rad_ = 0.0;
  Vec2 velocity_{0, 0};
  std::deque<Vec2> robot_trail_;  // breadcrumbs: the partner walks the robot's path
};

}  // namespace sfgm
