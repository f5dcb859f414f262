#pragma once
// The episode behind sfgm.GuideEnv, without Python: the same step loop as `sfgm run`
// (run_episode, core/learn/parameter_source.cpp) with the caller choosing the 12 levels of
// each decision, so an episode driven with fixed levels has the trajectory_hash of
// `sfgm run --params LEVELS --json` for the same scenario and seed.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "core/base/scenario.hpp"
#include "core/model/decision.hpp"
#include "core/sim/episode.hpp"

namespace sfgm::py {

// Gymnasium's ending of an episode: terminated by the task (success, collision, partner lost),
// truncated by a time limit (the scenario's, or max_steps decisions).
struct StepEnd {
  bool terminated = false;
  bool truncated = false;
};

class GuideEpisode {
 public:
  // max_steps: decisions after which an episode is truncated (none: the scenario's time limit only).
  // record: keep every frame, as `sfgm run` does, for the trajectory_hash (false: no hash, and
  // no cost of recording and hashing).
  GuideEpisode(Scenario scenario, LrfMethod lrf, std::optional<int> max_steps, bool record = true);

  // Starts the episode of `seed`; without one, the next seed of the sequence the last seeded
  // reset started (the scenario's seed before any): seed s, then s + 1, s + 2, ...
  void reset(std::optional<std::uint64_t> seed);
  // One decision with these levels (each 1..25, checked by the caller); the recorded frame.
  const Frame& step(const ParameterLevels& levels);

  bool started() const { return episode_ != nullptr; }
  const Episode& episode() const { return *episode_; }
  const Scenario& scenario() const { return scenario_; }
  std::uint64_t seed() const { return seed_; }
  StepEnd end() const;
  bool over() const { return end().terminated || end().truncated; }
  // trajectory_hash of the episode so far (core/sim/trajectory.hpp); none unless recording.
  std::optional<std::uint64_t> hash() const;
  int beam_count() const { return beam_count_; }
  double max_range_m() const { return max_range_m_; }

 private:
  Scenario scenario_;
  EpisodeConfig config_;
  std::optional<int> max_steps_;
  std::unique_ptr<Episode> episode_;
  std::uint64_t seed_ = 0;
  std::uint64_t next_seed_ = 0;
  int beam_count_ = 0;
  double max_range_m_ = 0.0;
};

}  // namespace sfgm::py
