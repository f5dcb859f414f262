#include "core/learn/guide_outcome.hpp"

#include <algorithm>
#include <cmath>

namespace sfgm {

double distance_to_robot_box(const AgentState& robot, const Vec2& p, double length_m, double width_m) {
  const Vec2 d = p - robot.position;
  const Vec2 ahead = unit_from_angle(robot.heading_rad);
  const Vec2 left(-ahead.y(), ahead.x());
  const double dx = std::max(0.0, std::abs(d.dot(ahead)) - length_m / 2.0);
  const double dy = std::max(0.0, std::abs(d.dot(left)) - width_m / 2.0);
  return std::hypot(dx, dy);
}

GuideOutcome guide_outcome(const Trajectory& t, double personal_m) {
  GuideOutcome o;
  o.robot_arrived = t.robot_arrived;
  o.partner_arrived = t.partner_arrived;
  // Frames stand for decision intervals; a finished episode's last frame is a place only.
  const std::size_t intervals =
      t.status != EpisodeStatus::running && !t.frames.empty() ? t.frames.size() - 1 : t.frames.size();
  for (std::size_t i = 0; i < intervals; ++i) {
    const Frame& f = t.frames[i];
    for (const AgentState& person : f.people)
      if (distance_to_robot_box(f.robot, person.position) - person.radius_m < personal_m) {
        o.personal_edge_time_s += t.decision_period_s;
        break;
      }
  }
  switch (t.status) {
    case EpisodeStatus::success:
    case EpisodeStatus::running:
      break;
    case EpisodeStatus::collision:
      o.failure_cause = "collision";
      break;
    case EpisodeStatus::partner_lost:
      o.failure_cause = "partner_lost";
      break;
    case EpisodeStatus::timeout: {
      if (t.robot_arrived) {
        o.failure_cause = "left_behind";
        break;
      }
      // Deadlock: stuck where it was for the last 10 s.
      o.failure_cause = "timeout";
      if (!t.frames.empty()) {
        const Frame& last = t.frames.back();
        for (auto it = t.frames.rbegin(); it != t.frames.rend(); ++it)
          if (last.time_s - it->time_s >= 10.0) {
            if ((last.robot.position - it->robot.position).norm() < 0.5) o.failure_cause = "deadlock";
            break;
          }
      }
      break;
    }
  }
  return o;
}

}  // namespace sfgm
