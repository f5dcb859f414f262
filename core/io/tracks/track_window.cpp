#include "core/io/tracks/track_window.hpp"

#include <cmath>
#include <utility>

namespace sfgm {

Vec2 apply_transform(const TrackTransform& t, const Vec2& file_point) {
  Vec2 p = file_point;
  if (t.swap_xy) p = Vec2(p.y(), p.x());
  if (t.flip_x) p.x() = -p.x();
  if (t.flip_y) p.y() = -p.y();
  if (t.rotate_deg != 0.0) p = rotate(p, t.rotate_deg * (kPi / 180.0));
  return p + t.translate;
}

std::vector<ReplayTrack> window_tracks(const TrackSet& tracks, double start_s, double end_s,
                                       const TrackTransform& transform) {
  std::vector<ReplayTrack> out;
  for (const Track& track : tracks.tracks) {
    ReplayTrack r;
    r.id = track.id;
    for (std::size_t i = 0; i < track.time_s.size(); ++i) {
      if (track.time_s[i] < start_s || track.time_s[i] > end_s) continue;
      r.time_s.push_back(track.time_s[i] - start_s);
      r.position.push_back(apply_transform(transform, track.position[i]));
    }
    if (!r.time_s.empty()) out.push_back(std::move(r));
  }
  return out;
}

}  // namespace sfgm
