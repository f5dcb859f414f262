#include "core/io/tracks/track_summary.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace sfgm {
namespace {

bool present(const Track& t, double time_s) {
  return !t.time_s.empty() && t.time_s.front() <= time_s && time_s <= t.time_s.back();
}

// Most intervals [first, last] that overlap at one instant (a start at the time of an end counts both).
std::size_t max_overlap(const TrackSet& set) {
  std::vector<std::pair<double, int>> events;
  for (const Track& t : set.tracks) {
    if (t.time_s.empty()) continue;
    events.push_back({t.time_s.front(), 0});  // starts sort before ends at one time
    events.push_back({t.time_s.back(), 1});
  }
  std::sort(events.begin(), events.end());
  std::size_t now = 0, most = 0;
  for (const auto& [time, kind] : events) {
    if (kind == 0)
      most = std::max(most, ++now);
    else
      --now;
  }
  return most;
}

}  // namespace

TrackSummary summarize_tracks(const TrackSet& set, double step_s) {
  TrackSummary s;
  s.skipped_rows = set.skipped_rows;
  s.max_simultaneous = max_overlap(set);
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  Vec2 min(lo, lo), max(hi, hi);
  for (const Track& t : set.tracks) {
    if (t.time_s.empty()) continue;
    ++s.people;
    lo = std::min(lo, t.time_s.front());
    hi = std::max(hi, t.time_s.back());
    for (const Vec2& p : t.position) {
      min = min.cwiseMin(p);
      max = max.cwiseMax(p);
    }
  }
  if (s.people == 0) return s;
  s.start_s = lo;
  s.end_s = hi;
  s.duration_s = hi - lo;
  s.bounds = {min, max};
  const double area = (max - min).prod();
  const std::size_t bins = std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(s.duration_s / step_s)));
  for (std::size_t b = 0; b < bins && b < 100000; ++b) {
    const double from = lo + static_cast<double>(b) * step_s, to = from + step_s;
    TrackDensity d;
    d.time_s = from;
    for (const Track& t : set.tracks)
      if (!t.time_s.empty() && t.time_s.front() < to && t.time_s.back() >= from) ++d.people;
    d.people_per_m2 = area > 0.0 ? static_cast<double>(d.people) / area : 0.0;
    s.density.push_back(d);
  }
  return s;
}

nlohmann::json summary_json(const TrackSummary& s) {
  nlohmann::json density = nlohmann::json::array();
  for (const TrackDensity& d : s.density)
    density.push_back({{"time_s", d.time_s}, {"people", d.people}, {"people_per_m2", d.people_per_m2}});
  return {{"people", s.people},
          {"duration_s", s.duration_s},
          {"max_simultaneous", s.max_simultaneous},
          {"bounds", {{"min", {s.bounds.min.x(), s.bounds.min.y()}}, {"max", {s.bounds.max.x(), s.bounds.max.y()}}}},
          {"density", std::move(density)},
          {"skipped_rows", s.skipped_rows}};
}

double mean_present(const TrackSet& set, double from_s, double to_s) {
  std::size_t samples = 0, total = 0;
  for (double t = from_s; t <= to_s + 1e-9; t += 1.0, ++samples)
    for (const Track& track : set.tracks) total += present(track, t) ? 1 : 0;
  return samples == 0 ? 0.0 : static_cast<double>(total) / static_cast<double>(samples);
}

}  // namespace sfgm
