#pragma once
// Recorded pedestrian tracks replayed in a scenario (format version 3, "crowd_tracks";
// docs/SCENARIO.md): where the file is, which part of it plays and how it is placed. Plain
// data; the readers are in core/tracks, the replay in core/sim/replayed_crowd.hpp.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/base/vec2.hpp"

namespace sfgm {

// The three standard data sets' text formats (core/tracks/track_format.hpp names them).
enum class TrackFormat : std::uint8_t { eth_obsmat, trajnet, ucy_vsp };

// File coordinates to scenario coordinates, applied in this order: swap_xy, flip_x (x -> -x),
// flip_y, the rotation about the origin, then the translation.
struct TrackTransform {
  Vec2 translate{0.0, 0.0};
  double rotate_deg = 0.0;
  bool swap_xy = false;
  bool flip_x = false;
  bool flip_y = false;
};

// One replayed person: the file's rows inside the window, in episode time (track time minus
// the window's start) and scenario coordinates, time increasing.
struct ReplayTrack {
  std::int64_t id = 0;  // the file's person id
  std::vector<double> time_s;
  std::vector<Vec2> position;
};

struct CrowdTracks {
  std::string file;  // relative to the scenario file's folder
  TrackFormat format = TrackFormat::eth_obsmat;
  double frame_rate_hz = 25.0;  // time = frame / frame rate
  double window_start_s = 0.0;  // episode time t plays track time window_start_s + t
  double window_end_s = 60.0;
  TrackTransform transform;
  double radius_m = 0.2;
  std::string homography;         // ucy-vsp: the 3x3 pixel-to-metre file (H.txt), relative like `file`
  bool pause_on_collide = false;  // a replayed person stops for good after his first contact
  // The window's tracks, filled when the scenario is loaded from a file (shared: scenarios
  // are copied often); null for a scenario read without its folder (a recording's header).
  std::shared_ptr<const std::vector<ReplayTrack>> replay;
};

}  // namespace sfgm
