#pragma once
// The Social Force Guiding Model, eq. (1)-(15), evaluated for one instant. Pure functions:
// everything the equations read is in ForceInputs, everything they produce (each term and
// the distances and angles used) is in ForceBreakdown, so tests and `sfgm forces` can
// check each term by hand.
#include <optional>

#include "core/base/vec2.hpp"
#include "core/model/constants.hpp"
#include "core/model/parameters.hpp"
#include "core/model/perception.hpp"

namespace sfgm {

// Constants the paper fixes (Sec. IV-C-1) or that MODEL-NOTES reads for it.
struct RobotConstants {
  double mass_kg = kRobotMass_kg;
  double desired_speed_mps = 1.0;    // v0_max
  double relaxation_time_s = 0.015;  // tau
  double ellipse_major_m = 1.8;      // interaction ellipse, along the heading
  double ellipse_minor_m = 0.7;
  double partner_comfort_m = kPartnerComfort_m;  // mu_rho
  double goal_force_max_N = 200.0;               // F^g_max of Table II (reward normaliser)
  // Force-to-velocity gain of the motion mapping (docs/MODEL.md): 2 k_max / v0_max, so the
  // largest coordination pull (2 k_max, eq. 9 and 12-13) can hold the robot still.
  double force_per_speed_Ns_per_m = 40.0;
};

struct ForceInputs {
  Pose robot;
  Vec2 robot_velocity{0.0, 0.0};
  Vec2 goal;
  std::optional<DynamicObstacle> closest_person;  // kappa: closest dynamic obstacle
  std::optional<Vec2> closest_static_point;       // h: from the LRF scan, world frame
  std::optional<PartnerObservation> partner;
};

struct ForceBreakdown {
  Vec2 F_g{0, 0}, F_kappa{0, 0}, F_h{0, 0}, F_nav{0, 0};
  Vec2 F_rho{0, 0}, F_alpha{0, 0}, F_beta{0, 0}, F_coord{0, 0}, F_guide{0, 0};
  Vec2 f_soc_kappa{0, 0}, f_phy_kappa{0, 0}, f_soc_h{0, 0}, f_phy_h{0, 0};
  Vec2 f_soc_rho{0, 0}, f_phy_rho{0, 0};
  // What the equations used, for display and audit.
  double d_R_kappa = 0, r_R_kappa = 0, phi_kappa_rad = 0, omega_kappa = 0;
  double d_R_h = 0, r_R_h = 0, phi_h_rad = 0, omega_h = 0;
  double d_R_rho = 0, phi_rho_rad = 0, alpha_rad = 0, beta_rad = 0;
  bool kappa_active = false, h_active = false, partner_present = false;
};

// omega = lambda + 0.5 (1 - lambda)(1 + cos phi)   (Sec. II-A)
double anisotropy(double lambda, double phi_rad);

// Radius of the robot's interaction ellipse (major axis along the heading) towards a
// point at bearing `relative_bearing_rad` from the heading: the r_R of eq. (3)-(7).
double interaction_radius(const RobotConstants& c, double relative_bearing_rad);
// No interaction_radius() exceeds this, whatever the bearing: the larger semi-axis, with a
// relative margin far above the rounding of the cos, sin and root (a few 1e-16).
double interaction_radius_bound(const RobotConstants& c);

ForceBreakdown evaluate_forces(const ForceInputs& in, const SfgmParameters& p, const RobotConstants& c = {});

// The velocity that the guiding force asks for (docs/MODEL.md, "force to motion"):
// v_d = v0 e0 + (F_guide - F_g) / c with c = 2 k_max / v0_max = 40 N s/m.
Vec2 desired_velocity(const ForceInputs& in, const ForceBreakdown& f, const RobotConstants& c = {});

}  // namespace sfgm
