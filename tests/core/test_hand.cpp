// The hand of Episode (the studio's drag to perturb): it pulls the agent held to the target,
// the robot senses and reacts to it, and the same hand on the same seed gives the same frames.
#include <gtest/gtest.h>

#include "core/base/source_dir.hpp"
#include "core/io/scenario_io.hpp"
#include "core/sim/episode.hpp"

namespace sfgm {
namespace {

Scenario outdoor() { return load_scenario(data_dir() / "scenarios" / "test_outdoor.json"); }

// Steps `n` decisions at the mid levels with `hand` held throughout (nullopt: none).
Episode run(const Scenario& s, int n, const std::optional<Hand>& hand) {
  Episode e(s, 7);
  e.set_hand(hand);
  const Decision d = Decision::of_levels(mid_levels());
  for (int i = 0; i < n && !e.done(); ++i) e.step(d);
  return e;
}

TEST(Hand, PullsThePersonHeldToTheTarget) {
  const Scenario s = outdoor();
  ASSERT_FALSE(s.people.empty());
  const Episode free = run(s, 1, std::nullopt);
  const Vec2 start = free.trajectory().frames[0].people[0].position;
  Hand hand;
  hand.person = 0;
  hand.target_m = start + Vec2(1.0, 0.0);
  const Episode held = run(s, 20, hand);
  const Vec2 end = held.trajectory().frames.back().people[0].position;
  // 2 s at most 3 m/s with a 0.15 s time constant: at the target, up to contact corrections.
  EXPECT_LT((end - hand.target_m).norm(), 0.15) << end.x() << " " << end.y();
  const Episode unheld = run(s, 20, std::nullopt);
  EXPECT_GT((unheld.trajectory().frames.back().people[0].position - hand.target_m).norm(), 0.3);
}

TEST(Hand, TheRobotReactsToAPersonPulledIntoItsWay) {
  const Scenario s = outdoor();
  const Episode free = run(s, 30, std::nullopt);
  const Frame& f0 = free.trajectory().frames[0];
  Hand hand;
  hand.person = 0;
  // 2.5 m ahead, 0.5 m to the left of the robot's way.
  const Vec2 ahead = unit_from_angle(f0.robot.heading_rad);
  hand.target_m = f0.robot.position + 2.5 * ahead + 0.5 * Vec2(-ahead.y(), ahead.x());
  const Episode held = run(s, 30, hand);
  ASSERT_EQ(held.status(), EpisodeStatus::running) << status_name(held.status());
  ASSERT_EQ(free.trajectory().frames.size(), held.trajectory().frames.size());
  const Frame& a = free.trajectory().frames.back();
  const Frame& b = held.trajectory().frames.back();
  // Another picture of the world: the forces and the path differ.
  EXPECT_GT((a.robot.position - b.robot.position).norm(), 0.1);
  EXPECT_GT((b.forces.F_kappa - a.forces.F_kappa).norm(), 0.0);
}

TEST(Hand, HoldingThePartnerMovesItAndTheSameHandRepeats) {
  const Scenario s = outdoor();
  const Episode free = run(s, 1, std::nullopt);
  Hand hand;
  hand.agent = Hand::Agent::partner;
  hand.target_m = free.trajectory().frames[0].partner.position + Vec2(0.0, -1.0);
  const Episode a = run(s, 15, hand), b = run(s, 15, hand);
  EXPECT_LT((a.trajectory().frames.back().partner.position - hand.target_m).norm(), 0.3);
  EXPECT_EQ(trajectory_hash(a.trajectory()), trajectory_hash(b.trajectory()));
  EXPECT_NE(trajectory_hash(a.trajectory()), trajectory_hash(run(s, 15, std::nullopt).trajectory()));
}

// Each frame records the hand its step ran with (a recording keeps the drag), and none without.
TEST(Hand, EachFrameRecordsTheHandItsStepRanWith) {
  const Scenario s = outdoor();
  Episode e(s, 7);
  const Decision d = Decision::of_levels(mid_levels());
  e.step(d);
  Hand hand;
  hand.person = 1;
  hand.target_m = {5.0, 5.0};
  e.set_hand(hand);
  e.step(d);
  e.set_hand(std::nullopt);
  e.step(d);
  const auto& frames = e.trajectory().frames;
  ASSERT_EQ(frames.size(), 3u);
  EXPECT_FALSE(frames[0].hand.has_value());
  ASSERT_TRUE(frames[1].hand.has_value());
  EXPECT_EQ(frames[1].hand->person, 1);
  EXPECT_EQ(frames[1].hand->target_m, hand.target_m);
  EXPECT_FALSE(frames[2].hand.has_value());
}

}  // namespace
}  // namespace sfgm
