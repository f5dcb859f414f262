#pragma once
// A scenario's part of a track file (crowd_tracks, docs/SCENARIO.md): the rows inside the
// window, moved to episode time and placed by the transform.
#include <vector>

#include "core/base/crowd_tracks.hpp"
#include "core/io/tracks/track_set.hpp"

namespace sfgm {

// swap_xy, flip_x, flip_y, the rotation about the origin, then the translation.
Vec2 apply_transform(const TrackTransform& transform, const Vec2& file_point);

// Every person with a row in [start_s, end_s] (track time), those rows only, at episode time
// (track time - start_s) and scenario coordinates; people without a row there are left out.
std::vector<ReplayTrack> window_tracks(const TrackSet& tracks, double start_s, double end_s,
                                       const TrackTransform& transform);

}  // namespace sfgm
