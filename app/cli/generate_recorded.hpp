#pragma once
// `sfgm generate recorded --tracks FILE ...`: episodes drawn from a recorded track file
// (core/gen/recorded_episodes.hpp), written with the track file copied beside them.
#include <cstdint>
#include <filesystem>
#include <string>

namespace sfgm::cli {

struct RecordedOptions {
  std::string tracks, format, homography, walls;
  double frame_rate_hz = 0.0;
  double window_s = 60.0;
};

// `sfgm generate`'s output directory, created if missing; a dangling symbolic link or a file
// there is refused by what it is (FileError).
void prepare_output_directory(const std::string& out);
// Whether `file` exists and holds something else than `text`; a directory of that name is
// refused (FileError): it is no file to compare or replace.
bool holds_other(const std::filesystem::path& file, const std::string& text);

void generate_recorded_files(const RecordedOptions& options, int count, std::uint64_t seed, const std::string& out,
                             bool overwrite);

}  // namespace sfgm::cli
