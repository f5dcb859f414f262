#pragma once
// Episodes drawn from a recorded track file (`sfgm generate recorded`, docs/SCENARIO.md,
// "Recorded crowds"), after SocNavBench: each is a window of the file and a robot start and
// goal of one of three kinds, across the crowd's main flow, against it or along it. Windows
// are chosen by density: the candidate windows' mean number of people present is split in
// three tiers (low, medium, high), and the episodes go round the kinds and the tiers. Each
// scenario is a pure function of the file, the options and (seed, index).
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "core/base/scenario.hpp"
#include "core/io/tracks/track_set.hpp"

namespace sfgm {

enum class RecordedKind { cross, against, follow };
const char* recorded_kind_name(RecordedKind kind);

struct RecordedRequest {
  TrackSet tracks;         // the file, read
  std::string track_file;  // its name in the scenarios (copied beside them)
  TrackFormat format = TrackFormat::eth_obsmat;
  double frame_rate_hz = 25.0;
  std::string homography;                    // ucy-vsp: its name beside the scenarios
  std::vector<std::pair<Vec2, Vec2>> walls;  // the data set's obstacles, in the file's metres
  double window_s = 60.0;                    // each episode's window and time limit
  double radius_m = 0.2;
};

// Scenario `index` ("recorded_<index, 3 digits>"); throws std::runtime_error if no start and
// goal of its kind fit the file's area in 200 draws.
Scenario generate_recorded(const RecordedRequest& request, std::uint64_t seed, int index);
std::vector<Scenario> generate_recorded_set(const RecordedRequest& request, int count, std::uint64_t seed);

// The crowd's main flow: the mean of every person's unit displacement, first row to last
// (+x when they cancel out).
Vec2 main_flow(const TrackSet& tracks);

}  // namespace sfgm
