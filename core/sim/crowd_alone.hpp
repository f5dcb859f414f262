#pragma once
// The people of a scenario on their own: the same seed's crowd with the robot and the partner
// taken out of the world (World::remove_robot_and_partner), stepped as Episode::advance steps
// it. The reference of the ped_extra_time_s measure (docs/RECORDING.md, "Metrics").
#include <cstdint>
#include <functional>
#include <vector>

#include "core/base/scenario.hpp"

namespace sfgm {

// Each person's (scenario.people's; the replayed people of crowd_tracks walk as recorded and
// have no entry) Crowd::route_end_time_s in that run (+infinity when not reached), the crowd
// deciding every `decision_period_s` and stepped at `physics_step_s` as in an episode, until
// `until_s` or until every route walker has reached his route's end. `progress`, when given,
// is called with the simulated time after each decision.
std::vector<double> route_end_times_alone(const Scenario& scenario, std::uint64_t seed, double until_s,
                                          double decision_period_s = 0.1, double physics_step_s = 0.05,
                                          const std::function<void(double time_s)>& progress = {});

// Who takes part in ped_extra_time_s: route people with waypoints and a walking speed.
bool is_route_walker(const PersonSpec& person);

}  // namespace sfgm
