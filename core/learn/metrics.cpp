#include "core/learn/metrics.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

#include "core/base/text_format.hpp"

namespace sfgm {
namespace {

// Smoothness (Sec. IV-D-2): the unwrapped heading filtered with [-1, 0, 1]; every
// filtered sample above the threshold counts, so one long turn can count several times.
int count_sudden_turns(const std::vector<double>& changes_rad, double threshold_rad) {
  int count = 0;
  for (double change : changes_rad) {
    if (std::abs(change) > threshold_rad) ++count;
  }
  return count;
}

// Mean and sample standard deviation of |change| in degrees (both 0 without samples).
void add_heading_changes(const std::vector<double>& changes_rad, EpisodeMetrics& m) {
  if (changes_rad.empty()) return;
  double sum = 0.0;
  for (double change : changes_rad) sum += std::abs(change);
  const double n = static_cast<double>(changes_rad.size());
  const double mean = sum / n;
  double squares = 0.0;
  for (double change : changes_rad) squares += (std::abs(change) - mean) * (std::abs(change) - mean);
  m.heading_change_mean_deg = mean * 180.0 / kPi;
  m.heading_change_std_deg = changes_rad.size() > 1 ? std::sqrt(squares / (n - 1.0)) * 180.0 / kPi : 0.0;
}

double path_length_m(const std::vector<Frame>& frames) {
  double length = 0.0;
  for (std::size_t i = 1; i < frames.size(); ++i) {
    length += (frames[i].robot.position - frames[i - 1].robot.position).norm();
  }
  return length;
}

// Third finite difference of the robot's position over the decision period:
// j_i = (p[i+3] - 3 p[i+2] + 3 p[i+1] - p[i]) / dt^3, magnitude averaged over i.
double mean_jerk_mps3(const std::vector<Frame>& frames, double dt_s) {
  if (frames.size() < 4 || dt_s <= 0.0) return 0.0;
  const double dt3 = dt_s * dt_s * dt_s;
  double sum = 0.0;
  std::size_t n = 0;
  for (std::size_t i = 0; i + 3 < frames.size(); ++i) {
    const Vec2 third = frames[i + 3].robot.position - 3.0 * frames[i + 2].robot.position +
                       3.0 * frames[i + 1].robot.position - frames[i].robot.position;
    sum += third.norm() / dt3;
    ++n;
  }
  return sum / static_cast<double>(n);
}

// Frame i stands for the decision interval [t_i, t_i + dt) of the decision period dt. The
// last frame of a finished episode is the terminal state recorded after the last decision
// (episode.cpp): a place, not an interval, so it adds no time (but counts as a position).
std::size_t interval_frame_count(const Trajectory& t) {
  if (t.status != EpisodeStatus::running && !t.frames.empty()) return t.frames.size() - 1;
  return t.frames.size();
}

void add_proxemics(const Trajectory& t, const MetricsConfig& c, EpisodeMetrics& m) {
  const std::size_t intervals = interval_frame_count(t);
  double min_distance = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < t.frames.size(); ++i) {
    const Frame& f = t.frames[i];
    const double dt = i < intervals ? t.decision_period_s : 0.0;
    for (const AgentState& person : f.people) {
      const double d = (person.position - f.robot.position).norm();
      if (d < min_distance) min_distance = d;
      if (d < c.intimate_m) m.intimate_time_s += dt;
      if (d < c.personal_m) m.personal_time_s += dt;
    }
  }
  m.min_person_distance_m = min_distance;
}

double partner_distance_m(const Frame& f) { return (f.partner.position - f.robot.position).norm(); }

void add_partner(const Trajectory& t, const MetricsConfig& c, EpisodeMetrics& m) {
  if (t.frames.empty()) return;
  // Mean and comfort share are shares of time: over the interval frames (all frames if the
  // trajectory is nothing but a terminal state).
  const std::size_t intervals = std::max<std::size_t>(1, interval_frame_count(t));
  double sum = 0.0;
  int comfortable = 0;
  for (std::size_t i = 0; i < intervals; ++i) {
    const double d = partner_distance_m(t.frames[i]);
    sum += d;
    if (std::abs(d - c.partner_comfort_m) <= c.partner_comfort_band_m) ++comfortable;
  }
  m.partner_distance_mean_m = sum / static_cast<double>(intervals);
  m.partner_comfort_share = comfortable / static_cast<double>(intervals);
  // Lost events are transitions between states, so the terminal frame takes part.
  bool previously_lost = partner_distance_m(t.frames[0]) > c.partner_lost_m;
  for (std::size_t i = 1; i < t.frames.size(); ++i) {
    const bool lost = partner_distance_m(t.frames[i]) > c.partner_lost_m;
    if (lost && !previously_lost) ++m.partner_lost_events;
    previously_lost = lost;
  }
}

void add_collisions(const Trajectory& t, EpisodeMetrics& m) {
  m.collisions_by_kind = {{"obstacle", 0}, {"person", 0}, {"partner", 0}};
  for (const Frame& f : t.frames) {
    for (const CollisionEvent& e : f.collisions) {
      if (e.a.kind == BodyKind::robot && e.b.kind != BodyKind::robot) {
        ++m.collisions_by_kind[body_kind_label(e.b.kind)];
      } else if (e.b.kind == BodyKind::robot && e.a.kind != BodyKind::robot) {
        ++m.collisions_by_kind[body_kind_label(e.a.kind)];
      } else {
        ++m.non_robot_contacts;
      }
    }
  }
}

void add_measures(const Trajectory& t, const MetricsConfig& c, EpisodeMetrics& m) {
  MeasureConfig mc;
  mc.partner_lag_from_m = c.partner_comfort_m + c.partner_comfort_band_m;
  m.planned_path_m = t.planned_path_m;
  m.spl = spl(m.success, m.path_length_m, t.planned_path_m);
  m.time_ratio = time_ratio(m.time_s, t.planned_path_m, t.partner_top_speed_mps);
  m.min_ttc_s = min_ttc_s(t, mc);
  m.near_misses = near_misses(t, mc);
  m.give_ways = t.give_ways;
  m.partner_max_lag_m = partner_max_lag_m(t, mc);
  m.wait_time_s = wait_time_s(t, mc);
}

}  // namespace

std::vector<double> unwrapped_headings_rad(const Trajectory& t) {
  std::vector<double> headings;
  headings.reserve(t.frames.size());
  for (const Frame& f : t.frames) {
    if (headings.empty()) {
      headings.push_back(f.robot.heading_rad);
    } else {
      const double previous = headings.back();
      headings.push_back(previous + wrap_angle(f.robot.heading_rad - previous));
    }
  }
  return headings;
}

std::vector<double> heading_changes_rad(const Trajectory& t) {
  const std::vector<double> h = unwrapped_headings_rad(t);
  std::vector<double> changes;
  for (std::size_t i = 1; i + 1 < h.size(); ++i) {
    changes.push_back(-1.0 * h[i - 1] + 0.0 * h[i] + 1.0 * h[i + 1]);  // kernel [-1, 0, 1]
  }
  return changes;
}

EpisodeMetrics compute_metrics(const Trajectory& t, const MetricsConfig& c) {
  EpisodeMetrics m;
  m.status = status_name(t.status);
  m.success = t.status == EpisodeStatus::success;
  m.time_s = t.end_time_s;
  m.frames = static_cast<int>(t.frames.size());
  const std::vector<double> changes = heading_changes_rad(t);
  m.smoothness = count_sudden_turns(changes, c.smoothness_threshold_rad);
  add_heading_changes(changes, m);
  m.path_length_m = path_length_m(t.frames);
  add_proxemics(t, c, m);
  add_partner(t, c, m);
  add_collisions(t, m);
  m.mean_jerk_mps3 = mean_jerk_mps3(t.frames, t.decision_period_s);
  add_measures(t, c, m);
  return m;
}

void add_ped_extra_time(const Scenario& scenario, const Trajectory& t, const std::vector<double>& alone_route_end_s,
                        EpisodeMetrics& m) {
  m.ped_extra_time_s = ped_extra_time_s(scenario, t, alone_route_end_s);
}

nlohmann::json metrics_to_json(const EpisodeMetrics& m) {
  nlohmann::json j;
  for_each_metric_field([&](const auto& field) {
    if (field.in_json) j[field.name] = m.*field.member;
  });
  j["min_person_distance_m"] = std::isfinite(m.min_person_distance_m) ? m.min_person_distance_m : -1.0;  // no people
  return j;
}

std::string metrics_table(const EpisodeMetrics& m) {
  std::vector<std::pair<std::string, std::string>> rows = {
      {"status", m.status},
      {"success", m.success ? "yes" : "no"},
      {m.success ? "time to goal [s]" : "episode length [s]", fixed_decimals(m.time_s, 2)},
      {"smoothness [turns > 30 deg]", std::to_string(m.smoothness)},
      {"path length [m]", fixed_decimals(m.path_length_m, 2)},
      {"min person distance [m]", std::isfinite(m.min_person_distance_m) ? fixed_decimals(m.min_person_distance_m, 3)
                                                                         : std::string("- (no people)")},
      {"intimate space time [s]", fixed_decimals(m.intimate_time_s, 2)},
      {"personal space time [s]", fixed_decimals(m.personal_time_s, 2)},
      {"partner distance mean [m]", fixed_decimals(m.partner_distance_mean_m, 3)},
      {"partner within 2.2+-0.5 m [%]", fixed_decimals(100.0 * m.partner_comfort_share, 1)},
      {"partner lost events", std::to_string(m.partner_lost_events)},
  };
  for (const auto& [kind, count] : m.collisions_by_kind) {
    rows.emplace_back("collisions with " + kind, std::to_string(count));
  }
  rows.emplace_back("mean jerk [m/s^3]", fixed_decimals(m.mean_jerk_mps3, 3));
  rows.emplace_back("spl", fixed_decimals(m.spl, 3));
  rows.emplace_back("time ratio", fixed_decimals(m.time_ratio, 3));
  rows.emplace_back("min time to collision [s]", fixed_decimals(m.min_ttc_s, 2));
  rows.emplace_back("near misses", std::to_string(m.near_misses));
  rows.emplace_back("people's extra time [s]", fixed_decimals(m.ped_extra_time_s, 2));
  rows.emplace_back("people gave way", std::to_string(m.give_ways));
  rows.emplace_back("partner max lag [m]", fixed_decimals(m.partner_max_lag_m, 2));
  rows.emplace_back("robot waiting [s]", fixed_decimals(m.wait_time_s, 2));
  rows.emplace_back("frames", std::to_string(m.frames));
  std::size_t width = 0;
  for (const auto& row : rows) width = std::max(width, row.first.size());
  std::ostringstream out;
  for (const auto& [label, value] : rows) {
    out << label << std::string(width - label.size() + 2, ' ') << value << '\n';
  }
  return out.str();
}

}  // namespace sfgm
