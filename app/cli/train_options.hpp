#pragma once
// What `sfgm train` was asked (its options, declared in cmd_train.cpp) and the run it makes of
// them (train_run.cpp): one training, or one process per seed for --seeds.
#include <cstdint>
#include <string>
#include <vector>

#include "core/learn/evaluation.hpp"
#include "core/learn/trainer.hpp"
#include "core/learn/tuning.hpp"

namespace sfgm::cli {

struct TrainOptions {
  std::vector<std::string> scenarios;
  std::int64_t episodes = 2000;
  std::uint64_t seed = 1;
  bool seed_given = false;
  std::string out;
  std::string seeds;  // --seeds: independent runs, one process per seed
  int jobs = 0;       // at a time (0: one per core)
  bool resume = false;
  std::int64_t checkpoint_every = 0;
  std::string layout = "per-parameter";
  bool layout_given = false;
  std::string order = "cycle";
  bool order_given = false;
  std::string generate;  // families of a generated curriculum
  int per_family = 20;
  std::uint64_t generate_seed = 0;
  bool generate_seed_given = false;
  bool decide_every_step = !TrainingConfig{}.hold_while_state_unchanged;
  std::string reward = TrainingConfig{}.guide_reward ? "guide" : "paper";
  double epsilon_decay = QLearningConfig{}.epsilon_decay;
  double epsilon_min = QLearningConfig{}.epsilon_min;
  double learning_rate = QLearningConfig{}.learning_rate;
  double discount = QLearningConfig{}.discount;
  bool sample_average_start = QLearningConfig{}.sample_average_start;
  std::uint32_t trusted_updates = QLearningConfig{}.trusted_updates;
  std::string fallback = "mid";  // what untrusted states play: mid levels or the tuned set
  double correction_margin = QLearningConfig{}.correction_margin;
  std::string state_extras;  // --state-extras: passage-width, turn-ahead (comma-separated)
  double turn_weight = TrainingConfig{}.turn_weight;
  double turn_credit = TrainingConfig{}.turn_credit.weight;
  double turn_credit_horizon_s = TrainingConfig{}.turn_credit.horizon_s;
  double heading_weight = TrainingConfig{}.heading_step_weight;
  bool tune_baseline = true;
  double tune_heading_weight = TuningConfig{}.heading_weight;
  std::string tuned_baseline_from;  // a policy whose tuned baseline is taken instead of a new search
  std::string tune_method = "cmaes";
  int tune_budget = TuningConfig{}.budget;
  int tune_episodes = TuningConfig{}.episodes_per_scenario;
  int tune_max_episodes = TuningConfig{}.max_episodes_per_candidate;
  int tune_candidates = TuningConfig{}.random_candidates;
  int tune_rounds = TuningConfig{}.local_rounds;
  int threads = 2;
  bool quiet = false;
  double blend_time_s = TrainingConfig{}.parameter_blend_time_s;
  std::vector<std::string> validate_on;
  std::int64_t validate_every = 100;
  int validate_trials = 1;
};

// Trains, writes the policy and its curves as one set and prints the summary; exits with the
// first failing seed's status for --seeds.
void run_training(const TrainOptions& o);

}  // namespace sfgm::cli
