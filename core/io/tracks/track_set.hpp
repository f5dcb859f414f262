#pragma once
// Recorded pedestrian tracks as the three standard data sets store them (docs/SCENARIO.md,
// "Recorded crowds"): ETH/BIWI obsmat.txt, TrajNet text and UCY .vsp splines, one reader per
// format (eth_obsmat.cpp, trajnet.cpp, ucy_vsp.cpp). Every reader gives the same rows: a
// frame, a person id and a position in metres. Rows with unknown values ("?", NaN, as in
// TrajNet test files) are skipped and counted; anything else a reader cannot read is refused
// with the file, the line and what is wrong (FileError).
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/base/crowd_tracks.hpp"
#include "core/io/tracks/homography.hpp"

namespace sfgm {

std::string_view track_format_name(TrackFormat format);  // "eth-obsmat", "trajnet", "ucy-vsp"
std::optional<TrackFormat> track_format_from_name(std::string_view name);
inline constexpr const char* kTrackFormatNames = "eth-obsmat, trajnet or ucy-vsp";

// One row of a track file: where person `id` was at video frame `frame`.
struct TrackRow {
  double frame = 0.0;
  std::int64_t id = 0;
  Vec2 position{0.0, 0.0};  // metres (ucy-vsp: after the homography)
  std::size_t line = 0;     // 1-based, for messages
};

// One person of the file, rows in time order.
struct Track {
  std::int64_t id = 0;
  std::vector<double> time_s;  // frame / frame rate
  std::vector<Vec2> position;
};

struct TrackSet {
  std::vector<Track> tracks;     // by id
  std::size_t rows = 0;          // rows read
  std::size_t skipped_rows = 0;  // rows with unknown values, left out
};

struct TrackReadOptions {
  TrackFormat format = TrackFormat::eth_obsmat;
  double frame_rate_hz = 25.0;           // time = frame / frame rate: the data sets differ
  std::optional<Homography> homography;  // ucy-vsp: pixels to metres (required there)
};

// What one format's reader gives: its rows, and how many it skipped.
struct TrackRows {
  std::vector<TrackRow> rows;
  std::size_t skipped = 0;
};
TrackRows read_eth_obsmat(const std::string& text, const std::string& file);
TrackRows read_trajnet(const std::string& text, const std::string& file);
TrackRows read_ucy_vsp(const std::string& text, const std::string& file, const Homography& homography);

// The rows grouped by person in time order; two rows of one person at one frame are refused.
TrackSet parse_tracks(const std::string& text, const std::string& file, const TrackReadOptions& options);
TrackSet load_tracks(const std::filesystem::path& file, const TrackReadOptions& options);  // throws FileError

}  // namespace sfgm
