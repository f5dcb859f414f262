#include "core/model/forces.hpp"

#include <algorithm>
#include <cmath>

namespace sfgm {
namespace {

// exp() of eq. (3)/(6) overflows for tiny Psi deep inside the ellipse; e^30 N-scale forces
// already saturate every speed limit, so the exponent is capped there (docs/MODEL.md).
constexpr double kMaxExponent = 30.0;

double capped_exp(double x) { return std::exp(std::min(x, kMaxExponent)); }

}  // namespace

double anisotropy(double lambda, double phi_rad) { return lambda + 0.5 * (1.0 - lambda) * (1.0 + std::cos(phi_rad)); }

double interaction_radius(const RobotConstants& c, double relative_bearing_rad) {
  const double a = c.ellipse_major_m, b = c.ellipse_minor_m;
  const double cs = std::cos(relative_bearing_rad), sn = std::sin(relative_bearing_rad);
  return a * b / std::sqrt(b * b * cs * cs + a * a * sn * sn);
}

double interaction_radius_bound(const RobotConstants& c) {
  // |a b| / sqrt(b^2 cos^2 + a^2 sin^2) <= max(|a|, |b|) / sqrt(cos^2 + sin^2), which is 1.
  return std::max(std::abs(c.ellipse_major_m), std::abs(c.ellipse_minor_m)) * (1.0 + 1e-9);
}

ForceBreakdown evaluate_forces(const ForceInputs& in, const SfgmParameters& p, const RobotConstants& c) {
  ForceBreakdown f;
  const Vec2 robot = in.robot.position;

  // Eq. (1): relax towards v0 e0, e0 pointing at the goal.
  const Vec2 e0 = unit_or_zero(in.goal - robot);
  f.F_g = c.mass_kg * (c.desired_speed_mps * e0 - in.robot_velocity) / c.relaxation_time_s;

  // Eq. (2)-(4): the closest dynamic obstacle kappa.
  if (in.closest_person) {
    const Vec2 away = robot - in.closest_person->position;  // e_Rkappa: obstacle -> robot
    f.d_R_kappa = away.norm();
    f.phi_kappa_rad = wrap_angle(angle_of(-away) - in.robot.heading_rad);
    f.r_R_kappa = interaction_radius(c, f.phi_kappa_rad) + in.closest_person->radius_m;
    f.omega_kappa = anisotropy(p.lambda, f.phi_kappa_rad);
    if (f.d_R_kappa < f.r_R_kappa) {
      const Vec2 e = unit_or_zero(away);
      const double overlap = f.r_R_kappa - f.d_R_kappa;
      f.f_soc_kappa = p.k_kappa * capped_exp(overlap / p.psi_kappa) * f.omega_kappa * e;  // (3)
      f.f_phy_kappa = p.k_kappa * overlap * e;                                            // (4)
      f.kappa_active = true;
    }
  }
  f.F_kappa = f.f_soc_kappa + f.f_phy_kappa;

  // Eq. (5)-(7): the closest static obstacle h, a point of the LRF scan.
  if (in.closest_static_point) {
    const Vec2 away = robot - *in.closest_static_point;  // e_Rh: obstacle -> robot
    f.d_R_h = away.norm();
    f.phi_h_rad = wrap_angle(angle_of(-away) - in.robot.heading_rad);
    f.r_R_h = interaction_radius(c, f.phi_h_rad);
    f.omega_h = anisotropy(p.lambda, f.phi_h_rad);
    if (f.d_R_h < f.r_R_h) {
      const Vec2 e = unit_or_zero(away);
      const double overlap = f.r_R_h - f.d_R_h;
      f.f_soc_h = p.k_h * capped_exp(overlap / p.psi_h) * f.omega_h * e;  // (6)
      f.f_phy_h = p.k_h * overlap * e;                                    // (7)
      f.h_active = true;
    }
  }
  f.F_h = f.f_soc_h + f.f_phy_h;
  f.F_nav = f.F_g + f.F_kappa + f.F_h;  // (8)

  // Eq. (9)-(14): coordination with the partner; e_Rrho points from the robot to him.
  if (in.partner) {
    f.partner_present = true;
    const Vec2 to_partner = in.partner->position - robot;
    const Vec2 e = unit_or_zero(to_partner);
    f.d_R_rho = to_partner.norm();
    f.phi_rho_rad = angle_of(to_partner);
    const double bearing_to_robot = angle_of(-to_partner);
    // alpha, beta: walking / head direction relative to the line partner -> robot, so
    // 0 means towards / looking at the robot (zero force) and pi away (2k).
    f.alpha_rad = wrap_angle(in.partner->movement_direction_rad - bearing_to_robot);
    f.beta_rad = wrap_angle(in.partner->head_direction_rad - bearing_to_robot);
    const double offset = f.d_R_rho - c.partner_comfort_m;
    const double psi = std::max(p.psi_rho, 1e-9);
    f.f_soc_rho = (2.0 * p.k_rho / (1.0 + std::exp(-offset / psi)) - p.k_rho) * e;  // (9)
    f.f_phy_rho = p.k_rho * offset * e;                                             // (10)
    f.F_rho = f.f_soc_rho + f.f_phy_rho;                                            // (11)
    f.F_alpha = p.k_alpha * (1.0 - std::cos(f.alpha_rad)) * e;                      // (12)
    f.F_beta = p.k_beta * (1.0 - std::cos(f.beta_rad)) * e;                         // (13)
  }
  f.F_coord = f.F_rho + f.F_alpha + f.F_beta;  // (14)
  f.F_guide = f.F_nav + f.F_coord;             // (15)
  return f;
}

Vec2 desired_velocity(const ForceInputs& in, const ForceBreakdown& f, const RobotConstants& c) {
  const Vec2 e0 = unit_or_zero(in.goal - in.robot.position);
  return c.desired_speed_mps * e0 + (f.F_guide - f.F_g) / c.force_per_speed_Ns_per_m;
}

}  // namespace sfgm
