// The studio's live episode with a hand (drag to perturb): each step remembers the hand it
// ran with, so branching at an earlier frame re-simulates the drag and gives the very frames.
#include <gtest/gtest.h>

#include "app/studio/core/live_simulation.hpp"
#include "core/base/source_dir.hpp"
#include "core/io/scenario_io.hpp"

namespace sfgm::studio {
namespace {

TEST(LiveHand, BranchingReSimulatesTheDragExactly) {
  const Scenario s = load_scenario(data_dir() / "scenarios" / "test_outdoor.json");
  LiveSimulation live(s, 5, fixed_mid_levels());
  for (int i = 0; i < 5; ++i) live.step();
  Hand hand;
  hand.person = 0;
  hand.target_m = live.frame(0).people[0].position + Vec2(1.0, 1.0);
  live.set_hand(hand);
  for (int i = 0; i < 10; ++i) live.step();
  live.set_hand(std::nullopt);
  for (int i = 0; i < 5; ++i) live.step();
  EXPECT_EQ(live.perturbed_steps(), 10u);
  const std::vector<Frame> before = live.trajectory().frames;  // 20 steps: frames 0..19
  ASSERT_EQ(before.size(), 20u);

  ASSERT_TRUE(live.branch_at(18));
  ASSERT_EQ(live.trajectory().frames.size(), 18u);
  EXPECT_EQ(live.perturbed_steps(), 10u);
  for (std::size_t k = 0; k < 18; ++k) {
    EXPECT_EQ(live.trajectory().frames[k].people[0].position, before[k].people[0].position) << k;
    EXPECT_EQ(live.trajectory().frames[k].robot.position, before[k].robot.position) << k;
  }
  // And the drag did move the person: without it, frame 15 differs.
  LiveSimulation plain(s, 5, fixed_mid_levels());
  for (int i = 0; i < 16; ++i) plain.step();
  EXPECT_GT((plain.frame(15).people[0].position - before[15].people[0].position).norm(), 0.2);
}

}  // namespace
}  // namespace sfgm::studio
