#include "core/learn/parameter_source.hpp"

namespace sfgm {

GreedyPolicySource::GreedyPolicySource(std::shared_ptr<const QLearner> learner)
    : owned_(std::move(learner)), learner_(owned_.get()) {}

Decision GreedyPolicySource::decide(const Observation& observation) {
  return Decision::of_levels(levels_of(learner_->greedy(observation.state.index), learner_->config().layout));
}

Decision ExploringSource::decide(const Observation& observation) {
  last_action_ = learner_->select(observation.state.index, epsilon_, rng_);
  return Decision::of_levels(levels_of(last_action_, learner_->config().layout));
}

Decision RandomSource::decide(const Observation&) {
  std::uniform_int_distribution<int> level(1, kLevelCount);
  ParameterLevels levels{};
  for (int& l : levels) l = level(rng_);
  return Decision::of_levels(levels);
}

Trajectory run_episode(const Scenario& scenario, std::uint64_t seed, ParameterSource& source, EpisodeConfig config) {
  Episode episode(scenario, seed, config);
  while (!episode.done()) episode.step(source.decide(episode.observation()));
  return episode.trajectory();
}

}  // namespace sfgm
