#include "core/gen/recorded_episodes.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "core/gen/generator_parts.hpp"
#include "core/io/scenario_io.hpp"
#include "core/io/tracks/track_summary.hpp"
#include "core/io/tracks/track_window.hpp"
#include "core/sim/path_planner.hpp"
#include "core/sim/replayed_crowd.hpp"

namespace sfgm {
namespace {

constexpr int kAttempts = 200;

// SplitMix64's finaliser: the draw of (seed, index, attempt) is independent of the others.
std::uint64_t mix(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}
constexpr double kStartClearance_m = 1.0;  // from any replayed person present at t = 0

// The candidate windows' starts (every 5 s) and their mean people present, sorted by density.
std::vector<std::pair<double, double>> windows_by_density(const TrackSet& set, double window_s) {
  const TrackSummary s = summarize_tracks(set, 1e9);
  std::vector<std::pair<double, double>> out;
  for (double start = s.start_s; start + window_s <= s.end_s + 1e-9 || out.empty(); start += 5.0) {
    out.push_back({mean_present(set, start, start + window_s), start});
    if (start + window_s > s.end_s) break;
  }
  std::sort(out.begin(), out.end());
  return out;
}

const char* tier_name(int tier) { return tier == 0 ? "low" : tier == 1 ? "medium" : "high"; }

// Where the window's people are at its start and middle: the episode goes through them.
Vec2 crowd_centre(const std::vector<ReplayTrack>& tracks, double window_s, const Vec2& fallback) {
  Vec2 sum(0.0, 0.0);
  int n = 0;
  for (const ReplayTrack& t : tracks)
    for (double at : {0.0, 0.5 * window_s})
      if (const auto p = replay_position(t, at)) {
        sum += *p;
        ++n;
      }
  return n > 0 ? Vec2(sum / n) : fallback;
}

bool clear_of_people(const std::vector<ReplayTrack>& tracks, const Vec2& p) {
  for (const ReplayTrack& t : tracks)
    for (double at : {0.0, 0.5, 1.0})
      if (const auto q = replay_position(t, at); q && (*q - p).norm() < kStartClearance_m) return false;
  return true;
}

Scenario episode_of(const RecordedRequest& r, const Bounds& area, double window_start, RecordedKind kind,
                    generation::Draw& d) {
  const std::vector<ReplayTrack> tracks = window_tracks(r.tracks, window_start, window_start + r.window_s, {});
  const Vec2 flow = main_flow(r.tracks);
  const Vec2 way = kind == RecordedKind::follow    ? flow
                   : kind == RecordedKind::against ? Vec2(-flow)
                                                   : generation::left_normal(flow) * (d.chance(0.5) ? 1.0 : -1.0);
  const Vec2 middle = 0.5 * (area.min + area.max);
  // Through the window's crowd, kept where the way fits in the area (its middle across the way).
  const Vec2 crowd = crowd_centre(tracks, r.window_s, middle) + d.point(-1.0, 1.0, -1.0, 1.0);
  const Vec2 off = crowd - middle;
  const Vec2 centre = middle + off - way * way.dot(off);
  // Start and goal inside the people's area, the partner 1.2 m behind the start: half the
  // area's extent along the way, less that, at most 7 m.
  const Vec2 size = area.max - area.min;
  const double room = std::min(7.0, 0.5 * (std::abs(way.x()) * size.x() + std::abs(way.y()) * size.y()) - 1.5);
  const double half = room >= 2.0 ? d.uniform(std::max(2.0, 0.6 * room), room) : 2.0;
  Scenario s;
  s.robot_start = {centre - half * way, angle_of(way)};
  s.goal = {centre + half * way, 0.5};
  s.partner.start = s.robot_start.position - 1.2 * way;
  // The bounds hold the people's area, the walls and the episode's agents with a margin.
  s.bounds = {area.min - Vec2(1.0, 1.0), area.max + Vec2(1.0, 1.0)};
  auto include = [&s](const Vec2& p, double margin_m) {
    s.bounds.min = s.bounds.min.cwiseMin(p - Vec2(margin_m, margin_m));
    s.bounds.max = s.bounds.max.cwiseMax(p + Vec2(margin_m, margin_m));
  };
  for (const Vec2& p : {s.robot_start.position, s.goal.position, s.partner.start}) include(p, 1.5);
  for (const auto& [a, b] : r.walls) {
    include(a, 0.1);
    include(b, 0.1);
  }
  for (const auto& [a, b] : r.walls) s.obstacles.push_back(WallObstacle{{a, b}, false});
  s.time_limit_s = r.window_s;
  CrowdTracks c;
  c.file = r.track_file;
  c.format = r.format;
  c.frame_rate_hz = r.frame_rate_hz;
  c.window_start_s = window_start;
  c.window_end_s = window_start + r.window_s;
  c.radius_m = r.radius_m;
  c.homography = r.homography;
  s.crowd_tracks.push_back(c);
  const bool clear = clear_of_people(tracks, s.robot_start.position) && clear_of_people(tracks, s.partner.start);
  if (!clear) s.name = "crowded";  // someone stands on a start: refused by the caller
  return s;
}

}  // namespace

const char* recorded_kind_name(RecordedKind kind) {
  return kind == RecordedKind::cross ? "cross" : kind == RecordedKind::against ? "against" : "follow";
}

Vec2 main_flow(const TrackSet& set) {
  Vec2 sum(0.0, 0.0);
  for (const Track& t : set.tracks)
    if (t.position.size() >= 2) sum += unit_or_zero(t.position.back() - t.position.front());
  const Vec2 flow = unit_or_zero(sum);
  return flow.squaredNorm() > 0.0 ? flow : Vec2(1.0, 0.0);
}

Scenario generate_recorded(const RecordedRequest& r, std::uint64_t seed, int index) {
  const auto kind = static_cast<RecordedKind>(index % 3);
  const int tier = (index / 3) % 3;
  const auto windows = windows_by_density(r.tracks, r.window_s);
  const TrackSummary summary = summarize_tracks(r.tracks, 1e9);
  // The tier's share of the windows sorted by density: its third, or all when there are few.
  const std::size_t n = windows.size();
  const std::size_t lo = n >= 3 ? n * static_cast<std::size_t>(tier) / 3 : 0;
  const std::size_t hi = n >= 3 ? n * static_cast<std::size_t>(tier + 1) / 3 : n;
  char name[32];
  std::snprintf(name, sizeof name, "recorded_%03d", index);
  for (int attempt = 0; attempt < kAttempts; ++attempt) {
    generation::Draw d(mix(mix(mix(seed) ^ static_cast<std::uint64_t>(index)) ^ static_cast<std::uint64_t>(attempt)));
    const auto& [density, start] = windows[lo + static_cast<std::size_t>(d.integer(0, static_cast<int>(hi - lo) - 1))];
    Scenario s = episode_of(r, summary.bounds, start, kind, d);
    if (s.name == "crowded") continue;
    s.name = name;
    char description[240];
    std::snprintf(description, sizeof description,
                  "Recorded crowd: %s the main flow, density tier %s (%.1f people on average), window [%g, %g] s "
                  "of %s.",
                  recorded_kind_name(kind), tier_name(tier), density, start, start + r.window_s, r.track_file.c_str());
    s.description = description;
    if (!check_scenario(s, s.name).empty()) continue;
    if (!plan_path(s, s.robot_start.position, s.goal.position) || !plan_path(s, s.partner.start, s.goal.position))
      continue;
    return s;
  }
  throw std::runtime_error(std::string(name) + ": no " + recorded_kind_name(kind) +
                           " episode fits the file's area in " + std::to_string(kAttempts) + " draws");
}

std::vector<Scenario> generate_recorded_set(const RecordedRequest& r, int count, std::uint64_t seed) {
  std::vector<Scenario> out;
  for (int i = 0; i < count; ++i) out.push_back(generate_recorded(r, seed, i));
  return out;
}

}  // namespace sfgm
