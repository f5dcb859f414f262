#include "core/learn/measures.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/learn/guide_outcome.hpp"
#include "core/sim/crowd_alone.hpp"

namespace sfgm {
namespace {

constexpr double kNever = std::numeric_limits<double>::infinity();

// The person the episode's last contact with the robot was with (-1 if none).
int person_hit_last(const Trajectory& t) {
  int person = -1;
  for (const Frame& f : t.frames)
    for (const CollisionEvent& e : f.collisions)
      if (e.a.kind == BodyKind::robot && e.b.kind == BodyKind::person) person = e.b.index;
  return person;
}

}  // namespace

double spl(bool success, double path_m, double planned_m) {
  const double longer = std::max(path_m, planned_m);
  return success && longer > 0.0 ? planned_m / longer : 0.0;
}

double time_ratio(double time_s, double planned_m, double partner_top_speed_mps) {
  if (planned_m <= 0.0 || partner_top_speed_mps <= 0.0) return 0.0;
  return time_s / (planned_m / partner_top_speed_mps);
}

double time_to_collision_s(const Vec2& p, const Vec2& v, double r_m) {
  const double c = p.squaredNorm() - r_m * r_m;
  if (c <= 0.0) return 0.0;
  const double a = v.squaredNorm(), b = p.dot(v);  // |p + v t|^2 = r^2: a t^2 + 2 b t + c = 0
  if (a <= 0.0 || b >= 0.0) return kNever;         // standing still relative, or moving apart
  const double disc = b * b - a * c;
  if (disc < 0.0) return kNever;  // passes clear
  return (-b - std::sqrt(disc)) / a;
}

double min_ttc_s(const Trajectory& t, const MeasureConfig& c) {
  double least = c.ttc_cap_s;
  for (const Frame& f : t.frames)
    for (const AgentState& person : f.people) {
      const double ttc = time_to_collision_s(person.position - f.robot.position, person.velocity - f.robot.velocity,
                                             f.robot.radius_m + person.radius_m);
      least = std::min(least, ttc);
    }
  return least;
}

int near_misses(const Trajectory& t, const MeasureConfig& c) {
  int count = 0;
  std::vector<char> inside;
  for (const Frame& f : t.frames) {
    inside.resize(std::max(inside.size(), f.people.size()), 0);
    for (std::size_t j = 0; j < f.people.size(); ++j) {
      const AgentState& person = f.people[j];
      const bool near = distance_to_robot_box(f.robot, person.position) - person.radius_m < c.near_miss_m;
      if (near && !inside[j]) ++count;
      inside[j] = near;
    }
  }
  // The approach of the person the robot ran into ended in contact: no miss.
  const int hit = t.status == EpisodeStatus::collision ? person_hit_last(t) : -1;
  if (hit >= 0 && static_cast<std::size_t>(hit) < inside.size() && inside[static_cast<std::size_t>(hit)]) --count;
  return count;
}

double partner_max_lag_m(const Trajectory& t, const MeasureConfig& c) {
  double lag = 0.0;
  for (const Frame& f : t.frames)
    lag = std::max(lag, (f.partner.position - f.robot.position).norm() - c.partner_lag_from_m);
  return lag;
}

double wait_time_s(const Trajectory& t, const MeasureConfig& c) {
  // Interval i runs from frame i to frame i + 1: a finished episode's last frame is its end
  // (the terminal state), a running trajectory's last interval has no end yet.
  const std::size_t intervals = t.frames.empty() ? 0 : t.frames.size() - 1;
  const double slow_m = c.waiting_speed_mps * t.decision_period_s;
  double waiting = 0.0;
  for (std::size_t i = 0; i < intervals; ++i)
    if ((t.frames[i + 1].robot.position - t.frames[i].robot.position).norm() < slow_m) waiting += t.decision_period_s;
  return waiting;
}

double ped_extra_time_s(const Scenario& scenario, const Trajectory& t, const std::vector<double>& alone_route_end_s) {
  const double end = t.end_time_s;
  double sum = 0.0;
  int walkers = 0;
  for (std::size_t i = 0; i < scenario.people.size(); ++i) {
    if (!is_route_walker(scenario.people[i])) continue;
    const double with = i < t.route_end_s.size() ? t.route_end_s[i] : kNever;
    const double alone = i < alone_route_end_s.size() ? alone_route_end_s[i] : kNever;
    sum += std::min(with, end) - std::min(alone, end);
    ++walkers;
  }
  return walkers ? sum / walkers : 0.0;
}

}  // namespace sfgm
