#pragma once
// n GuideEpisodes stepped together on a BatchPool, with Gymnasium's vector auto-reset: an
// episode that ends is reset at once (its next seed) and its row holds the new episode's first
// observation; the ended one's last observation, status and trajectory_hash are kept apart.
// Episode i plays scenarios[i % scenarios.size()] with seeds seed + i, seed + i + n,
// seed + i + 2n, ...: the results do not depend on the thread count.
#include <cstdint>
#include <optional>
#include <vector>

#include "app/python/batch_pool.hpp"
#include "app/python/guide_env.hpp"
#include "app/python/observation.hpp"

namespace sfgm::py {

// Caller-owned batched outputs of one step: field f's row i at fields[f] + i x row bytes.
struct BatchBuffers {
  ObsBuffers obs;        // rows of the observation after the step (or after the auto-reset)
  ObsBuffers final_obs;  // rows of the ended episodes' last observation
  double* reward = nullptr;
  bool* terminated = nullptr;
  bool* truncated = nullptr;
  bool* ended = nullptr;                // row i's episode ended at this step (and was reset)
  std::int32_t* status = nullptr;       // EpisodeStatus of the episode that stepped
  std::uint64_t* final_hash = nullptr;  // trajectory_hash of an ended episode (recording), else 0
  std::uint64_t* final_seed = nullptr;  // its seed, else 0
};

class VectorEpisodes {
 public:
  VectorEpisodes(const std::vector<Scenario>& scenarios, int n, std::uint64_t seed, int threads, LrfMethod lrf,
                 std::optional<int> max_steps, bool record);
  int size() const { return static_cast<int>(episodes_.size()); }
  const std::vector<ObsField>& fields() const { return fields_; }
  // Resets every episode to its first seed of the sequence (or of `seed`, when given).
  void reset(std::optional<std::uint64_t> seed, const ObsBuffers& obs);
  // levels: n x 12, row-major, each checked 1..25 by the caller.
  void step(const int* levels, const BatchBuffers& out);
  int threads() const { return pool_.threads(); }

 private:
  ObsBuffers row(const ObsBuffers& b, std::size_t i) const;
  std::vector<GuideEpisode> episodes_;
  std::vector<ObsField> fields_;
  std::vector<std::size_t> row_bytes_;
  std::uint64_t seed_;
  std::vector<std::uint64_t> episode_count_;  // episodes started by each row
  BatchPool pool_;
};

std::size_t element_bytes(ObsType t);

}  // namespace sfgm::py
