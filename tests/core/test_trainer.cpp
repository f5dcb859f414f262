// Training: deterministic seeds, exact resume, live callback, and learning that works.
#include <gtest/gtest.h>

#include "core/base/seed.hpp"
#include "core/io/policy_io.hpp"
#include "core/learn/evaluation.hpp"
#include "core/learn/trainer.hpp"
#include "core/learn/tuning.hpp"

namespace sfgm {
namespace {

// A 10 m x 6 m room with one box beside the straight line to the goal.
Scenario small_room() {
  Scenario s;
  s.name = "small-room";
  s.bounds = {{0, 0}, {10, 6}};
  s.obstacles.push_back(WallObstacle{{{0, 0}, {10, 0}, {10, 6}, {0, 6}}, true});
  s.obstacles.push_back(BoxObstacle{{5.5, 2.4}, {0.5, 0.6}, 0.0});
  s.robot_start = {{2.5, 3.0}, 0.0};
  s.goal = {{8.5, 3.0}, 0.5};
  s.partner.start = {0.8, 3.0};
  s.time_limit_s = 30;
  return s;
}

Scenario open_hall() {
  Scenario s = small_room();
  s.name = "open-hall";
  s.obstacles.resize(1);
  s.goal.position = {8.0, 4.0};
  return s;
}

TEST(Trainer, SeedMixingIsSplitMix64ChainedOverItsArguments) {
  // SplitMix64 (Vigna) from state 0 gives 0xe220a8397b1dcdaf, so mixing that value in twice
  // returns to state 0 each time: sm(sm(sm(0) ^ X) ^ X) = sm(sm(0) ^ X) = sm(0) = X.
  const std::uint64_t x = 0xe220a8397b1dcdafULL;
  EXPECT_EQ(mix_seed(0, x, x), x);
  // sm(sm(sm(1) ^ 2) ^ 3), worked out with a Python transcription of Vigna's reference code.
  EXPECT_EQ(mix_seed(1, 2, 3), 0xd0734750fde362b3ULL);
  EXPECT_EQ(mix_seed(1, 3, 2), 0x8f3ed33abd58deb9ULL);
  EXPECT_NE(mix_seed(1, 2, 0), mix_seed(2, 2, 0));
  EXPECT_NE(scenario_fingerprint(small_room()), scenario_fingerprint(open_hall()));
  Scenario moved = small_room();
  moved.goal.position.x() += 1e-9;
  EXPECT_NE(scenario_fingerprint(moved), scenario_fingerprint(small_room()));
}

TEST(Trainer, CyclesScenariosAndRecordsEachEpisode) {
  Trainer trainer({small_room(), open_hall()}, TrainingConfig{}, 5);
  int frames = 0;
  const EpisodeSummary first = trainer.run_episode([&](const Episode& e, const Frame& f) {
    ++frames;
    EXPECT_EQ(f.index + 1, e.decisions());
  });
  EXPECT_EQ(first.episode, 0);
  EXPECT_EQ(first.scenario, "small-room");
  EXPECT_EQ(first.steps, frames);
  EXPECT_DOUBLE_EQ(first.epsilon, 0.6);
  EXPECT_EQ(trainer.run_episode().scenario, "open-hall");
  EXPECT_EQ(trainer.episodes_done(), 2);
  EXPECT_DOUBLE_EQ(trainer.epsilon(), 0.6 * 0.998 * 0.998);
  EXPECT_GT(trainer.learner().tables().visited_state_count(), 0u);
  // Held actions: one update (one visit) per state change, so fewer visits than decisions.
  std::uint64_t visits = 0;
  for (std::uint32_t x : trainer.learner().tables().visited_states()) visits += trainer.visits(x);
  const auto steps = static_cast<std::uint64_t>(first.steps + trainer.history()[1].steps);
  EXPECT_LT(visits, steps);
}

TEST(Trainer, DecidingEveryStepUpdatesEveryDecision) {
  TrainingConfig config;
  config.hold_while_state_unchanged = false;
  Trainer trainer({small_room()}, config, 5);
  const EpisodeSummary first = trainer.run_episode();
  std::uint64_t visits = 0;
  for (std::uint32_t x : trainer.learner().tables().visited_states()) visits += trainer.visits(x);
  EXPECT_EQ(visits, static_cast<std::uint64_t>(first.steps));
}

TEST(Trainer, TheTurnWeightScalesOnlyTheSuddenTurnTerm) {
  // The same episode (same seed, same first decisions) with r_turn weighted 1, 0 and 4: the
  // summary's reward sum is the frames' total() + (w - 1) r_turn, summed.
  for (double w : {1.0, 0.0, 4.0}) {
    TrainingConfig config;
    config.turn_weight = w;
    Trainer trainer({small_room()}, config, 5);
    double expected = 0.0, turn = 0.0;
    const EpisodeSummary s = trainer.run_episode([&](const Episode&, const Frame& f) {
      expected += f.reward.total() + (w - 1.0) * f.reward.r_turn;
      turn += f.reward.r_turn;
    });
    EXPECT_NEAR(s.reward_sum, expected, 1e-9) << w;
    if (w == 1.0) {
      EXPECT_LT(turn, 0.0);  // the room's box makes the robot turn hard at least once
    }
  }
}

TEST(Trainer, ResumeThroughThePolicyFileEqualsAnUninterruptedRun) {
  const std::vector<Scenario> scenarios = {small_room(), open_hall()};
  Trainer straight(scenarios, TrainingConfig{}, 11);
  for (int e = 0; e < 6; ++e) straight.run_episode();

  Trainer first_half(scenarios, TrainingConfig{}, 11);
  for (int e = 0; e < 3; ++e) first_half.run_episode();
  const std::string bytes = serialize_policy(policy_from_trainer(first_half));
  Trainer resumed = resume_trainer(parse_policy(bytes, "checkpoint"), scenarios, "checkpoint");
  EXPECT_EQ(resumed.episodes_done(), 3);
  for (int e = 0; e < 3; ++e) resumed.run_episode();

  EXPECT_TRUE(resumed.learner().tables() == straight.learner().tables());
  ASSERT_EQ(resumed.history().size(), straight.history().size());
  for (std::size_t i = 0; i < straight.history().size(); ++i)
    EXPECT_TRUE(resumed.history()[i].same_run(straight.history()[i])) << "episode " << i;
}

TEST(Trainer, APolicyWrittenFromTheTrainersTablesIsTheCopysFile) {
  // sfgm train writes from the trainer's own tables (no 65 MB copy): the same bytes as the
  // copy's file, with and without a tuned baseline.
  Trainer t({small_room()}, TrainingConfig{}, 4);
  for (int e = 0; e < 2; ++e) t.run_episode();
  Policy copy = policy_from_trainer(t);
  EXPECT_EQ(serialize_trainer_policy(t, std::nullopt), serialize_policy(copy));
  TunedLevels tuned;
  tuned.levels = mid_levels();
  tuned.levels[3] = 20;
  tuned.score = 42.5;
  tuned.method = "test";
  copy.tuned_baseline = tuned;
  const std::string bytes = serialize_trainer_policy(t, tuned);
  EXPECT_EQ(bytes, serialize_policy(copy));
  EXPECT_EQ(parse_policy(bytes, "t").tuned_baseline->levels, tuned.levels);
}

TEST(Trainer, ResumeRefusesOtherScenarios) {
  Trainer t({small_room()}, TrainingConfig{}, 1);
  const Policy p = policy_from_trainer(t);
  try {
    resume_trainer(p, {open_hall()}, "run.policy");
    FAIL() << "resume accepted another scenario";
  } catch (const FileError& e) {
    EXPECT_NE(std::string(e.what()).find("run.policy"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("open-hall"), std::string::npos);
  }
}

double greedy_success(const QLearner& learner, const Scenario& s, int trials) {
  EvaluationConfig config;
  config.trials = trials;
  config.seed = 99;
  int ok = 0;
  for (const TrialResult& r : evaluate({s}, {greedy_policy_method(learner)}, config)) ok += r.metrics.success;
  return static_cast<double>(ok) / trials;
}

// The room with a slow partner (at most 0.2 m/s), the goal further off and time enough for
// any partner. Before the robot stopped for a partner left behind (docs/MODEL.md, "waiting"),
// the untrained policy (mid levels everywhere) lost him in about a quarter of the runs and 300
// episodes taught it to wait (0.725 -> 1.0). The waiting rule now does that at every level, so
// the untrained start already succeeds; the training must keep it so (exploration's 300
// episodes of random levels must not teach the greedy policy to walk away).
Scenario slow_partner_room() {
  Scenario s = small_room();
  s.name = "slow-partner-room";
  s.time_limit_s = 150;
  s.partner.max_speed_mps = 0.2;
  s.goal.position = {9.0, 3.0};
  return s;
}

TEST(Trainer, AShortTrainingKeepsTheSlowPartner) {
  const Scenario room = slow_partner_room();
  TrainingConfig config;  // as the shipped policy was trained: held actions, guide reward
  config.guide_reward = true;
  Trainer trainer({room}, config, 2024);
  const double before = greedy_success(trainer.learner(), room, 40);
  for (int e = 0; e < 300; ++e) trainer.run_episode();
  const double after = greedy_success(trainer.learner(), room, 40);
  EXPECT_GE(before, 0.95) << "the waiting rule should bring a slow partner untrained";
  EXPECT_GE(after, before - 0.05) << "untrained " << before << ", trained " << after;
}

}  // namespace
}  // namespace sfgm

namespace sfgm {
namespace {

TEST(TrainerWatching, KeepsABoundedRingAndThinnedMilestones) {
  Scenario s = small_room();
  s.time_limit_s = 3.0;  // short episodes: this is about bookkeeping
  Trainer trainer({s}, TrainingConfig{}, 9);
  Trainer plain({s}, TrainingConfig{}, 9);
  trainer.set_recording({3, 2, 2});  // last 3, every 2nd, at most 2 milestones
  for (int e = 0; e < 9; ++e) {
    const EpisodeSummary a = trainer.run_episode();
    EXPECT_TRUE(a.same_run(plain.run_episode())) << e;  // recording does not change the run
  }
  ASSERT_EQ(trainer.recent_episodes().size(), 3u);
  EXPECT_EQ(trainer.recent_episodes().front()->summary.episode, 6);
  EXPECT_EQ(trainer.recent_episodes().back()->summary.episode, 8);
  for (const auto& r : trainer.recent_episodes()) {
    EXPECT_EQ(static_cast<int>(r->trajectory.frames.size()), r->summary.steps + 1);  // and the final state
    EXPECT_EQ(r->trajectory.status, r->summary.status);
  }
  // Milestones 0, 2 -> full at 4: thinned to {0}, interval 4, then 4 -> {0, 4}; 6 skipped;
  // 8: full again, thinned to {0} with interval 8, then 8 -> {0, 8}.
  ASSERT_EQ(trainer.milestone_episodes().size(), 2u);
  EXPECT_EQ(trainer.milestone_episodes()[0]->summary.episode, 0);
  EXPECT_EQ(trainer.milestone_episodes()[1]->summary.episode, 8);
  EXPECT_EQ(trainer.milestone_interval(), 8);
  EXPECT_TRUE(plain.recent_episodes().empty());  // off by default
}

TEST(TrainerWatching, ValidatesTheGreedyPolicyEveryKEpisodes) {
  Scenario s = small_room();
  s.time_limit_s = 3.0;
  Scenario held_out = open_hall();
  held_out.time_limit_s = 3.0;
  Trainer trainer({s}, TrainingConfig{}, 9);
  ValidationConfig v;
  v.scenarios = {held_out};
  v.every_episodes = 2;
  v.trials_per_scenario = 2;
  trainer.set_validation(v);
  for (int e = 0; e < 5; ++e) trainer.run_episode();
  ASSERT_EQ(trainer.validation_history().size(), 2u);
  EXPECT_EQ(trainer.validation_history()[0].episode, 2);
  EXPECT_EQ(trainer.validation_history()[1].episode, 4);
  for (const ValidationPoint& p : trainer.validation_history()) {
    EXPECT_EQ(p.trials, 2);
    EXPECT_GE(p.success_rate, 0.0);
    EXPECT_LE(p.success_rate, 1.0);
  }
  // The same as an evaluation of the greedy policy on those trials.
  const ValidationPoint now = trainer.validate_now();
  const Method greedy = greedy_policy_method(trainer.learner());
  double turns = 0.0, successes = 0.0;
  for (int t = 0; t < 2; ++t) {
    const TrialResult r = run_trial(held_out, greedy, t, trial_seed(7, held_out.name, t));
    turns += r.metrics.smoothness;
    successes += r.metrics.success ? 1.0 : 0.0;
  }
  EXPECT_EQ(now.trials, 2);
  EXPECT_DOUBLE_EQ(now.smoothness_mean, turns / 2.0);
  EXPECT_DOUBLE_EQ(now.success_rate, successes / 2.0);
}

// A trial whose outcome is known without running the policy: the robot starts on the goal
// with its partner 0.7 m behind (success at the first decision whatever the levels), or far
// from it with 0.3 s to go (a timeout).
Scenario sure_trial(const std::string& name, const std::string& tier, bool succeeds) {
  Scenario s = open_hall();
  s.name = name;
  s.tier = tier;
  if (succeeds) {
    s.goal = {{2.5, 3.0}, 0.5};
    s.partner.start = {1.8, 3.0};
  } else {
    s.time_limit_s = 0.3;
  }
  return s;
}

TEST(TrainerWatching, ValidationCountsTheSuccessOfEachTier) {
  ASSERT_EQ(run_trial(sure_trial("a", "", true), random_levels_method(), 0, 1).metrics.success, true);
  ASSERT_EQ(run_trial(sure_trial("b", "", false), random_levels_method(), 0, 1).metrics.success, false);
  // Given out of order; by hand, "" and "easy" being one tier:
  // easy: e1 success, e2 timeout, e3 ("easy") timeout -> 1/3; medium: both timeouts -> 0/2;
  // hard: success -> 1/1; every trial: 2/6.
  ValidationConfig v;
  v.scenarios = {sure_trial("h1", "hard", true), sure_trial("e1", "", true),        sure_trial("m1", "medium", false),
                 sure_trial("e2", "", false),    sure_trial("m2", "medium", false), sure_trial("e3", "easy", false)};
  v.every_episodes = 1;
  EXPECT_EQ(validation_tiers(v.scenarios), (std::vector<std::string>{"easy", "medium", "hard"}));
  Trainer trainer({small_room()}, TrainingConfig{}, 9);
  trainer.set_validation(v);
  const ValidationPoint p = trainer.validate_now();
  EXPECT_EQ(p.trials, 6);
  EXPECT_DOUBLE_EQ(p.success_rate, 2.0 / 6.0);
  ASSERT_EQ(p.tiers.size(), 3u);
  EXPECT_EQ(p.tiers[0].tier, "easy");
  EXPECT_EQ(p.tiers[0].trials, 3);
  EXPECT_DOUBLE_EQ(p.tiers[0].success_rate, 1.0 / 3.0);
  EXPECT_EQ(p.tiers[1].tier, "medium");
  EXPECT_EQ(p.tiers[1].trials, 2);
  EXPECT_DOUBLE_EQ(p.tiers[1].success_rate, 0.0);
  EXPECT_EQ(p.tiers[2].tier, "hard");
  EXPECT_EQ(p.tiers[2].trials, 1);
  EXPECT_DOUBLE_EQ(p.tiers[2].success_rate, 1.0);
  // Two trials a scenario count twice in their tier: the same rates.
  v.trials_per_scenario = 2;
  trainer.set_validation(v);
  const ValidationPoint twice = trainer.validate_now();
  EXPECT_EQ(twice.tiers[0].trials, 6);
  EXPECT_DOUBLE_EQ(twice.tiers[0].success_rate, 1.0 / 3.0);
  // A stray tier name comes after the known ones.
  EXPECT_EQ(validation_tiers({sure_trial("x", "odd", true), sure_trial("y", "stress", true)}),
            (std::vector<std::string>{"stress", "odd"}));
}

}  // namespace
}  // namespace sfgm
