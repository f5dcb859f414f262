#pragma once
// Training (Sec. III, IV-C): runs Q-learning episodes on the training scenarios. No
// globals and no threads of its own: run_episode() runs on whatever thread calls it, so the
// CLI loops over it and the studio drives it from its training thread. docs/LEARNING.md.
#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <string>
#include <tuple>
#include <vector>

#include "core/base/field_count.hpp"
#include "core/base/scenario.hpp"
#include "core/learn/qlearning.hpp"
#include "core/learn/turn_credit.hpp"
#include "core/sim/episode.hpp"

namespace sfgm {

// Streams of a training episode.
enum class SeedStream : std::uint64_t { episode = 0, exploration = 1, scenario_choice = 2 };

enum class ScenarioOrder : std::uint8_t { cycle, sample };  // e mod n, or uniform per episode

struct TrainingConfig {
  QLearningConfig q;
  ScenarioOrder order = ScenarioOrder::cycle;
  // Semi-MDP reading of "parameters for each situation": an action is held while the state
  // index stays the same and updated once when it changes, with the discounted reward it
  // earned (docs/LEARNING.md). Off: a new action and a one-step update every decision.
  bool hold_while_state_unchanged = true;
  // guide (default): eq. (20) plus r_turn and r_lag; paper: eq. (20) alone (docs/LEARNING.md).
  bool guide_reward = true;
  // Weight of the guide reward's r_turn (1: the guide reward as it is; `--turn-weight`, a
  // deviation): the step reward becomes total() + (w - 1) r_turn, so sudden turns, which the
  // evaluation counts, can weigh as much in the learning as the tuned baseline's score gives
  // them. Ignored with the paper's reward.
  double turn_weight = 1.0;
  // Episode-end Monte Carlo charge of the sudden turns to the corrections that preceded them
  // (`--turn-credit W`, a deviation; weight 0, the default, is off): core/learn/turn_credit.hpp.
  TurnCreditConfig turn_credit;
  // A dense step term -w x |heading change of the step| in degrees (`--heading-weight`, a
  // deviation; 0, the default, is off): the secondary smoothness measure as a reward, seen by
  // every action alike, fallback included. Ignored with the paper's reward.
  double heading_step_weight = 0.0;
  // Parameter blending time constant of the training episodes (EpisodeConfig; 0: off), an
  // ablation switch; the evaluation uses the policy's.
  double parameter_blend_time_s = EpisodeConfig{}.parameter_blend_time_s;
  // Every field, in order: what == compares (resuming refuses a policy whose configuration
  // differs). The static_assert below stops the build when a field is missing from it.
  auto members() const {
    return std::tie(q, order, hold_while_state_unchanged, guide_reward, turn_weight, turn_credit, heading_step_weight,
                    parameter_blend_time_s);
  }
  bool operator==(const TrainingConfig& o) const { return members() == o.members(); }
  bool operator!=(const TrainingConfig& o) const { return !(*this == o); }
};
static_assert(members_cover_fields<TrainingConfig>(), "a field of TrainingConfig is missing from members()");

// The reward the learner gets for one step (Sec. III-D, docs/LEARNING.md): the guide reward
// (eq. 20 plus r_turn and r_lag) with r_turn weighted by turn_weight, minus heading_step_weight
// x |heading_change_rad| in degrees; or, with the paper's reward, eq. (20) alone. The terms
// are Episode::step's (the other step_reward, core/model/reward.hpp); heading_change_rad is the
// step's wrapped change of the robot's heading.
double step_reward(const TrainingConfig& config, const RewardTerms& reward, double heading_change_rad);

struct EpisodeSummary {
  std::int64_t episode = 0;  // 0-based
  std::string scenario;
  double return_value = 0.0;  // R of eq. (21): sum gamma^i r_i + r_success
  double reward_sum = 0.0;    // undiscounted sum of the step rewards, r_success included
  int steps = 0;
  bool success = false;
  EpisodeStatus status = EpisodeStatus::running;
  double epsilon = 0.0;
  int explored_steps = 0;
  double wall_time_s = 0.0;                      // measured, so not reproducible: shown live, never written to a file
  bool same_run(const EpisodeSummary& o) const;  // every field but wall_time_s
};

// What the trainer keeps of its episodes, for watching a training (the studio): the
// recordings of the last `keep_last` episodes and of every `keep_every`-th (episode numbers
// divisible by it), at most `max_milestones` of those: when full, every second one is dropped
// and the interval doubles. Memory stays bounded whatever the length of the run.
struct RecordingConfig {
  std::size_t keep_last = 0;  // 0: record nothing (the CLI's default: recording costs time)
  std::int64_t keep_every = 100;
  std::size_t max_milestones = 200;
};
struct TrainingRecording {
  EpisodeSummary summary;
  Trajectory trajectory;  // every frame, no LRF scans
};

// Validation of the greedy policy (what `sfgm evaluate` plays) every `every_episodes`
// training episodes on held-out scenarios, `trials_per_scenario` trials each with the
// evaluation's trial seeds, so the curve shows what the policy would do, not the exploring
// training episodes.
struct ValidationConfig {
  std::vector<Scenario> scenarios;
  std::int64_t every_episodes = 0;  // 0: off
  int trials_per_scenario = 1;
  std::uint64_t seed = 7;
};
// The success of one difficulty tier's scenarios at a validation (docs/SCENARIO.md, "Difficulty
// tiers"): tier is the tier's name, "easy" for the scenarios without one.
struct TierSuccess {
  std::string tier;
  int trials = 0;
  double success_rate = 0.0;  // 0..1
};
struct ValidationPoint {
  std::int64_t episode = 0;  // training episodes done when it was measured
  int trials = 0;
  double success_rate = 0.0;       // 0..1, over every trial
  double smoothness_mean = 0.0;    // sudden turns per trial
  std::vector<TierSuccess> tiers;  // one per tier of the validation scenarios, in validation_tiers order
};
// The tiers of `scenarios` (tier_label), each once, in ordered_tiers's order (core/base/tier_names.hpp).
std::vector<std::string> validation_tiers(const std::vector<Scenario>& scenarios);

class Trainer {
 public:
  // Called after every decision with the running episode and the frame it recorded.
  using FrameCallback = std::function<void(const Episode&, const Frame&)>;

  Trainer(std::vector<Scenario> scenarios, TrainingConfig config, std::uint64_t seed);
  // Continues a run: the learner and history as saved after history.size() episodes.
  Trainer(std::vector<Scenario> scenarios, TrainingConfig config, std::uint64_t seed, QLearner learner,
          std::vector<EpisodeSummary> history);

  EpisodeSummary run_episode(const FrameCallback& on_frame = {});

  std::int64_t episodes_done() const { return static_cast<std::int64_t>(history_.size()); }
  double epsilon() const { return epsilon_at(config_.q, episodes_done()); }  // of the next episode
  std::size_t scenario_for(std::int64_t episode) const;
  std::uint64_t seed() const { return seed_; }
  const TrainingConfig& config() const { return config_; }
  const std::vector<Scenario>& scenarios() const { return scenarios_; }
  const QLearner& learner() const { return learner_; }
  const std::vector<EpisodeSummary>& history() const { return history_; }
  QRow q_values(int table, std::uint32_t state) const { return learner_.tables().row(table, state); }
  std::uint32_t visits(std::uint32_t state) const { return learner_.tables().visits(state); }
  // The episode settings used for training (no frame or scan recording, for speed).
  static EpisodeConfig episode_config();

  // Watching: recordings kept (shared, so a viewer may hold one while the ring moves on).
  void set_recording(const RecordingConfig& recording);
  const RecordingConfig& recording() const { return recording_; }
  const std::deque<std::shared_ptr<const TrainingRecording>>& recent_episodes() const { return recent_; }
  const std::vector<std::shared_ptr<const TrainingRecording>>& milestone_episodes() const { return milestones_; }
  std::int64_t milestone_interval() const { return milestone_every_; }
  // Validation: measured inside run_episode() when episodes_done() reaches a multiple of
  // every_episodes (on the calling thread, after the episode's summary is in the history).
  void set_validation(ValidationConfig validation);
  const ValidationConfig& validation() const { return validation_; }
  const std::vector<ValidationPoint>& validation_history() const { return validation_history_; }
  ValidationPoint validate_now() const;  // the greedy policy as it is now

 private:
  std::vector<Scenario> scenarios_;
  TrainingConfig config_;
  std::uint64_t seed_;
  QLearner learner_;
  std::vector<EpisodeSummary> history_;
  RecordingConfig recording_;
  std::int64_t milestone_every_ = 100;
  std::deque<std::shared_ptr<const TrainingRecording>> recent_;
  std::vector<std::shared_ptr<const TrainingRecording>> milestones_;
  ValidationConfig validation_;
  std::vector<ValidationPoint> validation_history_;
  std::shared_ptr<PlanCache> plans_ = std::make_shared<PlanCache>();  // one global path per scenario

  void keep_recording(const EpisodeSummary& summary, const Trajectory& trajectory);
};

}  // namespace sfgm
