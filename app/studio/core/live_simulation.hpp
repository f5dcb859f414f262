#pragma once
// The live episode the studio plays: the open scenario, a seed, the core's Episode and a
// parameter source (fixed mid levels or a policy). Frames 0..n-1 are the recorded ones;
// while the episode runs, frame n is a preview of the present state (what the robot
// senses now, the forces it would apply with the parameters in force).
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/base/scenario.hpp"
#include "core/learn/parameter_source.hpp"
#include "core/sim/episode.hpp"

namespace sfgm::studio {

// The mid levels of Table II every decision (core/learn/parameter_source.hpp).
std::shared_ptr<ParameterSource> fixed_mid_levels();

class LiveSimulation {
 public:
  LiveSimulation(Scenario scenario, std::uint64_t seed, std::shared_ptr<ParameterSource> source);

  void reset(std::uint64_t seed);
  void set_source(std::shared_ptr<ParameterSource> source, std::string name);
  const std::string& source_name() const { return source_name_; }

  // One decision; false when the episode had already ended.
  bool step();
  // Branching: re-simulates the episode up to frame k with the decisions it recorded (same
  // seed, so the very same frames) and drops what came after; the next step continues from
  // frame k with the current source. False when k is not before the head.
  bool branch_at(std::size_t k);
  // Restarts the episode and steps it with the decisions recorded in frames [0, k) (a
  // recording of the same scenario and seed gives the very same frames).
  void replay_decisions(const std::vector<Frame>& frames, std::size_t k);
  // Drag to perturb: the hand applies to the following steps until cleared; each step's
  // frame records the hand it ran with (Frame::hand), so branching, and replaying a
  // recording's decisions, re-simulate the drag as it happened.
  void set_hand(const std::optional<Hand>& hand) {
    episode_->set_hand(hand);
    preview_.hand = hand;  // the head shows where it is pulled before the next step
  }
  const std::optional<Hand>& hand() const { return episode_->hand(); }
  std::size_t perturbed_steps() const;  // steps of this episode that ran with a hand
  bool done() const { return episode_->done(); }
  EpisodeStatus status() const { return episode_->status(); }
  std::uint64_t seed() const { return seed_; }

  std::size_t frame_count() const;  // recorded frames, plus the preview while running
  const Frame& frame(std::size_t i) const;
  const Trajectory& trajectory() const { return episode_->trajectory(); }
  const Scenario& scenario() const { return scenario_; }
  Scenario& scenario_for_edit() { return scenario_; }  // reset() rebuilds from it
  const Episode& episode() const { return *episode_; }

 private:
  void update_preview();
  void resimulate(const std::vector<Decision>& decisions, const std::vector<std::optional<Hand>>& hands);
  static EpisodeConfig episode_config();
  Scenario scenario_;
  std::uint64_t seed_;
  std::shared_ptr<ParameterSource> source_;
  std::string source_name_ = "fixed (mid levels)";
  std::unique_ptr<Episode> episode_;
  Decision pending_;
  Frame preview_;
};

}  // namespace sfgm::studio
