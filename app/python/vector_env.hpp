#pragma once
// n GuideEpisodes stepped together on a BatchPool, with Gymnasium's vector auto-reset: an
// episode that ends is reset at once (its next seed) and its row holds the new episode's first
// observation; the ended one's last observation, status and trajectory_hash are kept apart.
// Episode i plays scenarios[i % scenarios.size()] with seeds seed + i, seed + i + n,
// seed + i + 2n, ...: the results do not depend on the thread count.
#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

#include "app/python/batch_pool.hpp"
#include "app/python/guide_env.hpp"
#include "app/python/observation.hpp"

namespace sfgm::py {

// The batched results of the last step (or reset), owned by VectorEpisodes and written by its
// threads: field f's row i at obs[f].data() + i x row bytes; the flags are 0 or 1 (numpy's bool).
struct BatchResults {
  std::vector<std::vector<unsigned char>> obs;        // after the step (or after the auto-reset)
  std::vector<std::vector<unsigned char>> final_obs;  // the ended episodes' last observation
  std::vector<double> reward;
  std::vector<unsigned char> terminated, truncated;
  std::vector<unsigned char> ended;       // row i's episode ended at this step (and was reset)
  std::vector<std::int32_t> status;       // EpisodeStatus of the episode that stepped
  std::vector<std::uint64_t> final_hash;  // trajectory_hash of an ended episode (recording), else 0
  std::vector<std::uint64_t> final_seed;  // its seed, else 0
};

class VectorEpisodes {
 public:
  VectorEpisodes(const std::vector<Scenario>& scenarios, int n, std::uint64_t seed, int threads, LrfMethod lrf,
                 std::optional<int> max_steps, bool record);
  VectorEpisodes(const VectorEpisodes&) = delete;
  VectorEpisodes& operator=(const VectorEpisodes&) = delete;
  int size() const { return static_cast<int>(episodes_.size()); }
  const std::vector<ObsField>& fields() const { return fields_; }
  std::size_t row_bytes(std::size_t field) const { return row_bytes_[field]; }
  // Resets every episode to its first seed of the sequence (or of `seed`, when given); the
  // observations are then in results().obs.
  void reset(std::optional<std::uint64_t> seed);
  // One step, in two halves: start_step hands the episodes to the pool's threads, which already
  // work while the caller does something else; finish_step steps what is left and waits.
  // levels: n x 12, row-major, each checked 1..25 by the caller.
  void start_step(const int* levels);
  void finish_step();
  const BatchResults& results() const { return results_; }
  int threads() const { return pool_.threads(); }
  bool solo() const { return pool_.solo(); }

 private:
  void step_one(std::size_t i);
  std::vector<GuideEpisode> episodes_;
  std::vector<ObsField> fields_;
  std::vector<std::size_t> row_bytes_;
  std::uint64_t seed_;
  std::vector<std::uint64_t> episode_count_;  // episodes started by each row
  std::vector<int> levels_;                   // the step's, n x 12
  BatchResults results_;
  std::vector<ObsBuffers> obs_rows_, final_rows_;  // row i of results_.obs / final_obs
  std::function<void(std::size_t)> step_item_;     // step_one, made once
  BatchPool pool_;
};

std::size_t element_bytes(ObsType t);

}  // namespace sfgm::py
