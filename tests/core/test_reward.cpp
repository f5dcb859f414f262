// Reward terms of eq. (19)-(21) against hand computations.
#include <gtest/gtest.h>

#include <cmath>

#include "core/reward.hpp"

namespace sfgm {
namespace {

constexpr double kTol = 1e-9;
// Hand values: 11 e^-0.5 - 10 and 11 e^-1 - 10.
constexpr double kHalf = 11.0 * 0.60653065971263342 - 10.0;  // -3.32816274...
constexpr double kOne = 11.0 * 0.36787944117144233 - 10.0;   // -5.95332614...

TEST(Reward, HeadingTerm) {
  EXPECT_NEAR(reward_heading(0.0, 0.0), 1.0, kTol);
  EXPECT_NEAR(reward_heading(0.0, kPi / 3), 11.0 * 0.5 - 10.0, kTol);  // -4.5
  EXPECT_NEAR(reward_heading(kPi / 2, 0.0), -10.0, kTol);
  EXPECT_NEAR(reward_heading(0.0, kPi), -21.0, kTol);
}

TEST(Reward, ObstacleTermAheadWantsAFirmForce) {
  EXPECT_NEAR(reward_obstacle_force(200.0, true, 200.0), 1.0, kTol);
  EXPECT_NEAR(reward_obstacle_force(0.0, true, 200.0), kHalf, kTol);
  EXPECT_NEAR(reward_obstacle_force(400.0, true, 200.0), kHalf, kTol);
}

TEST(Reward, ObstacleTermElsewhereWantsNoForce) {
  EXPECT_NEAR(reward_obstacle_force(0.0, false, 200.0), 1.0, kTol);
  EXPECT_NEAR(reward_obstacle_force(200.0, false, 200.0), kOne, kTol);
  EXPECT_NEAR(reward_obstacle_force(100.0, false, 200.0), kHalf, kTol);
}

TEST(Reward, PartnerTerm) {
  EXPECT_NEAR(reward_partner_force(100.0, true, 200.0), kHalf, kTol);
  EXPECT_NEAR(reward_partner_force(0.0, true, 200.0), 1.0, kTol);
  EXPECT_NEAR(reward_partner_force(100.0, false, 200.0), 1.0, kTol);
}

TEST(Reward, StepRewardUsesTheStateRegions) {
  StateFeatures f;
  f.partner_zone = 3;          // p3: comfort, beside
  f.static_zones = {0};        // s0: lateral, not ahead
  f.dynamic_zones = {4};       // d4: ahead
  ForceBreakdown forces;
  forces.F_kappa = {120.0, 160.0};  // |F| = 200
  forces.F_h = {0.0, 100.0};        // 100
  forces.F_coord = {60.0, -80.0};   // 100
  forces.F_rho = {1000.0, 0.0};     // the sum F_coord is what counts, not its parts
  const RewardTerms r = step_reward(f, forces, 0.0, kPi / 2);
  EXPECT_NEAR(r.r_theta, -10.0, kTol);
  EXPECT_NEAR(r.r_kappa, 1.0, kTol);
  EXPECT_NEAR(r.r_h, kHalf, kTol);
  EXPECT_NEAR(r.r_partner, kHalf, kTol);
  EXPECT_EQ(r.r_success, 0.0);
  EXPECT_NEAR(r.total(), -10.0 + 1.0 + 2.0 * kHalf, kTol);

  f.partner_zone = 2;          // too far: +1 whatever the force
  f.static_zones = {1, 4};     // ahead: Gaussian around 200 N
  f.dynamic_zones = {};
  const RewardTerms q = step_reward(f, forces, 0.0, 0.0);
  EXPECT_NEAR(q.r_theta, 1.0, kTol);
  EXPECT_NEAR(q.r_kappa, kOne, kTol);  // 200 N where none was wanted
  EXPECT_NEAR(q.r_h, 11.0 * std::exp(-100.0 * 100.0 / (2.0 * 200.0 * 200.0)) - 10.0, kTol);
  EXPECT_NEAR(q.r_partner, 1.0, kTol);
}

}  // namespace
}  // namespace sfgm
