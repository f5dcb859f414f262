// The guided partner: following the robot (straight and round a corner), speed draws, the
// three head models, the feature conventions and determinism, in a small World built here.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <set>

#include "core/sim/episode.hpp"
#include "core/sim/partner.hpp"
#include "core/sim/world.hpp"

namespace sfgm {
namespace {

// The episode's physics step, so the tests see the motion the episodes see.
const double kDt = sfgm::EpisodeConfig{}.physics_step_s;

Scenario open_ground() {
  Scenario s;
  s.name = "open";
  s.bounds.min = {-5.0, -10.0};
  s.bounds.max = {40.0, 20.0};
  s.robot_start.position = {2.0, 0.0};
  s.robot_start.heading_rad = 0.0;
  s.goal.position = {30.0, 0.0};
  s.partner.start = {0.0, 0.0};
  return s;
}

// A guide stand-in for the SFGM: drive towards the next waypoint, but wait while the partner
// is more than `wait_m` away (the behaviour eq. (9)-(11) asks of the robot).
struct TestGuide {
  std::vector<Vec2> waypoints;
  double speed_mps = 0.6;
  double wait_m = 2.5;
  std::size_t next = 0;

  void drive(World& world, double rho_m) {
    const AgentState r = world.robot();
    while (next < waypoints.size() && (waypoints[next] - r.position).norm() < 0.2) ++next;
    if (next >= waypoints.size()) {
      world.command_robot(0.0, 0.0);
      return;
    }
    const double error = wrap_angle(angle_of(waypoints[next] - r.position) - r.heading_rad);
    const double forward = rho_m > wait_m ? 0.0 : (std::abs(error) < 0.3 ? speed_mps : 0.05);
    world.command_robot(forward, 3.0 * error);
  }
  bool done() const { return next >= waypoints.size(); }
};

struct FollowStats {
  double min_rho_m = std::numeric_limits<double>::infinity();
  double max_rho_m = 0.0;
  double max_speed_mps = 0.0;
  double min_obstacle_gap_m = std::numeric_limits<double>::infinity();
  std::set<double> commanded_speeds;
  double finished_at_s = -1.0;
  bool inside_obstacle = false;
};

FollowStats follow(const Scenario& s, TestGuide guide, std::uint64_t seed, double duration_s) {
  World world(s);
  Mt19937_64 rng(seed);
  Partner partner(s, rng);
  FollowStats stats;
  while (world.time_s() < duration_s) {
    const PartnerFeatures f = partner.features(world);
    guide.drive(world, f.rho_m);
    world.command_partner(partner.update(world, kDt, rng));
    world.step(kDt);
    const PartnerFeatures after = partner.features(world);
    if (world.time_s() > 0.5) stats.min_rho_m = std::min(stats.min_rho_m, after.rho_m);
    stats.max_rho_m = std::max(stats.max_rho_m, after.rho_m);
    stats.max_speed_mps = std::max(stats.max_speed_mps, after.speed_mps);
    stats.commanded_speeds.insert(partner.commanded_speed_mps());
    const Vec2 p = world.partner().position;
    if (!s.obstacles.empty())
      stats.min_obstacle_gap_m = std::min(stats.min_obstacle_gap_m, world.distance_to_obstacles(p));
    stats.inside_obstacle = stats.inside_obstacle || world.point_in_obstacle(p);
    if (guide.done() && stats.finished_at_s < 0.0) stats.finished_at_s = world.time_s();
  }
  for (const CollisionEvent& e : world.collisions())
    if (e.a.kind == BodyKind::partner || e.b.kind == BodyKind::partner) stats.inside_obstacle = true;
  return stats;
}

TEST(Partner, FollowsTheRobotAlongAStraightLine) {
  const Scenario s = open_ground();
  TestGuide guide;
  guide.waypoints = {{25.0, 0.0}};
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    const FollowStats st = follow(s, guide, seed, 90.0);
    EXPECT_GT(st.finished_at_s, 0.0) << "seed " << seed << ": the guide got to the end";
    EXPECT_GT(st.min_rho_m, 0.8) << "seed " << seed;
    EXPECT_LT(st.max_rho_m, 3.0) << "seed " << seed;
    EXPECT_LE(st.max_speed_mps, 0.75 + 1e-6) << "seed " << seed;
    EXPECT_FALSE(st.inside_obstacle) << "seed " << seed << ": no contact with anything";
  }
}

TEST(Partner, FollowsRoundACornerAlongTheRobotsPathNotThroughTheObstacle) {
  // The robot goes +x to (10, 0), then +y to (10, 10); the inner corner is filled by a box,
  // so walking straight at the robot after the turn would walk into it.
  Scenario s = open_ground();
  s.obstacles.push_back(BoxObstacle{{6.0, 4.5}, {3.5, 3.5}, 0.0});  // x 2.5..9.5, y 1..8
  TestGuide guide;
  guide.waypoints = {{10.5, 0.0}, {10.5, 12.0}};
  for (std::uint64_t seed : {4u, 5u, 6u}) {
    const FollowStats st = follow(s, guide, seed, 90.0);
    EXPECT_GT(st.finished_at_s, 0.0) << "seed " << seed;
    EXPECT_GT(st.min_rho_m, 0.8) << "seed " << seed;
    EXPECT_LT(st.max_rho_m, 3.0) << "seed " << seed;
    EXPECT_FALSE(st.inside_obstacle) << "seed " << seed;
    // The robot's path keeps 1 m off the box; so does he (cutting the corner would not).
    EXPECT_GT(st.min_obstacle_gap_m, 0.7) << "seed " << seed;
  }
}

TEST(Partner, FollowsThroughANarrowLShapedCorridor) {
  // A corridor 1.6 m wide along +x, turning left into one along +y.
  Scenario s = open_ground();
  s.obstacles.push_back(WallObstacle{{{-2.0, -0.8}, {11.0, -0.8}, {11.0, 14.0}}, false});
  s.obstacles.push_back(WallObstacle{{{-2.0, 0.8}, {9.4, 0.8}, {9.4, 14.0}}, false});
  TestGuide guide;
  guide.waypoints = {{10.2, 0.0}, {10.2, 12.0}};
  for (std::uint64_t seed : {7u, 8u, 9u}) {
    const FollowStats st = follow(s, guide, seed, 90.0);
    EXPECT_GT(st.finished_at_s, 0.0) << "seed " << seed;
    EXPECT_GT(st.min_rho_m, 0.8) << "seed " << seed;
    EXPECT_LT(st.max_rho_m, 3.0) << "seed " << seed;
    EXPECT_FALSE(st.inside_obstacle) << "seed " << seed << ": never touches a wall";
    EXPECT_GT(st.min_obstacle_gap_m, s.partner.radius_m) << "seed " << seed;
  }
}

TEST(Partner, KeepsUpWhenTheRobotHugsAWallCloserThanHeWouldWalk) {
  // The robot drives 0.36 m off a wall; the wall term holds him about 0.6 m off it, so he
  // can never step on the breadcrumbs and must count them as passed when abreast.
  Scenario s = open_ground();
  s.robot_start.position = {2.0, 0.36};
  s.partner.start = {0.0, 0.8};
  s.obstacles.push_back(WallObstacle{{{-5.0, 0.0}, {30.0, 0.0}}, false});
  TestGuide guide;
  guide.waypoints = {{16.0, 0.36}};
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    const FollowStats st = follow(s, guide, seed, 90.0);
    EXPECT_GT(st.finished_at_s, 0.0) << "seed " << seed;
    EXPECT_LT(st.max_rho_m, 3.0) << "seed " << seed;
    EXPECT_FALSE(st.inside_obstacle) << "seed " << seed;
  }
}

TEST(Partner, StopsBeforeTheRobotWhenItWaits) {
  Scenario s = open_ground();
  s.robot_start.position = {6.0, 0.0};
  World world(s);
  Mt19937_64 rng(8);
  Partner partner(s, rng);
  double min_rho = std::numeric_limits<double>::infinity();
  for (int i = 0; i < static_cast<int>(40.0 / kDt); ++i) {
    world.command_robot(0.0, 0.0);
    world.command_partner(partner.update(world, kDt, rng));
    world.step(kDt);
    min_rho = std::min(min_rho, partner.features(world).rho_m);
  }
  // 40 s of speed draws: he walks up to the robot and stands about a metre off.
  EXPECT_GT(min_rho, 0.9);
  EXPECT_LT(partner.features(world).rho_m, 1.6);
  EXPECT_LT(world.partner().velocity.norm(), 0.05);
}

TEST(Partner, SpeedIsRedrawnUniformlyAtRandomMoments) {
  const Scenario s = open_ground();
  World world(s);
  Mt19937_64 rng(21);
  Partner partner(s, rng);
  std::vector<double> draws = {partner.commanded_speed_mps()};
  std::vector<double> change_times;
  for (int i = 0; i < static_cast<int>(120.0 / kDt); ++i) {
    world.command_robot(0.0, 0.0);
    world.command_partner(partner.update(world, kDt, rng));
    world.step(kDt);
    if (partner.commanded_speed_mps() != draws.back()) {
      draws.push_back(partner.commanded_speed_mps());
      change_times.push_back(world.time_s());
    }
  }
  // Intervals of U[2, 6] s: 120 s holds between 20 and 60 draws, each 2-6 s apart.
  EXPECT_GE(draws.size(), 20u);
  EXPECT_LE(draws.size(), 61u);
  for (std::size_t i = 1; i < change_times.size(); ++i) {
    EXPECT_GE(change_times[i] - change_times[i - 1], 2.0 - kDt - 1e-9);
    EXPECT_LE(change_times[i] - change_times[i - 1], 6.0 + kDt + 1e-9);
  }
  const auto [lo, hi] = std::minmax_element(draws.begin(), draws.end());
  EXPECT_GE(*lo, 0.0);
  EXPECT_LE(*hi, 0.75);
  EXPECT_LT(*lo, 0.2) << "uniform on [0, 0.75]: some slow draws";
  EXPECT_GT(*hi, 0.55) << "and some fast ones";
}

// ---- Head models and features ------------------------------------------------------------

// Runs a partner with the given head model behind a robot that drives a curve, and returns
// (time, beta) samples; checks the feature conventions on the way.
std::vector<std::pair<double, double>> head_samples(const PartnerBehaviour& behaviour, double duration_s) {
  const Scenario s = open_ground();
  World world(s);
  Mt19937_64 rng(2);
  Partner partner(s, rng);
  partner.set_behaviour(behaviour);
  std::vector<std::pair<double, double>> samples;
  while (world.time_s() < duration_s) {
    world.command_robot(0.5, 0.15);
    world.command_partner(partner.update(world, kDt, rng));
    world.step(kDt);
    const PartnerFeatures f = partner.features(world);
    const Vec2 to_robot = world.robot().position - world.partner().position;
    const double bearing = angle_of(to_robot);
    EXPECT_NEAR(f.rho_m, to_robot.norm(), 1e-12);
    EXPECT_NEAR(f.phi_rad, angle_of(-to_robot), 1e-12);
    EXPECT_NEAR(wrap_angle(f.head_direction_rad - bearing - f.beta_rad), 0.0, 1e-9);
    EXPECT_NEAR(wrap_angle(f.movement_direction_rad - bearing - f.alpha_rad), 0.0, 1e-9);
    const PartnerObservation o = partner.observation(world);
    EXPECT_EQ(o.position, world.partner().position);
    EXPECT_EQ(o.head_direction_rad, f.head_direction_rad);
    EXPECT_EQ(o.movement_direction_rad, f.movement_direction_rad);
    samples.emplace_back(world.time_s(), f.beta_rad);
  }
  return samples;
}

TEST(PartnerHead, LookAtRobotKeepsBetaZero) {
  PartnerBehaviour b;
  b.head_model = HeadModel::look_at_robot;
  for (const auto& [t, beta] : head_samples(b, 10.0)) EXPECT_NEAR(beta, 0.0, 1e-9) << t;
}

TEST(PartnerHead, SinusoidAlternatesWithItsAmplitudeAndPeriodAfterItsStart) {
  PartnerBehaviour b;
  b.head_model = HeadModel::sinusoidal;
  b.head_start_s = 1.5;
  b.head_amplitude_rad = 0.9;
  b.head_period_s = 3.0;
  std::vector<double> upward_crossings;
  double previous = 0.0, largest = 0.0;
  for (const auto& [t, beta] : head_samples(b, 14.0)) {
    if (t < 1.5) {
      EXPECT_EQ(beta, 0.0);
    } else {
      EXPECT_NEAR(beta, 0.9 * std::sin(2.0 * kPi * (t - 1.5) / 3.0), 1e-9) << t;
      if (previous < 0.0 && beta >= 0.0) upward_crossings.push_back(t);
    }
    largest = std::max(largest, std::abs(beta));
    previous = beta;
  }
  EXPECT_NEAR(largest, 0.9, 1e-3);
  ASSERT_GE(upward_crossings.size(), 3u);  // at 4.5, 7.5, 10.5, 13.5 s
  EXPECT_NEAR(upward_crossings[0], 4.5, kDt + 1e-9);
  for (std::size_t i = 1; i < upward_crossings.size(); ++i)
    EXPECT_NEAR(upward_crossings[i] - upward_crossings[i - 1], 3.0, kDt + 1e-9);
}

TEST(PartnerHead, SigmoidTurnsSmoothlyAndSettlesOnItsOffset) {
  PartnerBehaviour b;
  b.head_model = HeadModel::sigmoid_turn;
  b.head_start_s = 2.0;
  b.head_amplitude_rad = -1.5;  // about 86 deg to his right of the robot
  b.head_steepness = 2.0;
  const double s0 = 1.0 / (1.0 + std::exp(4.0));
  double previous = 0.0;
  for (const auto& [t, beta] : head_samples(b, 12.0)) {
    if (t < 2.0) {
      EXPECT_EQ(beta, 0.0);
    }
    EXPECT_LE(beta, previous + 1e-12) << "monotone towards the offset, at " << t;
    EXPECT_LE(std::abs(beta - previous), 1.5 * 2.0 / 4.0 * kDt * 1.05) << "no jumps, at " << t;
    if (std::abs(t - 4.0) < 1e-9) {  // half way, 4/k after the start: (1/2 - s0) / (1 - s0)
      EXPECT_NEAR(beta, -1.5 * (0.5 - s0) / (1.0 - s0), 1e-9);
    }
    if (t > 8.0) {
      EXPECT_NEAR(beta, -1.5, 0.01) << t;
    }
    previous = beta;
  }
}

TEST(PartnerHead, ModelAndTimingAreDrawnPerEpisode) {
  const Scenario s = open_ground();
  std::set<HeadModel> seen;
  double earliest = 1e9, latest = -1e9;
  for (std::uint64_t seed = 1; seed <= 60; ++seed) {
    Mt19937_64 rng(seed);
    const Partner partner(s, rng);
    const PartnerBehaviour& b = partner.behaviour();
    seen.insert(b.head_model);
    earliest = std::min(earliest, b.head_start_s);
    latest = std::max(latest, b.head_start_s);
    EXPECT_GE(b.head_start_s, 0.0);
    EXPECT_LE(b.head_start_s, 8.0);
    if (b.head_model == HeadModel::sinusoidal) {
      EXPECT_GE(b.head_amplitude_rad, 30.0 * kPi / 180.0);
      EXPECT_LE(b.head_amplitude_rad, 80.0 * kPi / 180.0);
      EXPECT_GE(b.head_period_s, 2.0);
      EXPECT_LE(b.head_period_s, 6.0);
    } else if (b.head_model == HeadModel::sigmoid_turn) {
      EXPECT_GE(std::abs(b.head_amplitude_rad), 45.0 * kPi / 180.0);
      EXPECT_LE(std::abs(b.head_amplitude_rad), 120.0 * kPi / 180.0);
    }
    EXPECT_GE(partner.commanded_speed_mps(), 0.0);
    EXPECT_LE(partner.commanded_speed_mps(), 0.75);
  }
  EXPECT_EQ(seen.size(), 3u);
  EXPECT_LT(earliest, 2.0);
  EXPECT_GT(latest, 6.0);
}

TEST(PartnerFeaturesConvention, FacingTheRobotIsZeroAndThePartnerBehindIsPhiPi) {
  // Before he moves he faces the robot: alpha = beta = 0; the robot 2 m ahead along +x sees
  // him at world bearing pi.
  const Scenario s = open_ground();
  World world(s);
  Mt19937_64 rng(1);
  Partner partner(s, rng);
  PartnerBehaviour b;
  partner.set_behaviour(b);
  const PartnerFeatures f = partner.features(world);
  EXPECT_NEAR(f.rho_m, 2.0, 1e-6);
  EXPECT_NEAR(f.alpha_rad, 0.0, 1e-6);
  EXPECT_NEAR(f.beta_rad, 0.0, 1e-6);
  EXPECT_NEAR(std::abs(f.phi_rad), kPi, 1e-6);
  EXPECT_NEAR(f.movement_direction_rad, 0.0, 1e-6);
  // Looking 90 deg to his left from the start: beta = +pi/2, head direction = +pi/2 in the world.
  b.head_model = HeadModel::sigmoid_turn;
  b.head_start_s = -100.0;
  b.head_amplitude_rad = kPi / 2.0;
  partner.set_behaviour(b);
  EXPECT_NEAR(partner.features(world).beta_rad, kPi / 2.0, 1e-9);
  EXPECT_NEAR(partner.observation(world).head_direction_rad, kPi / 2.0, 1e-9);
}

TEST(PartnerFeaturesConvention, WalkingAwayFromTheRobotIsAlphaPi) {
  // The robot drives back past him; he keeps on his trail of breadcrumbs away from it, then
  // turns round: alpha goes from about 0 to about pi and back.
  Scenario s = open_ground();
  s.robot_start.position = {4.0, 1.5};
  s.robot_start.heading_rad = kPi;  // driving -x, 1.5 m to his side
  World world(s);
  Mt19937_64 rng(3);
  Partner partner(s, rng);
  double largest_alpha = 0.0;
  for (int i = 0; i < static_cast<int>(14.0 / kDt); ++i) {
    world.command_robot(0.7, 0.0);
    world.command_partner(partner.update(world, kDt, rng));
    world.step(kDt);
    const PartnerFeatures f = partner.features(world);
    if (f.speed_mps > 0.1) largest_alpha = std::max(largest_alpha, std::abs(f.alpha_rad));
  }
  EXPECT_GT(largest_alpha, 2.5);
}

// ---- Determinism --------------------------------------------------------------------------

std::vector<Vec2> partner_run(std::uint64_t seed) {
  Scenario s = open_ground();
  s.obstacles.push_back(CircleObstacle{{8.0, 1.0}, 0.5});
  World world(s);
  Mt19937_64 rng(seed);
  Partner partner(s, rng);
  std::vector<Vec2> out;
  for (int i = 0; i < 1200; ++i) {
    world.command_robot(0.6, i < 600 ? 0.1 : -0.1);
    const Vec2 v = partner.update(world, kDt, rng);
    world.command_partner(v);
    world.step(kDt);
    out.push_back(v);
    out.emplace_back(partner.features(world).head_direction_rad, partner.features(world).alpha_rad);
  }
  return out;
}

TEST(Partner, SameSeedGivesBitIdenticalVelocitiesAndFeatures) {
  const std::vector<Vec2> a = partner_run(77);
  const std::vector<Vec2> b = partner_run(77);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a[i].x(), b[i].x()) << i;
    ASSERT_EQ(a[i].y(), b[i].y()) << i;
  }
  EXPECT_NE(a, partner_run(78));
}

}  // namespace
}  // namespace sfgm
