// Q-learning: eq. (18) on small rows, epsilon decay, greedy ties, one update by hand.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "core/learn/qlearning.hpp"

namespace sfgm {
namespace {

QRow filled(float v) {
  QRow q;
  q.fill(v);
  return q;
}

TEST(QLearning, EpsilonStartsAtTableTwoAndDecaysPerEpisode) {
  const QLearningConfig c;
  EXPECT_DOUBLE_EQ(epsilon_at(c, 0), 0.6);
  EXPECT_DOUBLE_EQ(epsilon_at(c, 1), 0.6 * 0.998);
  EXPECT_NEAR(epsilon_at(c, 500), 0.6 * std::pow(0.998, 500), 1e-12);  // 0.2205
  EXPECT_DOUBLE_EQ(epsilon_at(c, 5000), 0.01);                         // floor
}

TEST(QLearning, EquationEighteenOnASmallRow) {
  QRow q = filled(-10.0f);
  q[3] = 10.0f;  // max
  q[4] = 0.0f;   // half way between min and max
  q[5] = 5.0f;
  const Probabilities p = selection_probabilities(q);
  EXPECT_DOUBLE_EQ(p[3], 1.0);
  EXPECT_DOUBLE_EQ(p[4], 0.5);
  EXPECT_DOUBLE_EQ(p[5], 0.75);
  EXPECT_DOUBLE_EQ(p[0], 0.0);  // the minimum is never explored
  EXPECT_DOUBLE_EQ(p[24], 0.0);
  q[7] = 10.0f;  // a second maximum also gets 1
  EXPECT_DOUBLE_EQ(selection_probabilities(q)[7], 1.0);
  const Probabilities flat = selection_probabilities(filled(2.0f));
  for (double v : flat) EXPECT_DOUBLE_EQ(v, 1.0);
}

TEST(QLearning, GreedyTakesTheMaximumAndBreaksTiesTowardsTheMiddle) {
  EXPECT_EQ(greedy_action(filled(0.0f)), 12);  // untrained: level 13, the mid level
  QRow q = filled(0.0f);
  q[3] = 5.0f;
  q[20] = 5.0f;
  EXPECT_EQ(greedy_action(q), 20);  // |20-12| = 8 < |3-12| = 9
  q[4] = 6.0f;
  EXPECT_EQ(greedy_action(q), 4);
  q = filled(-1.0f);
  q[10] = 0.0f;
  q[14] = 0.0f;
  EXPECT_EQ(greedy_action(q), 10);  // equal distance: the lower index
}

TEST(QLearning, ExplorationSamplesTheNormalisedProbabilities) {
  QRow q = filled(-10.0f);
  q[3] = 10.0f;  // p = 1
  q[4] = 0.0f;   // p = 0.5: normalised 2/3 and 1/3
  std::mt19937_64 rng(42);
  int n3 = 0, n4 = 0, other = 0;
  const int draws = 30000;
  for (int i = 0; i < draws; ++i) {
    const int a = sample_action(q, rng);
    n3 += a == 3;
    n4 += a == 4;
    other += a != 3 && a != 4;
  }
  EXPECT_EQ(other, 0);
  EXPECT_NEAR(static_cast<double>(n3) / draws, 2.0 / 3.0, 0.015);
  EXPECT_NEAR(static_cast<double>(n4) / draws, 1.0 / 3.0, 0.015);
}

TEST(QLearning, OneUpdateByHandInEveryParameterTable) {
  QLearningConfig paper;
  paper.sample_average_start = false;  // eta 0.1 from the first update, gamma 0.7, Q = 0
  QLearner learner(paper);
  ASSERT_EQ(learner.tables().table_count(), 12);
  learner.tables().set_q(0, 9, 2, 4.0f);  // table 0 of the next state: max 4 (a tried action)
  learner.tables().set_update_count(0, 9, 2, 1);
  Action a;
  for (std::size_t t = 0; t < kParameterCount; ++t) a.index[t] = static_cast<int>(t);
  learner.update(5, a, -3.0, 9, false);
  // table 0: 0 + 0.1 (-3 + 0.7 * 4 - 0) = -0.02; the others: 0.1 (-3 + 0.7 * 0) = -0.3
  EXPECT_NEAR(learner.tables().q(0, 5, 0), -0.02, 1e-7);
  for (int t = 1; t < 12; ++t) EXPECT_NEAR(learner.tables().q(t, 5, t), -0.3, 1e-7);
  EXPECT_EQ(learner.tables().q(1, 5, 0), 0.0f);  // untouched action
  EXPECT_EQ(learner.tables().visits(5), 1u);
  EXPECT_EQ(learner.tables().visits(9), 0u);
  EXPECT_EQ(learner.tables().update_count(0, 5, 0), 1u);
  EXPECT_EQ(learner.tables().update_count(0, 5, 1), 0u);
  learner.update(5, a, -3.0, 9, false);
  // -0.02 + 0.1 (-3 + 2.8 + 0.02) = -0.038
  EXPECT_NEAR(learner.tables().q(0, 5, 0), -0.038, 1e-7);
  learner.update(5, a, 100.0, 9, true);  // terminal: no bootstrap
  EXPECT_NEAR(learner.tables().q(0, 5, 0), -0.038 + 0.1 * (100.0 + 0.038), 1e-6);
  EXPECT_EQ(learner.tables().visited_states(), std::vector<std::uint32_t>({5}));
}

TEST(QLearning, JointLayoutScalesAllParametersTogether) {
  QLearningConfig c;
  c.layout = ActionLayout::joint;
  QLearner learner(c);
  ASSERT_EQ(learner.tables().table_count(), 1);
  learner.tables().set_q(0, 7, 20, 1.0f);
  learner.tables().set_update_count(0, 7, 20, 20);  // tried often enough to be trusted
  const Action a = learner.greedy(7);
  const ParameterLevels levels = levels_of(a, ActionLayout::joint);
  for (int l : levels) EXPECT_EQ(l, 21);
  learner.update(7, a, -1.0, 0, false);  // 21st update: eta 0.1
  EXPECT_NEAR(learner.tables().q(0, 7, 20), 1.0 + 0.1 * (-1.0 + 0.0 - 1.0), 1e-7);
}

TEST(QLearning, EpsilonZeroIsGreedyAndOneAlwaysExplores) {
  QLearner learner;
  std::mt19937_64 rng(3);
  for (int i = 0; i < 50; ++i) {
    const Action g = learner.select(11, 0.0, rng);
    EXPECT_FALSE(g.explored);
    for (int idx : g.index) EXPECT_EQ(idx, 12);
    EXPECT_TRUE(learner.select(11, 1.0, rng).explored);
  }
}

TEST(QLearning, LayoutNames) {
  EXPECT_EQ(layout_name(ActionLayout::joint), "joint");
  EXPECT_EQ(layout_name(ActionLayout::per_parameter), "per-parameter");
  EXPECT_EQ(layout_from_name("joint"), ActionLayout::joint);
  EXPECT_EQ(layout_from_name("per-parameter"), ActionLayout::per_parameter);
  EXPECT_FALSE(layout_from_name("both").has_value());
}

}  // namespace
}  // namespace sfgm

namespace sfgm {
namespace {

TEST(QLearning, GreedyPolicyTrustsOnlyActionsTriedOftenEnough) {
  QRow q;
  q.fill(0.0f);
  CountRow n{};
  EXPECT_EQ(greedy_trusted_action(q, n, 8), 12);  // nothing tried: the middle level
  q[3] = -4.0f;
  n[3] = 9;
  q[20] = -1.5f;
  n[20] = 8;
  q[7] = -0.5f;  // the best value, but from 2 updates: not trusted
  n[7] = 2;
  // Untried zeros would win a plain argmax; among the trusted ones -1.5 is best.
  EXPECT_EQ(greedy_action(q), 12);
  EXPECT_EQ(greedy_trusted_action(q, n, 8), 20);
  EXPECT_EQ(greedy_trusted_action(q, n, 2), 7);
  n[20] = 7;
  EXPECT_EQ(greedy_trusted_action(q, n, 8), 3);
}

TEST(QLearning, UntrustedStatesPlayTheFallbackAndTiesLeanToIt) {
  QRow q;
  q.fill(0.0f);
  CountRow n{};
  EXPECT_EQ(greedy_trusted_action(q, n, 8, 4), 4);  // nothing trusted: the fallback, not the middle
  q[2] = -1.0f, n[2] = 8;
  q[22] = -1.0f, n[22] = 8;
  EXPECT_EQ(greedy_trusted_action(q, n, 8, 4), 2);    // a tie: the action nearer the fallback (|2-4| < |22-4|)
  EXPECT_EQ(greedy_trusted_action(q, n, 8, 20), 22);  // and from the other side
  EXPECT_EQ(greedy_trusted_action(q, n, 8), 2);       // middle 12: |2-12| = |22-12|, the lower index
  EXPECT_THROW(greedy_trusted_action(q, n, 8, 25), std::out_of_range);

  QLearningConfig config;
  for (std::size_t i = 0; i < kParameterCount; ++i) config.fallback_levels[i] = static_cast<int>(i) + 3;
  QLearner learner(config);
  const Action untrained = learner.greedy(1234);
  for (std::size_t i = 0; i < kParameterCount; ++i) EXPECT_EQ(untrained.index[i], static_cast<int>(i) + 2);
  EXPECT_EQ(levels_of(untrained, ActionLayout::per_parameter), config.fallback_levels);
  // Eight updates of action 20 in table 0 make it trusted there; the other tables keep their fallback.
  Action a = untrained;
  a.index[0] = 20;
  for (int k = 0; k < 8; ++k) learner.update(1234, a, 1.0, 1234, true);
  const Action trained = learner.greedy(1234);
  EXPECT_EQ(trained.index[0], 20);
  EXPECT_EQ(trained.index[5], 7);

  QLearningConfig joint;
  joint.layout = ActionLayout::joint;
  joint.fallback_levels[3] = 4;  // a joint action cannot play different levels
  EXPECT_THROW(QLearner{joint}, std::invalid_argument);
  QLearningConfig bad;
  bad.fallback_levels[0] = 0;
  EXPECT_THROW(QLearner{bad}, std::invalid_argument);
}

TEST(QLearning, ACorrectionMarginLeavesTheFallbackOnlyOnEvidence) {
  QLearningConfig config;
  config.correction_margin = 2.0;
  QLearner learner(config);  // fallback: the middle action 12 in every table
  Action other;
  other.index.fill(20);
  Action middle;
  middle.index.fill(12);
  // Action 20 trusted (8 updates, Q = -1), the fallback untried: no evidence against it, so it stays.
  for (int k = 0; k < 8; ++k) learner.update(77, other, -1.0, 77, true);
  EXPECT_EQ(learner.greedy(77).index[0], 12);
  // The fallback trusted at -4: 20 beats it by 3 > 2, so it is played.
  for (int k = 0; k < 8; ++k) learner.update(77, middle, -4.0, 77, true);
  EXPECT_EQ(learner.greedy(77).index[0], 20);
  // At -2.5 the gain is 1.5 <= 2: the fallback.
  QLearner close(config);
  for (int k = 0; k < 8; ++k) close.update(78, other, -1.0, 78, true), close.update(78, middle, -2.5, 78, true);
  EXPECT_EQ(close.greedy(78).index[0], 12);
  close.set_selection_rule(8, -1.0);  // off: the plain trusted argmax
  EXPECT_EQ(close.greedy(78).index[0], 20);
}

TEST(QLearning, BootstrapTakesTheBestTriedAction) {
  QRow q;
  q.fill(0.0f);
  CountRow n{};
  EXPECT_EQ(max_tried_q(q, n, 0.0f), 0.0f);  // nothing tried: the initial value
  q[5] = -7.0f;
  n[5] = 1;
  q[6] = -3.0f;
  n[6] = 4;
  EXPECT_EQ(max_tried_q(q, n, 0.0f), -3.0f);  // not the untried zeros
}

TEST(QLearning, FirstUpdatesAverageTheirSamplesThenEtaTakesOver) {
  QLearner learner;  // sample_average_start: eta_n = max(0.1, 1/n)
  Action a;
  a.index.fill(4);
  learner.update(2, a, -6.0, 0, true);  // n = 1: the sample itself
  EXPECT_NEAR(learner.tables().q(0, 2, 4), -6.0, 1e-6);
  learner.update(2, a, -2.0, 0, true);  // n = 2: mean of -6 and -2
  EXPECT_NEAR(learner.tables().q(0, 2, 4), -4.0, 1e-6);
  learner.update(2, a, -1.0, 0, true);  // n = 3: mean of three
  EXPECT_NEAR(learner.tables().q(0, 2, 4), -3.0, 1e-6);
  for (int i = 4; i <= 10; ++i) learner.update(2, a, -3.0, 0, true);  // mean stays -3
  EXPECT_NEAR(learner.tables().q(0, 2, 4), -3.0, 1e-6);
  learner.update(2, a, 7.0, 0, true);  // n = 11: 1/11 < 0.1, so eta = 0.1
  EXPECT_NEAR(learner.tables().q(0, 2, 4), -3.0 + 0.1 * (7.0 + 3.0), 1e-6);
  EXPECT_EQ(learner.tables().update_count(11, 2, 4), 11u);
}

TEST(QLearning, SemiMdpUpdateBootstrapsWithGammaToTheK) {
  QLearner learner;
  QTables& t = learner.tables();
  for (int table = 0; table < t.table_count(); ++table) {
    t.set_q(table, 7, 4, 10.0f);
    t.set_update_count(table, 7, 4, 3);
  }
  Action a;
  a.index.fill(0);
  // Held for 3 decisions: reward already discounted by the caller, bootstrap gamma^3.
  learner.update(5, a, -2.0, 7, false, 0.7 * 0.7 * 0.7);
  // The entry's first update takes the target: -2 + 0.343 * 10 = 1.43
  EXPECT_NEAR(t.q(0, 5, 0), 1.43f, 1e-6);
  EXPECT_NEAR(t.q(11, 5, 0), 1.43f, 1e-6);
}

}  // namespace
}  // namespace sfgm
