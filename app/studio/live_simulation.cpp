#include "app/studio/live_simulation.hpp"

#include <algorithm>

namespace sfgm::studio {

ParameterSource fixed_mid_levels() {
  return [](const Observation&) {
    Decision d;
    d.levels = mid_levels();
    d.parameters = parameters_from_levels(d.levels);
    return d;
  };
}

Frame preview_frame(const Episode& episode, const Decision& decision) {
  const World& world = episode.world();
  const Observation& o = episode.observation();
  Frame f;
  f.index = episode.decisions();
  f.time_s = world.time_s();
  f.robot = world.robot();
  f.partner = world.partner();
  f.partner_features = o.partner;
  for (int i = 0; i < world.person_count(); ++i) f.people.push_back(world.person(i));
  // The parameters the step would apply: the choice blended into those in force.
  const SfgmParameters applied = episode.blended(decision.parameters);
  f.forces = evaluate_forces(o.force_inputs, applied, episode.config().robot);
  f.desired_velocity = desired_velocity(o.force_inputs, f.forces, episode.config().robot);
  f.parameters = applied;
  f.levels = decision.levels;
  f.state_index = o.state.index;
  f.scan = o.scan;
  return f;
}

LiveSimulation::LiveSimulation(Scenario scenario, std::uint64_t seed, ParameterSource source)
    : scenario_(std::move(scenario)), seed_(seed), source_(std::move(source)) {
  reset(seed);
}

void LiveSimulation::reset(std::uint64_t seed) {
  seed_ = seed;
  episode_ = std::make_unique<Episode>(scenario_, seed_);
  update_preview();
}

void LiveSimulation::set_source(ParameterSource source, std::string name) {
  source_ = std::move(source);
  source_name_ = std::move(name);
  update_preview();
}

bool LiveSimulation::step() {
  if (episode_->done()) return false;
  // The decision the preview showed is the one applied.
  episode_->step(pending_.parameters, pending_.levels);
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
    const bool has_levels = f.levels[0] >= 1;
    // The choice made then: its levels, or (raw parameters, no levels) the parameters in force.
    replay.push_back({has_levels ? parameters_from_levels(f.levels) : f.parameters, f.levels});
  }
  episode_ = std::make_unique<Episode>(scenario_, seed_);
  for (const Decision& d : replay) {
    if (episode_->done()) break;
    episode_->step(d.parameters, d.levels);  // same seed, same choices
  }
  update_preview();
}

void LiveSimulation::update_preview() {
  if (episode_->done()) return;
  pending_ = source_(episode_->observation());
  preview_ = preview_frame(*episode_, pending_);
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
