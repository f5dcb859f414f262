#pragma once
// `sfgm generate recorded --tracks FILE ...`: episodes drawn from a recorded track file
// (core/gen/recorded_episodes.hpp), written with the track file copied beside them.
#include <cstdint>
#include <string>

namespace sfgm::cli {

struct RecordedOptions {
  std::string tracks, format, homography, walls;
  double frame_rate_hz = 0.0;
  double window_s = 60.0;
};

void generate_recorded_files(const RecordedOptions& options, int count, std::uint64_t seed, const std::string& out,
                             bool overwrite);

}  // namespace sfgm::cli
