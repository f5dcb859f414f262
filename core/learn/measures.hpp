#pragma once
// The benchmark's measures beside the paper's (docs/RECORDING.md, "Metrics"): path efficiency
// (spl), time against the partner's pace, time to collision, near misses, the partner's lag,
// the robot's waiting, and the people's side (their delay, their giving way). Each one a pure
// function of a Trajectory, so every one is tested on hand-made frames.
#include <vector>

#include "core/base/scenario.hpp"
#include "core/sim/trajectory.hpp"

namespace sfgm {

struct MeasureConfig {
  double ttc_cap_s = 10.0;          // min_ttc_s is capped here: "no collision course within 10 s"
  double near_miss_m = 0.2;         // edge-to-edge gap robot box - person disc
  double partner_lag_from_m = 2.7;  // the comfort band's far edge, mu_rho + 0.5 m (as r_lag)
  double waiting_speed_mps = 0.05;  // slower than this over a decision interval: waiting
};

// success x planned / max(path, planned); 0 when failed or when both lengths are 0.
double spl(bool success, double path_m, double planned_m);
// time / (planned / top speed): 1 is the partner's own pace on the planned path; 0 when the
// planned path or the speed is 0.
double time_ratio(double time_s, double planned_m, double partner_top_speed_mps);
// Time until two discs (relative position p = other - self, relative velocity v = v_other -
// v_self, radii summed to r_m) touch at constant velocities: 0 if they overlap, +infinity if
// they never do.
double time_to_collision_s(const Vec2& p, const Vec2& v, double r_m);
// The least time to collision between the robot's disc (AgentState::radius_m, the disc round
// its footprint) and any person's, over every frame; at most the cap (also without people).
double min_ttc_s(const Trajectory& t, const MeasureConfig& c = {});
// Entries of any person into the near-miss band round the robot's box, one per person and
// approach (frames inside the band do not add); an approach that ends in contact with that
// person is a collision, not a near miss.
int near_misses(const Trajectory& t, const MeasureConfig& c = {});
// Largest distance robot - partner beyond the comfort band's far edge over the frames (0 if never).
double partner_max_lag_m(const Trajectory& t, const MeasureConfig& c = {});
// Time of the decision intervals over which the robot moved slower than the waiting speed,
// for whatever reason (its partner behind, at the goal, people in the way).
double wait_time_s(const Trajectory& t, const MeasureConfig& c = {});
// The route walkers' (is_route_walker) mean of min(T, E) - min(A, E): T when each first
// reached his last waypoint in `t`, A in the rerun without the robot and the partner
// (`alone_route_end_s`, route_end_times_alone), E the episode's end. 0 without route walkers.
double ped_extra_time_s(const Scenario& scenario, const Trajectory& t, const std::vector<double>& alone_route_end_s);

}  // namespace sfgm
