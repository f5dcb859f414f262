// Each SFGM term of eq. (1)-(15) against values worked out by hand in the comments.
#include <gtest/gtest.h>

#include <cmath>
#include <utility>

#include "core/model/forces.hpp"

namespace sfgm {
namespace {

constexpr double kTol = 1e-9;

SfgmParameters hand_parameters() {
  SfgmParameters p;
  p.k_kappa = 10.0;
  p.psi_kappa = 2.0;
  p.k_h = 8.0;
  p.psi_h = 1.0;
  p.lambda = 0.5;
  p.k_rho = 10.0;
  p.psi_rho = 1.0;
  p.k_alpha = 4.0;
  p.k_beta = 6.0;
  return p;
}

ForceInputs hand_situation() {
  ForceInputs in;
  in.robot = {{0.0, 0.0}, 0.0};
  in.robot_velocity = {0.5, 0.0};
  in.goal = {10.0, 0.0};
  in.closest_person = DynamicObstacle{{1.0, 0.0}, 0.25};
  in.closest_static_point = Vec2(0.0, 0.5);
  in.partner = PartnerObservation{{-3.0, 0.0}, 0.0, kPi / 2};
  return in;
}

TEST(Anisotropy, FrontIsOneAndBackIsLambda) {
  EXPECT_NEAR(anisotropy(0.3, 0.0), 1.0, kTol);
  EXPECT_NEAR(anisotropy(0.3, kPi), 0.3, kTol);
  EXPECT_NEAR(anisotropy(0.3, kPi / 2), 0.65, kTol);  // 0.3 + 0.5 * 0.7 * 1
}

TEST(InteractionEllipse, MajorAheadMinorAside) {
  const RobotConstants c;
  EXPECT_NEAR(interaction_radius(c, 0.0), 1.8, kTol);
  EXPECT_NEAR(interaction_radius(c, kPi), 1.8, kTol);
  EXPECT_NEAR(interaction_radius(c, kPi / 2), 0.7, kTol);
  // At 45 deg: ab / sqrt((b^2 + a^2)/2) = 1.26 / sqrt(1.865) = 0.922637...
  EXPECT_NEAR(interaction_radius(c, kPi / 4), 1.26 / std::sqrt(1.865), kTol);
}

// Episode::sense skips the reach of people farther than the bound: no bearing may exceed it,
// with the axes either way round, and it is tight (the ellipse reaches it ahead).
TEST(InteractionEllipse, BoundHoldsAtEveryBearing) {
  RobotConstants c, swapped;
  std::swap(swapped.ellipse_major_m, swapped.ellipse_minor_m);
  for (const RobotConstants& k : {c, swapped}) {
    const double bound = interaction_radius_bound(k);
    for (int i = -200000; i <= 200000; ++i) {
      const double bearing = i * 1e-4 + 1e-7 * (i % 7);
      ASSERT_LE(interaction_radius(k, bearing), bound) << bearing;
    }
    EXPECT_NEAR(bound, 1.8, 1e-8);
  }
}

TEST(Forces, GoalTermIsEquationOne) {
  const ForceBreakdown f = evaluate_forces(hand_situation(), hand_parameters());
  // m (v0 e0 - v) / tau = 20 (1 - 0.5) / 0.015 = 666.67 N along +x
  EXPECT_NEAR(f.F_g.x(), 20.0 * 0.5 / 0.015, 1e-9);
  EXPECT_NEAR(f.F_g.y(), 0.0, kTol);
}

TEST(Forces, DynamicObstacleTermsAreEquationsTwoToFour) {
  const ForceBreakdown f = evaluate_forces(hand_situation(), hand_parameters());
  // Person straight ahead at 1 m: phi = 0, r_Rk = 1.8 + 0.25 = 2.05, omega = 1,
  // e_Rk = (-1, 0); soc = 10 exp(1.05 / 2) = 16.9046..., phy = 10 * 1.05 = 10.5.
  EXPECT_NEAR(f.d_R_kappa, 1.0, kTol);
  EXPECT_NEAR(f.r_R_kappa, 2.05, kTol);
  EXPECT_NEAR(f.omega_kappa, 1.0, kTol);
  EXPECT_NEAR(f.f_soc_kappa.x(), -10.0 * std::exp(0.525), 1e-9);
  EXPECT_NEAR(f.f_phy_kappa.x(), -10.5, 1e-9);
  EXPECT_NEAR(f.F_kappa.x(), -16.904588483 - 10.5, 1e-6);
  EXPECT_NEAR(f.F_kappa.y(), 0.0, kTol);
}

TEST(Forces, StaticObstacleTermsAreEquationsFiveToSeven) {
  const ForceBreakdown f = evaluate_forces(hand_situation(), hand_parameters());
  // Wall point 0.5 m to the left: phi = pi/2, r_R = 0.7 (minor radius), omega = 0.75,
  // soc = 8 exp(0.2) 0.75 = 7.32842..., phy = 8 * 0.2 = 1.6, both along -y.
  EXPECT_NEAR(f.r_R_h, 0.7, kTol);
  EXPECT_NEAR(f.omega_h, 0.75, kTol);
  EXPECT_NEAR(f.f_soc_h.y(), -6.0 * std::exp(0.2), 1e-9);
  EXPECT_NEAR(f.f_phy_h.y(), -1.6, 1e-9);
  EXPECT_NEAR(f.F_h.y(), -7.328416549 - 1.6, 1e-6);
  EXPECT_NEAR(f.F_h.x(), 0.0, 1e-12);
}

TEST(Forces, PartnerTermsAreEquationsNineToFourteen) {
  const ForceBreakdown f = evaluate_forces(hand_situation(), hand_parameters());
  // Partner 3 m behind, e_Rrho = (-1, 0), d - mu = 0.8:
  // soc = 20 / (1 + e^-0.8) - 10 = 3.79949..., phy = 10 * 0.8 = 8 (both towards him).
  EXPECT_NEAR(f.d_R_rho, 3.0, kTol);
  EXPECT_NEAR(f.f_soc_rho.x(), -(20.0 / (1.0 + std::exp(-0.8)) - 10.0), 1e-9);
  EXPECT_NEAR(f.f_phy_rho.x(), -8.0, 1e-9);
  // Walking straight at the robot: alpha = 0, no force. Head turned 90 deg: 6 (1 - 0) = 6.
  EXPECT_NEAR(f.alpha_rad, 0.0, kTol);
  EXPECT_NEAR(f.F_alpha.norm(), 0.0, kTol);
  EXPECT_NEAR(f.beta_rad, kPi / 2, kTol);
  EXPECT_NEAR(f.F_beta.x(), -6.0, 1e-9);
  EXPECT_NEAR(f.F_coord.x(), -(3.799489622552249 + 8.0 + 6.0), 1e-9);
}

TEST(Forces, WalkingAwayGivesTheLargestPull) {
  ForceInputs in = hand_situation();
  in.partner->movement_direction_rad = kPi;  // away from the robot, which is at +x
  const ForceBreakdown f = evaluate_forces(in, hand_parameters());
  EXPECT_NEAR(std::abs(f.alpha_rad), kPi, kTol);
  EXPECT_NEAR(f.F_alpha.x(), -8.0, 1e-9);  // 2 k_alpha towards the partner
}

TEST(Forces, SumsAreEquationsEightFourteenFifteen) {
  const ForceBreakdown f = evaluate_forces(hand_situation(), hand_parameters());
  // The terms worked out above: F_g = (666.667, 0), F_kappa = (-16.9046 - 10.5, 0),
  // F_h = (0, -7.3284 - 1.6), F_rho = (-3.7995 - 8, 0), F_alpha = 0, F_beta = (-6, 0).
  // Eq. (8): F_nav = (666.667 - 27.4046, -8.9284) = (639.2621, -8.9284).
  EXPECT_NEAR(f.F_nav.x(), 639.2620781828758, 1e-6);
  EXPECT_NEAR(f.F_nav.y(), -8.92841654896102, 1e-6);
  // Eq. (14): F_coord = (-11.7995 - 6, 0) = (-17.7995, 0).
  EXPECT_NEAR(f.F_coord.x(), -17.79948962255225, 1e-6);
  EXPECT_NEAR(f.F_coord.y(), 0.0, kTol);
  // Eq. (15): F_guide = F_nav + F_coord = (621.4626, -8.9284).
  EXPECT_NEAR(f.F_guide.x(), 621.4625885603235, 1e-6);
  EXPECT_NEAR(f.F_guide.y(), -8.92841654896102, 1e-6);
}

TEST(Forces, ObstaclesOutsideTheEllipseAreIgnored) {
  ForceInputs in = hand_situation();
  in.closest_person = DynamicObstacle{{2.1, 0.0}, 0.25};  // 2.1 > 1.8 + 0.25
  in.closest_static_point = Vec2(0.0, 0.71);              // 0.71 > 0.7 to the side
  const ForceBreakdown f = evaluate_forces(in, hand_parameters());
  EXPECT_FALSE(f.kappa_active);
  EXPECT_FALSE(f.h_active);
  EXPECT_EQ(f.F_kappa.norm(), 0.0);
  EXPECT_EQ(f.F_h.norm(), 0.0);
}

TEST(Forces, PartnerAtComfortDistanceGivesNoRhoForce) {
  ForceInputs in = hand_situation();
  in.partner->position = {-2.2, 0.0};
  const ForceBreakdown f = evaluate_forces(in, hand_parameters());
  EXPECT_NEAR(f.F_rho.norm(), 0.0, 1e-12);
}

TEST(DesiredVelocity, FreeSpaceIsV0TowardsTheGoal) {
  ForceInputs in;
  in.robot = {{0.0, 0.0}, 0.0};
  in.goal = {0.0, 5.0};
  const ForceBreakdown f = evaluate_forces(in, hand_parameters());
  const Vec2 v = desired_velocity(in, f);
  EXPECT_NEAR(v.x(), 0.0, kTol);
  EXPECT_NEAR(v.y(), 1.0, kTol);
}

TEST(DesiredVelocity, PartnerLeftBehindSlowsTheRobot) {
  const ForceInputs in = hand_situation();
  const ForceBreakdown f = evaluate_forces(in, hand_parameters());
  const Vec2 v = desired_velocity(in, f);
  // v0 e0 + (F_guide - F_g) / 40 N s/m, every force but F_g (values of the sums test):
  // x: 1 + (-27.4046 - 17.7995) / 40 = -0.1301; y: -8.9284 / 40 = -0.2232.
  EXPECT_NEAR(v.x(), -0.13010195265857893, 1e-9);
  EXPECT_NEAR(v.y(), -0.22321041372402547, 1e-9);
}

}  // namespace
}  // namespace sfgm
