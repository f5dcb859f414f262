#include "app/studio/core/replay.hpp"

#include <cmath>

namespace sfgm::studio {

std::optional<std::size_t> first_collision_frame(const Trajectory& t) {
  for (std::size_t i = 0; i < t.frames.size(); ++i)
    if (!t.frames[i].collisions.empty()) return i;
  return std::nullopt;
}

std::optional<std::size_t> largest_heading_change_frame(const Trajectory& t) {
  std::optional<std::size_t> best;
  double best_change = -1.0;
  for (std::size_t i = 1; i < t.frames.size(); ++i) {
    const double change = std::abs(wrap_angle(t.frames[i].robot.heading_rad - t.frames[i - 1].robot.heading_rad));
    if (change > best_change) {
      best_change = change;
      best = i - 1;
    }
  }
  return best;
}

Trajectory trajectory_prefix(const Trajectory& t, std::size_t end) {
  Trajectory p;
  p.scenario_name = t.scenario_name;
  p.seed = t.seed;
  p.decision_period_s = t.decision_period_s;
  p.head_model = t.head_model;
  p.status = end >= t.frames.size() ? t.status : EpisodeStatus::running;
  const std::size_t n = std::min(end, t.frames.size());
  p.frames.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    Frame f = t.frames[i];
    f.scan = {};
    p.frames.push_back(std::move(f));
  }
  p.end_time_s = n > 0 ? p.frames.back().time_s : 0.0;
  if (end >= t.frames.size()) p.end_time_s = t.end_time_s;
  return p;
}

}  // namespace sfgm::studio
