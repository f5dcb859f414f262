#include "app/python/guide_env.hpp"

#include <stdexcept>

#include "core/sim/trajectory.hpp"

namespace sfgm::py {

GuideEpisode::GuideEpisode(Scenario scenario, LrfMethod lrf, std::optional<int> max_steps, bool record)
    : scenario_(std::move(scenario)), max_steps_(max_steps), next_seed_(scenario_.seed) {
  if (max_steps_ && *max_steps_ < 1) throw std::invalid_argument("max_steps must be at least 1");
  config_.lrf_method = lrf;  // everything else as `sfgm run`: frames and scans recorded, hashed
  config_.record_frames = record;
  // The episodes of one env share the scenario's global path (the same path either way).
  config_.plan_cache = std::make_shared<PlanCache>();
  // The observation's shape is the scenario's LRF: read once from a first episode.
  const Episode probe(scenario_, scenario_.seed, config_);
  beam_count_ = static_cast<int>(probe.observation().scan.ranges_m.size());
  max_range_m_ = probe.observation().scan.max_range_m;
}

void GuideEpisode::reset(std::optional<std::uint64_t> seed) {
  seed_ = seed.value_or(next_seed_);
  next_seed_ = seed_ + 1;
  episode_ = std::make_unique<Episode>(scenario_, seed_, config_);
}

const Frame& GuideEpisode::step(const ParameterLevels& levels) {
  if (!episode_) throw std::logic_error("step() before reset()");
  if (over()) throw std::logic_error("step() after the episode ended: call reset()");
  return episode_->step(Decision::of_levels(levels));
}

StepEnd GuideEpisode::end() const {
  StepEnd e;
  if (!episode_) return e;
  const EpisodeStatus s = episode_->status();
  e.terminated = s == EpisodeStatus::success || s == EpisodeStatus::collision || s == EpisodeStatus::partner_lost;
  e.truncated = s == EpisodeStatus::timeout ||
                (s == EpisodeStatus::running && max_steps_ && episode_->decisions() >= *max_steps_);
  return e;
}

std::optional<std::uint64_t> GuideEpisode::hash() const {
  if (!episode_ || !config_.record_frames) return std::nullopt;
  return trajectory_hash(episode_->trajectory());
}

}  // namespace sfgm::py
