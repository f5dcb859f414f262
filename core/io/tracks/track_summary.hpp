#pragma once
// What `sfgm tracks` prints about a track file: how many people, for how long, how many at
// once, where, and how dense over time; how a user picks the windows of a scenario.
#include <cstddef>
#include <nlohmann/json.hpp>
#include <vector>

#include "core/base/scenario.hpp"
#include "core/io/tracks/track_set.hpp"

namespace sfgm {

struct TrackDensity {
  double time_s = 0.0;         // the bin [time_s, time_s + step) in track time
  std::size_t people = 0;      // people present at some moment of the bin
  double people_per_m2 = 0.0;  // people over the area of the file's bounds
};

struct TrackSummary {
  std::size_t people = 0;
  double start_s = 0.0, end_s = 0.0;  // first and last row, track time
  double duration_s = 0.0;
  std::size_t max_simultaneous = 0;  // most people present at once (each from his first row to his last)
  Bounds bounds;
  std::vector<TrackDensity> density;
  std::size_t skipped_rows = 0;
};

TrackSummary summarize_tracks(const TrackSet& tracks, double density_step_s = 10.0);
// Exactly the keys people, duration_s, max_simultaneous, bounds, density, skipped_rows.
nlohmann::json summary_json(const TrackSummary& summary);

// The mean number of people present in [from_s, to_s] (track time), sampled every second.
double mean_present(const TrackSet& tracks, double from_s, double to_s);

}  // namespace sfgm
