// The episode-end sudden-turn credit (core/learn/turn_credit.hpp) on hand-made headings, and
// through a training episode; the secondary smoothness measure and its Holm family.
#include <gtest/gtest.h>

#include <cmath>

#include "core/learn/metrics.hpp"
#include "core/learn/trainer.hpp"
#include "core/learn/turn_credit.hpp"
#include "core/report/significance_report.hpp"

namespace sfgm {
namespace {

constexpr double kDeg = kPi / 180.0;

Action action_with(int table0_index) {
  Action a;
  a.index.fill(12);  // the mid level, the default fallback
  a.index[0] = table0_index;
  return a;
}

// Q(state, a) of table 0 set to a known value with one update counted: eta_1 = 1.
void seed_entry(QLearner& learner, std::uint32_t state, int action, float value) {
  learner.tables().set_q(0, state, action, value);
  learner.tables().set_update_count(0, state, action, 1);
  learner.tables().set_q(1, state, 12, value);
  learner.tables().set_update_count(1, state, 12, 1);
}

TEST(TurnCredit, ASuddenTurnChargesTheCorrectionsBeforeItWithinTheHorizonOnly) {
  TurnCreditConfig config;
  config.weight = 5.0;
  config.horizon_s = 0.2;  // 2 steps of 0.1 s
  TurnCreditLedger ledger(config, 0.1, 0.0);
  QLearner learner;
  seed_entry(learner, 7, 3, -2.0f);   // decision 0: a correction in table 0, played steps 0-1
  seed_entry(learner, 8, 20, -2.0f);  // decision 1: another correction, steps 2-9
  ledger.decide(7, action_with(3));
  ledger.stepped(0.0);  // h1
  ledger.stepped(0.0);  // h2
  ledger.decide(8, action_with(20));
  for (int i = 0; i < 5; ++i) ledger.stepped(0.0);  // h3..h7
  ledger.stepped(40 * kDeg);                        // h8: |h8 - h6| = |h9 - h7| = 40 deg: two samples
  ledger.stepped(40 * kDeg);                        // h9
  ledger.stepped(40 * kDeg);                        // h10
  ASSERT_EQ(ledger.sudden_turn_steps(), (std::vector<int>{7, 8}));

  EXPECT_EQ(ledger.charge(learner), 2);
  // Decision 0 (steps 0-1, window to step 3) saw no turn; decision 1 (steps 2-9) saw both.
  EXPECT_FLOAT_EQ(learner.tables().q(0, 7, 3), -2.0f);
  EXPECT_FLOAT_EQ(learner.tables().q(0, 8, 20), -2.0f - 1.0f * 5.0f * 2.0f);
  // Table 1 played its fallback (the mid level): never charged.
  EXPECT_FLOAT_EQ(learner.tables().q(1, 8, 12), -2.0f);
}

TEST(TurnCredit, TheHorizonReachesTurnsAfterTheDecisionWasReplaced) {
  TurnCreditConfig config;
  config.weight = 1.0;
  config.horizon_s = 1.0;  // 10 steps
  TurnCreditLedger ledger(config, 0.1, 0.0);
  QLearner learner;
  seed_entry(learner, 7, 3, 0.0f);
  ledger.decide(7, action_with(3));  // step 0 only
  ledger.stepped(0.0);
  ledger.decide(9, action_with(12));  // the fallback from step 1 on
  for (int i = 0; i < 4; ++i) ledger.stepped(0.0);
  ledger.stepped(1.0);  // h6 - h4 = 1 rad: sample 4 at step 5, within 10 steps of step 0
  ledger.stepped(1.0);  // h7 - h5 = 1 rad: sample 5 at step 6
  EXPECT_EQ(ledger.charge(learner), 2);
  EXPECT_FLOAT_EQ(learner.tables().q(0, 7, 3), -2.0f);  // both samples, weight 1, eta 1
}

TEST(TurnCredit, OffByDefaultAndTheFirstEpisodeOnlyLowersQ) {
  // One episode of the same seed with and without the credit makes the same decisions (the
  // charge comes at the end), so the tables differ only by the charges: never higher.
  Scenario s;
  s.name = "turn-room";
  s.bounds = {{0, 0}, {10, 8}};
  s.obstacles.push_back(WallObstacle{{{0, 0}, {10, 0}, {10, 8}, {0, 8}}, true});
  s.obstacles.push_back(BoxObstacle{{5.0, 3.0}, {0.6, 0.8}, 0.0});
  s.robot_start = {{2.0, 3.0}, kPi};  // facing away from the goal: it has to turn
  s.goal = {{8.5, 6.0}, 0.5};
  s.partner.start = {1.0, 3.0};
  s.time_limit_s = 30;
  EXPECT_EQ(TrainingConfig{}.turn_credit.weight, 0.0);
  TrainingConfig on;
  on.turn_credit.weight = 10.0;
  Trainer plain({s}, TrainingConfig{}, 3), charged({s}, on, 3);
  charged.run_episode();
  const EpisodeSummary a = plain.run_episode([&](const Episode&, const Frame&) {});
  ASSERT_TRUE(a.same_run(charged.history().back()));
  double lowered = 0.0;
  for (std::uint32_t x : plain.learner().tables().visited_states())
    for (int t = 0; t < plain.learner().tables().table_count(); ++t)
      for (int k = 0; k < kActionCount; ++k) {
        const double d = charged.learner().tables().q(t, x, k) - plain.learner().tables().q(t, x, k);
        EXPECT_LE(d, 0.0);
        lowered -= d;
      }
  EXPECT_GT(lowered, 0.0);  // the robot turns round at the start: a sudden turn was charged
}

TEST(HeadingSmoothness, TheHeadingWeightChargesEveryStepsHeadingChange) {
  // One episode: the reward sum is the guide reward's plus -w x |heading change| in degrees,
  // read from the world after every step (the first against the start heading).
  Scenario s;
  s.name = "heading-room";
  s.bounds = {{0, 0}, {10, 8}};
  s.obstacles.push_back(WallObstacle{{{0, 0}, {10, 0}, {10, 8}, {0, 8}}, true});
  s.robot_start = {{2.0, 3.0}, kPi / 2};
  s.goal = {{8.5, 6.0}, 0.5};
  s.partner.start = {1.0, 3.0};
  s.time_limit_s = 20;
  EXPECT_EQ(TrainingConfig{}.heading_step_weight, 0.0);
  TrainingConfig config;
  config.heading_step_weight = 2.0;
  Trainer trainer({s}, config, 4);
  double expected = 0.0, heading = s.robot_start.heading_rad, turned_deg = 0.0;
  const EpisodeSummary e = trainer.run_episode([&](const Episode& episode, const Frame& f) {
    const double after = episode.world().robot().heading_rad;
    const double change_deg = std::abs(wrap_angle(after - heading)) * 180.0 / kPi;
    expected += f.reward.total() - 2.0 * change_deg;
    turned_deg += change_deg;
    heading = after;
  });
  EXPECT_GT(turned_deg, 10.0);                // it had to turn: the term is not zero
  EXPECT_NEAR(e.reward_sum, expected, 1e-3);  // the world keeps the start heading in float
}

TEST(HeadingSmoothness, MeanAndStdOfTheFilteredHeadingChangeInDegrees) {
  Trajectory t;
  t.decision_period_s = 0.1;
  for (double h : {0.0, 10.0, 20.0, 40.0, 40.0}) {  // centred differences 20, 30, 20 deg
    Frame f;
    f.robot.heading_rad = h * kDeg;
    t.frames.push_back(f);
  }
  const EpisodeMetrics m = compute_metrics(t);
  EXPECT_NEAR(m.heading_change_mean_deg, 70.0 / 3.0, 1e-9);
  EXPECT_NEAR(m.heading_change_std_deg, std::sqrt(100.0 / 3.0), 1e-9);  // sample std of 20, 30, 20
  EXPECT_EQ(m.smoothness, 0);                                           // none above 30 deg
}

TEST(HeadingSmoothness, TheSecondaryMeasureJoinsTheHolmFamilyAndTheVerdict) {
  PairedComparison c;
  c.success_mcnemar_p = 1.0;
  c.smoothness_difference_p = 1.0;
  c.heading_difference_p = 0.01;
  c.heading_difference_mean = -0.5;
  const std::vector<PairedComparison> two = {c, c};
  const std::vector<Verdict> off = judge(two, 0.05);
  EXPECT_EQ(off[0].direction, 0);  // not tested: no verdict from it
  const std::vector<Verdict> on = judge(two, 0.05, true);
  // m = 6: Holm multiplies the two smallest p by 6 and 5 -> 0.06 and 0.05 (running max): not significant.
  EXPECT_NEAR(on[0].heading_p_adjusted, 0.06, 1e-12);
  EXPECT_EQ(on[0].direction, 0);
  const std::vector<Verdict> one = judge({c}, 0.05, true);  // m = 3: 0.03
  EXPECT_NEAR(one[0].heading_p_adjusted, 0.03, 1e-12);
  EXPECT_EQ(one[0].direction, 1);
}

}  // namespace
}  // namespace sfgm
