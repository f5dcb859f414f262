#pragma once
// Episode metrics: the paper's (smoothness, success, time to goal) and the social
// navigation metrics users expect. Computed from a Trajectory alone.
// Definitions, edge cases and units: docs/RECORDING.md, "Metrics".
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <tuple>
#include <vector>

#include "core/base/field_count.hpp"
#include "core/learn/measures.hpp"
#include "core/model/constants.hpp"
#include "core/sim/trajectory.hpp"

namespace sfgm {

struct MetricsConfig {
  double smoothness_threshold_rad = 30.0 * kPi / 180.0;
  double intimate_m = 0.45;
  double personal_m = 1.2;
  double partner_comfort_m = kPartnerComfort_m;
  double partner_comfort_band_m = kComfortBandHalfWidth_m;
  double partner_lost_m = kPartnerLost_m;
};

struct EpisodeMetrics;

// One field of EpisodeMetrics: its name (the JSON key) and where it is. Every writer and
// reader of the metrics (metrics_to_json, the trial codec of app/python, summarise) walks
// EpisodeMetrics::members(), so a new field reaches each of them or stops the build there.
template <class T>
struct MetricField {
  const char* name;
  T EpisodeMetrics::*member;
  bool in_json = true;  // false: the secondary heading measures, written by --heading-smoothness only
};

struct EpisodeMetrics {
  bool success = false;
  std::string status;
  double time_s = 0.0;  // time to goal when successful, else episode length
  int smoothness = 0;   // |[-1,0,1] * heading| > 30 deg count
  // The paper's "mean and standard deviation of the robot altered-headings" read per trial:
  // mean and sample std of |[-1,0,1] * heading| over the filtered samples, in degrees (0 with
  // fewer than 3 frames). A secondary smoothness measure (`sfgm evaluate --heading-smoothness`).
  double heading_change_mean_deg = 0.0;
  double heading_change_std_deg = 0.0;
  double path_length_m = 0.0;
  double min_person_distance_m = 0.0;  // centre to centre; +inf shown as -1 when no people
  double intimate_time_s = 0.0;        // summed over people
  double personal_time_s = 0.0;
  double partner_distance_mean_m = 0.0;
  double partner_comfort_share = 0.0;  // share of time within mu_rho +- the half band (2.2 +- 0.5 m)
  int partner_lost_events = 0;
  std::map<std::string, int> collisions_by_kind;  // "obstacle", "person", "partner"
  double mean_jerk_mps3 = 0.0;
  int frames = 0;              // frames the metrics were computed over
  int non_robot_contacts = 0;  // recorded contacts without the robot (not in collisions_by_kind)
  // The benchmark's measures (core/learn/measures.hpp; docs/RECORDING.md, "Metrics").
  double planned_path_m = 0.0;     // the global path start -> goal the spl and time_ratio use
  double spl = 0.0;                // success x planned / max(path, planned)
  double time_ratio = 0.0;         // time_s / (planned / the partner's top speed)
  double min_ttc_s = 10.0;         // least time to collision with a person, capped at 10 s
  int near_misses = 0;             // entries into 0.2 m of a person without contact
  double ped_extra_time_s = 0.0;   // the route walkers' mean delay against the run without robot and partner
  int give_ways = 0;               // the people's give-way and step-aside rules fired for the robot or partner
  double partner_max_lag_m = 0.0;  // largest distance beyond the comfort band's far edge (2.7 m)
  double wait_time_s = 0.0;        // time the robot moved slower than 0.05 m/s

  // Every field, in declaration order.
  static auto members() {
    using M = EpisodeMetrics;
    return std::make_tuple(
        MetricField<bool>{"success", &M::success}, MetricField<std::string>{"status", &M::status},
        MetricField<double>{"time_s", &M::time_s}, MetricField<int>{"smoothness", &M::smoothness},
        MetricField<double>{"heading_change_mean_deg", &M::heading_change_mean_deg, false},
        MetricField<double>{"heading_change_std_deg", &M::heading_change_std_deg, false},
        MetricField<double>{"path_length_m", &M::path_length_m},
        MetricField<double>{"min_person_distance_m", &M::min_person_distance_m},
        MetricField<double>{"intimate_time_s", &M::intimate_time_s},
        MetricField<double>{"personal_time_s", &M::personal_time_s},
        MetricField<double>{"partner_distance_mean_m", &M::partner_distance_mean_m},
        MetricField<double>{"partner_comfort_share", &M::partner_comfort_share},
        MetricField<int>{"partner_lost_events", &M::partner_lost_events},
        MetricField<std::map<std::string, int>>{"collisions_by_kind", &M::collisions_by_kind},
        MetricField<double>{"mean_jerk_mps3", &M::mean_jerk_mps3}, MetricField<int>{"frames", &M::frames},
        MetricField<int>{"non_robot_contacts", &M::non_robot_contacts},
        MetricField<double>{"planned_path_m", &M::planned_path_m}, MetricField<double>{"spl", &M::spl},
        MetricField<double>{"time_ratio", &M::time_ratio}, MetricField<double>{"min_ttc_s", &M::min_ttc_s},
        MetricField<int>{"near_misses", &M::near_misses}, MetricField<double>{"ped_extra_time_s", &M::ped_extra_time_s},
        MetricField<int>{"give_ways", &M::give_ways}, MetricField<double>{"partner_max_lag_m", &M::partner_max_lag_m},
        MetricField<double>{"wait_time_s", &M::wait_time_s});
  }
};
static_assert(members_cover_fields<EpisodeMetrics>(), "a field of EpisodeMetrics is missing from members()");

// Calls f(field) for every MetricField of EpisodeMetrics::members(), in order.
template <class F>
void for_each_metric_field(F&& f) {
  std::apply([&](const auto&... field) { (f(field), ...); }, EpisodeMetrics::members());
}

// Every field but ped_extra_time_s, which needs the rerun without the robot and the partner
// (add_ped_extra_time below; sfgm evaluate and sfgm run add it).
EpisodeMetrics compute_metrics(const Trajectory& t, const MetricsConfig& c = {});
// Sets m.ped_extra_time_s from the route walkers' times alone (route_end_times_alone).
void add_ped_extra_time(const Scenario& scenario, const Trajectory& t, const std::vector<double>& alone_route_end_s,
                        EpisodeMetrics& m);

// The robot's heading per frame, unwrapped (no +-2 pi jumps between consecutive frames).
std::vector<double> unwrapped_headings_rad(const Trajectory& t);
// The heading filtered with the kernel [-1, 0, 1]: element i is h[i+2] - h[i] of the
// unwrapped heading (centred on frame i+1); empty with fewer than 3 frames.
std::vector<double> heading_changes_rad(const Trajectory& t);

// One JSON object, keys as the EpisodeMetrics fields; min_person_distance_m is -1 when
// the trajectory has no people. `sfgm run --json` prints this.
nlohmann::json metrics_to_json(const EpisodeMetrics& m);
// A human-readable two-column table, one metric a line, units in the labels.
std::string metrics_table(const EpisodeMetrics& m);

}  // namespace sfgm
