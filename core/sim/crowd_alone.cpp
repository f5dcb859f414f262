#include "core/sim/crowd_alone.hpp"

#include <cmath>

#include "core/base/mt19937_64.hpp"
#include "core/sim/episode.hpp"
#include "core/sim/pedestrians.hpp"
#include "core/sim/replayed_crowd.hpp"
#include "core/sim/world.hpp"

namespace sfgm {

bool is_route_walker(const PersonSpec& person) {
  return person.kind == PersonKind::route && !person.waypoints.empty() && person.speed_mps > 0.0;
}

std::vector<double> route_end_times_alone(const Scenario& scenario, std::uint64_t seed, double until_s,
                                          double decision_period_s, double physics_step_s,
                                          const std::function<void(double time_s)>& progress) {
  World world(scenario);
  world.remove_robot_and_partner();
  Crowd crowd(scenario);
  // The recorded people walk as recorded here too (they come after the crowd in the world).
  ReplayedCrowd replayed(scenario);
  replayed.place(world);
  // The trial's seed: in the episode the partner and the LRF noise draw from this engine too,
  // so free walkers draw other goals here; route walkers draw nothing (docs/RECORDING.md).
  Mt19937_64 rng(seed);
  const int count = world.replayed_begin();  // the crowd's own people, scenario.people
  auto all_arrived = [&] {
    for (int i = 0; i < count; ++i)
      if (is_route_walker(scenario.people[static_cast<std::size_t>(i)]) && std::isinf(crowd.route_end_time_s(i)))
        return false;
    return true;
  };
  // The episode's sub-steps (Episode::advance).
  const int substeps = physics_substeps(decision_period_s, physics_step_s);
  const double dt = decision_period_s / substeps;
  while (world.time_s() < until_s - 1e-9 && !all_arrived()) {
    crowd.begin_decision(world, decision_period_s, rng);
    for (int s = 0; s < substeps; ++s) {
      const std::vector<Vec2>& velocities = crowd.substep(world, dt);
      for (int i = 0; i < count; ++i) {
        if (crowd.has_left(i))
          world.remove_person(i);
        else
          world.command_person(i, velocities[static_cast<std::size_t>(i)]);
      }
      replayed.command(world, dt);
      world.step(dt);
      replayed.take_contacts(world);
    }
    if (progress) progress(world.time_s());
  }
  std::vector<double> out(static_cast<std::size_t>(count));
  for (int i = 0; i < count; ++i) out[static_cast<std::size_t>(i)] = crowd.route_end_time_s(i);
  return out;
}

}  // namespace sfgm
