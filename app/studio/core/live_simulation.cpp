#include "app/studio/core/live_simulation.hpp"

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
  episode_ = std::make_unique<Episode>(scenario_, seed_, episode_config());
  update_preview();
}

EpisodeConfig LiveSimulation::episode_config() {
  EpisodeConfig config;
  config.record_people_forces = true;  // the people-forces layer draws them
  return config;
}

void LiveSimulation::set_source(std::shared_ptr<ParameterSource> source, std::string name) {
  source_ = std::move(source);
  source_name_ = std::move(name);
  update_preview();
}

bool LiveSimulation::step() {
  if (episode_->done()) return false;
  episode_->step(pending_);  // the decision the preview showed is the one applied
  update_preview();
  return true;
}

namespace {

// The choices made in frames [0, k): their levels, or (raw parameters, no levels) the
// parameters in force.
std::vector<Decision> decisions_of(const std::vector<Frame>& frames, std::size_t k) {
  std::vector<Decision> out;
  k = std::min(k, frames.size());
  out.reserve(k);
  for (std::size_t i = 0; i < k; ++i) {
    const Frame& f = frames[i];
    const bool has_levels = f.levels[0] >= 1;
    out.push_back(has_levels ? Decision::of_levels(f.levels) : Decision::of_parameters(f.parameters));
  }
  return out;
}

// The hands the steps from frames [0, k) ran with (each frame records its own).
std::vector<std::optional<Hand>> hands_of(const std::vector<Frame>& frames, std::size_t k) {
  std::vector<std::optional<Hand>> out;
  k = std::min(k, frames.size());
  for (std::size_t i = 0; i < k; ++i) out.push_back(frames[i].hand);
  return out;
}

}  // namespace

bool LiveSimulation::branch_at(std::size_t k) {
  const std::size_t decisions = static_cast<std::size_t>(episode_->decisions());
  if (k >= decisions) return false;  // nothing recorded after k: already the head
  const std::vector<Frame>& frames = episode_->trajectory().frames;
  resimulate(decisions_of(frames, k), hands_of(frames, k));
  return true;
}

void LiveSimulation::replay_decisions(const std::vector<Frame>& frames, std::size_t k) {
  resimulate(decisions_of(frames, k), hands_of(frames, k));  // a recording keeps its drags
}

void LiveSimulation::resimulate(const std::vector<Decision>& decisions, const std::vector<std::optional<Hand>>& hands) {
  episode_ = std::make_unique<Episode>(scenario_, seed_, episode_config());
  for (std::size_t i = 0; i < decisions.size(); ++i) {
    if (episode_->done()) break;
    const std::optional<Hand> hand = i < hands.size() ? hands[i] : std::nullopt;
    episode_->set_hand(hand);
    episode_->step(decisions[i]);  // same seed, same choices, same hands
  }
  episode_->set_hand(std::nullopt);
  update_preview();
}

std::size_t LiveSimulation::perturbed_steps() const {
  return static_cast<std::size_t>(std::count_if(trajectory().frames.begin(), trajectory().frames.end(),
                                                [](const Frame& f) { return f.hand.has_value(); }));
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
