#include "app/studio/live_simulation.hpp"

#include <algorithm>

namespace sfgm::studio {

std::shared_ptr<ParameterSource> fixed_mid_levels() {
  return std::make_shared<FixedSource>(Decision::of_levels(mid_levels()));
}

LiveSimulation::LiveSimulation(Scenario scenario, std::uint64_t seed, std::shared_ptr<ParameterSource> source)
    : scenario_(std::move(scenario)), seed_(seed), source_(std::move(source)) {
  reset(seed);
}

void LiveSimulation::reset(std::uint64_t seed) {
  seed_ = seed;
  episode_ = std::make_unique<Episode>(scenario_, seed_);
  update_preview();
}

void LiveSimulation::set_source(std::shared_ptr<ParameterSource> source, std::string name) {
  source_ = std::move(source);
  source_name_ = std::move(name);
  update_preview();
}

bool LiveSimulation::step() {
  if (episode_->done()) return false;
  // The decision the preview showed is the one applied.
  episode_->step(pending_);
  update_preview();
  return true;
}

bool LiveSimulation::branch_at(std::size_t k) {
  const std::size_t decisions = static_cast<std::size_t>(episode_->decisions());
  if (k >= decisions) return false;  // nothing recorded after k: already the head
  const std::vector<Frame> frames(episode_->trajectory().frames.begin(),
                                  episode_->trajectory().frames.begin() + static_cast<std::ptrdiff_t>(k));
  replay_decisions(frames, k);
  return true;
}

void LiveSimulation::replay_decisions(const std::vector<Frame>& frames, std::size_t k) {
  std::vector<Decision> replay;
  k = std::min(k, frames.size());
  replay.reserve(k);
  for (std::size_t i = 0; i < k; ++i) {
    const Frame& f = frames[i];
    // The choice made then: its levels, or (raw parameters, no levels) the parameters in force.
    const bool has_levels = f.levels[0] >= 1;
    replay.push_back(has_levels ? Decision::of_levels(f.levels) : Decision::of_parameters(f.parameters));
  }
  episode_ = std::make_unique<Episode>(scenario_, seed_);
  for (const Decision& d : replay) {
    if (episode_->done()) break;
    episode_->step(d);  // same seed, same choices
  }
  update_preview();
}

void LiveSimulation::update_preview() {
  if (episode_->done()) return;
  pending_ = source_->decide(episode_->observation());
  preview_ = episode_->preview(pending_);
}

std::size_t LiveSimulation::frame_count() const {
  return episode_->trajectory().frames.size() + (episode_->done() ? 0 : 1);
}

const Frame& LiveSimulation::frame(std::size_t i) const {
  const auto& frames = episode_->trajectory().frames;
  if (i < frames.size()) return frames[i];
  if (!episode_->done()) return preview_;
  return frames.back();
}

}  // namespace sfgm::studio
