#pragma once
// Who picks the parameters: the one interface the trainer, the evaluator, the CLI and the
// studio use. A Method names who decides ("ql-sfgm", "fixed-mid", ...) and makes, for each
// episode, the ParameterSource that decides in it. A source reads the robot's observation at
// the start of a decision and returns the Decision the episode applies. Implementations:
// fixed levels or values, the greedy policy of a trained learner, epsilon-greedy exploration
// (training) and uniform random levels (a baseline).
#include <cstdint>
#include <functional>
#include <memory>
#include <random>
#include <string>

#include "core/learn/qlearning.hpp"
#include "core/model/decision.hpp"
#include "core/sim/episode.hpp"

namespace sfgm {

class ParameterSource {
 public:
  virtual ~ParameterSource() = default;
  virtual Decision decide(const Observation& observation) = 0;
};

// The same decision every time (mid levels, tuned levels, a parameter file).
class FixedSource final : public ParameterSource {
 public:
  explicit FixedSource(Decision decision) : decision_(decision) {}
  Decision decide(const Observation&) override { return decision_; }

 private:
  Decision decision_;
};

// The trained policy: the greedy trusted action of the state (QLearner::greedy).
class GreedyPolicySource final : public ParameterSource {
 public:
  explicit GreedyPolicySource(std::shared_ptr<const QLearner> learner);
  // The caller keeps `learner` alive while the source is used.
  explicit GreedyPolicySource(const QLearner& learner) : learner_(&learner) {}
  Decision decide(const Observation& observation) override;

 private:
  std::shared_ptr<const QLearner> owned_;
  const QLearner* learner_;
};

// Epsilon-greedy over the learner's tables (QLearner::select), drawing from its own stream.
// The trainer reads the action behind the last decision to update the tables with it.
class ExploringSource final : public ParameterSource {
 public:
  // The caller keeps `learner` alive; it may keep learning between decisions.
  ExploringSource(const QLearner& learner, double epsilon, std::uint64_t seed)
      : learner_(&learner), epsilon_(epsilon), rng_(seed) {}
  Decision decide(const Observation& observation) override;
  const Action& last_action() const { return last_action_; }

 private:
  const QLearner* learner_;
  double epsilon_;
  std::mt19937_64 rng_;
  Action last_action_;
};

// Levels drawn uniformly from 1..25, per parameter and per state index, from a trial's seed:
// fixed for the whole trial (a state seen twice gets the same levels), different between
// trials. A pure function of (seed, state), so independent of the thread count. The control
// for "does learning pick better levels than chance per state".
ParameterLevels random_levels_for_state(std::uint64_t trial_seed, std::uint32_t state);

class RandomSource final : public ParameterSource {
 public:
  explicit RandomSource(std::uint64_t trial_seed) : seed_(trial_seed) {}
  Decision decide(const Observation& observation) override;

 private:
  std::uint64_t seed_;
};

// Makes one source per episode; `seed` is the episode's seed, for sources that draw.
// Called concurrently from several threads: it must only read shared data.
using SourceFactory = std::function<std::unique_ptr<ParameterSource>(std::uint64_t seed)>;

// Who decides, by name: what trials, reports and the studio show, and the source it makes for
// each episode. `learner` is the trained policy behind it (null for fixed or random levels).
struct Method {
  std::string name;  // "ql-sfgm", "fixed-mid", "tuned-fixed", "random-levels", ...
  SourceFactory source;
  std::shared_ptr<const QLearner> learner;
};

// The greedy policy of `learner`. From a reference the caller keeps the learner alive while
// the method is used (`learner` then does not own it); from a shared pointer the method shares it.
Method greedy_policy_method(const QLearner& learner, std::string name = "ql-sfgm");
Method greedy_policy_method(std::shared_ptr<const QLearner> learner, std::string name);
Method fixed_levels_method(const ParameterLevels& levels, std::string name);
// Levels drawn uniformly from 1..25 per parameter and per state, from the trial's seed
// (RandomSource): the control for "does learning pick better levels than chance per state".
Method random_levels_method(std::string name = "random-levels");

// Runs a whole episode with the decisions of `source`.
Trajectory run_episode(const Scenario& scenario, std::uint64_t seed, ParameterSource& source,
                       EpisodeConfig config = {});

}  // namespace sfgm
