// The checks of a scenario's crowd_tracks entries (format version 3, docs/SCENARIO.md,
// "Recorded crowds"): the window, the transform and the fields; the file itself is checked
// when it is read (crowd_tracks_load.cpp).
#include <cmath>
#include <string>

#include "core/io/json_reader.hpp"
#include "core/io/scenario_issue_log.hpp"
#include "core/io/scenario_limits.hpp"

namespace sfgm::scenario_detail {
namespace {

void check_entry(const CrowdTracks& c, const std::string& at, IssueLog& log) {
  if (log.usable(at + "/file")) {
    if (c.file.empty())
      log.error(at + "/file", "must name the track file (relative to the scenario's folder)");
    else if (escape_control(c.file) != c.file)
      log.error(at + "/file", "holds characters that cannot be shown as they are: \"" + escape_control(c.file) + "\"");
  }
  log.in_range(c.frame_rate_hz, at + "/frame_rate_hz", 0.0, false, 1000.0);
  const std::string window = at + "/window_s";
  log.finite(Vec2(c.window_start_s, c.window_end_s), window);
  if (log.usable(window)) {
    if (c.window_start_s < 0.0)
      log.error(window + "/0", "the window starts at track time " + format_number(c.window_start_s) + " s, before 0");
    else if (!(c.window_end_s > c.window_start_s))
      log.error(window, "the window must end after it starts, got [" + format_number(c.window_start_s) + ", " +
                            format_number(c.window_end_s) + "]");
    else if (c.window_end_s - c.window_start_s > kMaxTimeLimit_s)
      log.error(window, "the window is longer than " + format_number(kMaxTimeLimit_s) + " s");
  }
  log.finite(c.transform.translate, at + "/transform/translate");
  log.in_range(c.transform.rotate_deg, at + "/transform/rotate_deg", -360.0, true, 360.0);
  log.in_range(c.radius_m, at + "/radius_m", 0.0, false, kMaxPersonRadius_m);
  if (c.format == TrackFormat::ucy_vsp && c.homography.empty() && log.usable(at + "/format"))
    log.error(at + "/homography", "a ucy-vsp file is in pixels: name its homography file (H.txt) here");
  if (c.format != TrackFormat::ucy_vsp && !c.homography.empty() && log.usable(at + "/homography"))
    log.error(at + "/homography", "only ucy-vsp files take a homography (the other formats are in metres)");
}

}  // namespace

void check_crowd_tracks(const Scenario& s, IssueLog& log) {
  if (s.crowd_tracks.size() > kMaxCrowdTrackFiles)
    log.error("/crowd_tracks", "holds " + std::to_string(s.crowd_tracks.size()) + " entries, more than the limit of " +
                                   std::to_string(kMaxCrowdTrackFiles));
  for (std::size_t i = 0; i < s.crowd_tracks.size() && i < kMaxCrowdTrackFiles; ++i)
    check_entry(s.crowd_tracks[i], index_pointer("/crowd_tracks", i), log);
}

}  // namespace sfgm::scenario_detail
