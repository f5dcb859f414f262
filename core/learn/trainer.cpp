#include "core/learn/trainer.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <optional>
#include <stdexcept>
#include <type_traits>

#include "core/base/seed.hpp"
#include "core/base/tier_names.hpp"
#include "core/learn/evaluation.hpp"
#include "core/learn/metrics.hpp"
#include "core/learn/parameter_source.hpp"

namespace sfgm {
double step_reward(const TrainingConfig& config, const RewardTerms& reward, double heading_change_rad) {
  double r = config.guide_reward ? reward.total() + (config.turn_weight - 1.0) * reward.r_turn : reward.paper_total();
  if (config.guide_reward && config.heading_step_weight > 0.0)
    r -= config.heading_step_weight * std::abs(heading_change_rad) * 180.0 / kPi;
  return r;
}

bool EpisodeSummary::same_run(const EpisodeSummary& o) const {
  return episode == o.episode && scenario == o.scenario && return_value == o.return_value &&
         reward_sum == o.reward_sum && steps == o.steps && success == o.success && status == o.status &&
         epsilon == o.epsilon && explored_steps == o.explored_steps;
}

Trainer::Trainer(std::vector<Scenario> scenarios, TrainingConfig config, std::uint64_t seed)
    : Trainer(std::move(scenarios), config, seed, QLearner(config.q), {}) {}

Trainer::Trainer(std::vector<Scenario> scenarios, TrainingConfig config, std::uint64_t seed, QLearner learner,
                 std::vector<EpisodeSummary> history)
    : scenarios_(std::move(scenarios)),
      config_(config),
      seed_(seed),
      learner_(std::move(learner)),
      history_(std::move(history)) {
  if (scenarios_.empty()) throw std::invalid_argument("training needs at least one scenario");
  if (learner_.config() != config_.q)
    throw std::invalid_argument("learner configuration differs from the training configuration");
}

EpisodeConfig Trainer::episode_config() {
  EpisodeConfig c;
  c.record_frames = false;
  c.record_scans = false;
  return c;
}

std::size_t Trainer::scenario_for(std::int64_t episode) const {
  const auto e = static_cast<std::uint64_t>(episode);
  if (config_.order == ScenarioOrder::cycle) return static_cast<std::size_t>(e % scenarios_.size());
  std::mt19937_64 rng(mix_seed(seed_, e, static_cast<std::uint64_t>(SeedStream::scenario_choice)));
  return static_cast<std::size_t>(rng() % scenarios_.size());
}

EpisodeSummary Trainer::run_episode(const FrameCallback& on_frame) {
  const auto start = std::chrono::steady_clock::now();
  const std::int64_t e = episodes_done();
  const auto ue = static_cast<std::uint64_t>(e);
  const Scenario& scenario = scenarios_[scenario_for(e)];
  EpisodeConfig episode_settings = episode_config();
  episode_settings.record_frames = recording_.keep_last > 0;  // recording does not change the run
  episode_settings.parameter_blend_time_s = config_.parameter_blend_time_s;
  episode_settings.plan_cache = plans_;
  Episode episode(scenario, mix_seed(seed_, ue, static_cast<std::uint64_t>(SeedStream::episode)), episode_settings);

  EpisodeSummary s;
  s.episode = e;
  s.scenario = scenario.name;
  s.epsilon = epsilon();
  const double gamma = config_.q.discount;
  double discount = 1.0;
  ExploringSource source(learner_, s.epsilon, mix_seed(seed_, ue, static_cast<std::uint64_t>(SeedStream::exploration)));
  std::uint32_t state = learner_.table_state(episode.observation().state.index, episode.observation().ahead);
  Decision decision = source.decide(episode.observation());
  Action action = source.last_action();
  double held_reward = 0.0;                // discounted reward earned since `action` was chosen
  double held_discount = 1.0;              // gamma^k after k decisions under it
  std::optional<TurnCreditLedger> ledger;  // only with --turn-credit: the default loop stays as it was
  if (config_.turn_credit.weight > 0.0) {
    ledger.emplace(config_.turn_credit, episode.config().decision_period_s, episode.world().robot().heading_rad);
    ledger->decide(state, action);
  }
  const bool heading_term = config_.guide_reward && config_.heading_step_weight > 0.0;
  double heading_before = episode.world().robot().heading_rad;
  while (!episode.done()) {
    const Frame& frame = episode.step(decision);
    if (ledger) ledger->stepped(episode.world().robot().heading_rad);
    double heading_change_rad = 0.0;
    if (heading_term) {
      const double heading_after = episode.world().robot().heading_rad;
      heading_change_rad = wrap_angle(heading_after - heading_before);
      heading_before = heading_after;
    }
    const double r = step_reward(config_, frame.reward, heading_change_rad);
    const std::uint32_t next = learner_.table_state(episode.observation().state.index, episode.observation().ahead);
    held_reward += held_discount * r;
    held_discount *= gamma;
    discount *= gamma;
    s.return_value += discount * (r - frame.reward.r_success) + frame.reward.r_success;  // eq. (21)
    s.reward_sum += r;
    s.explored_steps += action.explored ? 1 : 0;
    ++s.steps;
    if (on_frame) on_frame(episode, frame);
    if (episode.done() || next != state || !config_.hold_while_state_unchanged) {
      learner_.update(state, action, held_reward, next, episode.done(), held_discount);
      held_reward = 0.0;
      held_discount = 1.0;
      state = next;
      if (!episode.done()) {
        decision = source.decide(episode.observation());
        action = source.last_action();
        if (ledger) ledger->decide(state, action);
      }
    }
  }
  if (ledger) ledger->charge(learner_);
  s.status = episode.status();
  s.success = s.status == EpisodeStatus::success;
  s.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  history_.push_back(s);
  if (recording_.keep_last > 0) keep_recording(s, episode.trajectory());
  if (validation_.every_episodes > 0 && !validation_.scenarios.empty() &&
      episodes_done() % validation_.every_episodes == 0)
    validation_history_.push_back(validate_now());
  return s;
}

void Trainer::set_recording(const RecordingConfig& recording) {
  recording_ = recording;
  recording_.keep_every = std::max<std::int64_t>(1, recording_.keep_every);
  recording_.max_milestones = std::max<std::size_t>(1, recording_.max_milestones);
  milestone_every_ = recording_.keep_every;
  while (recent_.size() > recording_.keep_last) recent_.pop_front();
}

void Trainer::keep_recording(const EpisodeSummary& summary, const Trajectory& trajectory) {
  auto kept = std::make_shared<const TrainingRecording>(TrainingRecording{summary, trajectory});
  recent_.push_back(kept);
  while (recent_.size() > recording_.keep_last) recent_.pop_front();
  if (summary.episode % milestone_every_ != 0) return;
  if (milestones_.size() >= recording_.max_milestones) {  // thin out: keep multiples of twice the interval
    milestone_every_ *= 2;
    std::vector<std::shared_ptr<const TrainingRecording>> thinned;
    for (auto& m : milestones_)
      if (m->summary.episode % milestone_every_ == 0) thinned.push_back(std::move(m));
    milestones_ = std::move(thinned);
    if (summary.episode % milestone_every_ != 0) return;
  }
  milestones_.push_back(std::move(kept));
}

void Trainer::set_validation(ValidationConfig validation) { validation_ = std::move(validation); }

std::vector<std::string> validation_tiers(const std::vector<Scenario>& scenarios) {
  std::vector<std::string> names;
  for (const Scenario& s : scenarios) names.push_back(tier_label(s));
  return ordered_tiers(names);
}

ValidationPoint Trainer::validate_now() const {
  ValidationPoint p;
  p.episode = episodes_done();
  const Method greedy = greedy_policy_method(learner_);
  for (const std::string& tier : validation_tiers(validation_.scenarios)) p.tiers.push_back({tier, 0, 0.0});
  double successes = 0.0, turns = 0.0;
  for (const Scenario& scenario : validation_.scenarios) {
    const std::string tier = tier_label(scenario);
    TierSuccess& of_tier =
        *std::find_if(p.tiers.begin(), p.tiers.end(), [&](const TierSuccess& t) { return t.tier == tier; });
    for (int t = 0; t < validation_.trials_per_scenario; ++t) {
      EpisodeConfig settings;
      settings.parameter_blend_time_s = config_.parameter_blend_time_s;
      settings.plan_cache = plans_;
      const TrialResult r = run_trial(scenario, greedy, t, trial_seed(validation_.seed, scenario.name, t), settings);
      successes += r.metrics.success ? 1.0 : 0.0;
      of_tier.success_rate += r.metrics.success ? 1.0 : 0.0;  // a count until the division below
      ++of_tier.trials;
      turns += r.metrics.smoothness;
      ++p.trials;
    }
  }
  for (TierSuccess& t : p.tiers)
    if (t.trials > 0) t.success_rate /= t.trials;
  if (p.trials > 0) {
    p.success_rate = successes / p.trials;
    p.smoothness_mean = turns / p.trials;
  }
  return p;
}

}  // namespace sfgm
