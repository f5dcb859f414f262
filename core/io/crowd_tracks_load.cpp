#include "core/io/crowd_tracks_load.hpp"

#include <memory>

#include "core/io/scenario_limits.hpp"
#include "core/io/tracks/track_set.hpp"
#include "core/io/tracks/track_window.hpp"

namespace sfgm {
namespace {

std::string number_text(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.6g", v);
  return buffer;
}

}  // namespace

std::vector<FileIssue> load_crowd_tracks(Scenario& scenario, const std::filesystem::path& folder,
                                         const std::string& scenario_file) {
  std::vector<FileIssue> issues;
  std::size_t replayed = 0;
  for (std::size_t i = 0; i < scenario.crowd_tracks.size(); ++i) {
    CrowdTracks& c = scenario.crowd_tracks[i];
    const std::string at = "/crowd_tracks/" + std::to_string(i);
    TrackReadOptions options;
    options.format = c.format;
    options.frame_rate_hz = c.frame_rate_hz;
    TrackSet set;
    try {
      if (c.format == TrackFormat::ucy_vsp) options.homography = load_homography(folder / c.homography);
      set = load_tracks(folder / c.file, options);
    } catch (const FileError& e) {
      issues.push_back({scenario_file, at + "/file", 0, 0, std::string("cannot be replayed: ") + e.what()});
      continue;
    }
    auto replay =
        std::make_shared<std::vector<ReplayTrack>>(window_tracks(set, c.window_start_s, c.window_end_s, c.transform));
    if (replay->empty()) {
      double first = 0.0, last = 0.0;
      for (std::size_t k = 0; k < set.tracks.size(); ++k) {
        const Track& t = set.tracks[k];
        first = k == 0 ? t.time_s.front() : std::min(first, t.time_s.front());
        last = k == 0 ? t.time_s.back() : std::max(last, t.time_s.back());
      }
      issues.push_back({scenario_file, at + "/window_s", 0, 0,
                        "the window [" + number_text(c.window_start_s) + ", " + number_text(c.window_end_s) +
                            "] s holds no row of " + (folder / c.file).string() + " (its rows span " +
                            number_text(first) + " to " + number_text(last) + " s at " + number_text(c.frame_rate_hz) +
                            " Hz)"});
      continue;
    }
    replayed += replay->size();
    c.replay = std::move(replay);
  }
  if (replayed > kMaxReplayedPeople)
    issues.push_back({scenario_file, "/crowd_tracks", 0, 0,
                      "replays " + std::to_string(replayed) + " people, more than the limit of " +
                          std::to_string(kMaxReplayedPeople)});
  return issues;
}

}  // namespace sfgm
