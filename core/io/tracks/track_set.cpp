// Grouping a track file's rows by person (track_set.hpp).
#include "core/io/tracks/track_set.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "core/io/json_reader.hpp"
#include "core/io/tracks/track_text.hpp"

namespace sfgm {
namespace {
constexpr std::size_t kMaxTrackFileBytes = 256u << 20;  // the largest data set file is a few MB
}

std::string_view track_format_name(TrackFormat format) {
  switch (format) {
    case TrackFormat::eth_obsmat:
      return "eth-obsmat";
    case TrackFormat::trajnet:
      return "trajnet";
    case TrackFormat::ucy_vsp:
      return "ucy-vsp";
  }
  return "eth-obsmat";
}

std::optional<TrackFormat> track_format_from_name(std::string_view name) {
  for (TrackFormat f : {TrackFormat::eth_obsmat, TrackFormat::trajnet, TrackFormat::ucy_vsp})
    if (track_format_name(f) == name) return f;
  return std::nullopt;
}

TrackSet parse_tracks(const std::string& text, const std::string& file, const TrackReadOptions& options) {
  if (!(options.frame_rate_hz > 0.0) || !std::isfinite(options.frame_rate_hz))
    throw FileError(file, "the frame rate must be a positive number of frames per second");
  TrackRows read;
  switch (options.format) {
    case TrackFormat::eth_obsmat:
      read = read_eth_obsmat(text, file);
      break;
    case TrackFormat::trajnet:
      read = read_trajnet(text, file);
      break;
    case TrackFormat::ucy_vsp:
      if (!options.homography) throw FileError(file, "ucy-vsp needs a homography (H.txt) from pixels to metres");
      read = read_ucy_vsp(text, file, *options.homography);
      break;
  }
  // Stable: rows of one person at one frame stay in file order, so the message names both lines.
  std::stable_sort(read.rows.begin(), read.rows.end(),
                   [](const TrackRow& a, const TrackRow& b) { return a.id != b.id ? a.id < b.id : a.frame < b.frame; });
  track_text::LineErrors errors(file);
  TrackSet out;
  out.rows = read.rows.size();
  out.skipped_rows = read.skipped;
  for (std::size_t i = 0; i < read.rows.size(); ++i) {
    const TrackRow& row = read.rows[i];
    if (out.tracks.empty() || out.tracks.back().id != row.id) out.tracks.push_back({row.id, {}, {}});
    Track& track = out.tracks.back();
    if (i > 0 && read.rows[i - 1].id == row.id && read.rows[i - 1].frame == row.frame) {
      errors.add(row.line, "person " + std::to_string(row.id) + " already has a row at this frame (line " +
                               std::to_string(read.rows[i - 1].line) + ")");
      continue;
    }
    track.time_s.push_back(row.frame / options.frame_rate_hz);
    track.position.push_back(row.position);
  }
  errors.throw_if_any();
  return out;
}

TrackSet load_tracks(const std::filesystem::path& file, const TrackReadOptions& options) {
  return parse_tracks(read_text_file(file.string(), kMaxTrackFileBytes), file.string(), options);
}

}  // namespace sfgm
