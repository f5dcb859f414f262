#include "core/learn/parameter_source.hpp"

#include "core/base/seed.hpp"

namespace sfgm {

GreedyPolicySource::GreedyPolicySource(std::shared_ptr<const QLearner> learner)
    : owned_(std::move(learner)), learner_(owned_.get()) {}

Decision GreedyPolicySource::decide(const Observation& observation) {
  return Decision::of_levels(levels_of(
      learner_->greedy(learner_->table_state(observation.state.index, observation.ahead)), learner_->config().layout));
}

Decision ExploringSource::decide(const Observation& observation) {
  last_action_ = learner_->select(learner_->table_state(observation.state.index, observation.ahead), epsilon_, rng_);
  return Decision::of_levels(levels_of(last_action_, learner_->config().layout));
}

ParameterLevels random_levels_for_state(std::uint64_t trial_seed, std::uint32_t state) {
  ParameterLevels levels{};
  const std::uint64_t stream = mix_seed(trial_seed, 0x72616e646f6dULL);  // "random": not the episode's own streams
  for (std::size_t k = 0; k < levels.size(); ++k)
    levels[k] = 1 + static_cast<int>(mix_seed(stream, state, k) % static_cast<std::uint64_t>(kLevelCount));
  return levels;
}

Decision RandomSource::decide(const Observation& observation) {
  return Decision::of_levels(random_levels_for_state(seed_, observation.state.index));
}

Trajectory run_episode(const Scenario& scenario, std::uint64_t seed, ParameterSource& source, EpisodeConfig config) {
  Episode episode(scenario, seed, config);
  while (!episode.done()) episode.step(source.decide(episode.observation()));
  return episode.trajectory();
}

Method greedy_policy_method(const QLearner& learner, std::string name) {
  const QLearner* q = &learner;  // the caller keeps the learner alive while evaluating
  return {std::move(name), [q](std::uint64_t) { return std::make_unique<GreedyPolicySource>(*q); },
          std::shared_ptr<const QLearner>(std::shared_ptr<const QLearner>(), q)};  // not owned
}

Method greedy_policy_method(std::shared_ptr<const QLearner> learner, std::string name) {
  SourceFactory source = [learner](std::uint64_t) { return std::make_unique<GreedyPolicySource>(learner); };
  return {std::move(name), std::move(source), std::move(learner)};
}

Method fixed_levels_method(const ParameterLevels& levels, std::string name) {
  const Decision decision = Decision::of_levels(levels);
  return {std::move(name), [decision](std::uint64_t) { return std::make_unique<FixedSource>(decision); }, nullptr};
}

Method random_levels_method(std::string name) {
  return {std::move(name), [](std::uint64_t seed) { return std::make_unique<RandomSource>(seed); }, nullptr};
}

}  // namespace sfgm
