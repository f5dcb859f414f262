#include "core/sim/replayed_crowd.hpp"

#include <algorithm>

#include "core/sim/world.hpp"

namespace sfgm {

std::optional<Vec2> replay_position(const ReplayTrack& track, double t_s) {
  const std::vector<double>& times = track.time_s;
  // The episode's clock sums its steps: 80 steps of 0.05 s are 3.9999999999999938 s. Within
  // this of a first or last row counts as at it, so a row on a step's time is played.
  constexpr double kClockSlack_s = 1e-9;
  if (times.empty() || t_s < times.front() - kClockSlack_s || t_s > times.back() + kClockSlack_s) return std::nullopt;
  if (t_s <= times.front()) return track.position.front();
  const auto after = std::upper_bound(times.begin(), times.end(), t_s);
  if (after == times.end()) return track.position.back();  // at (or just past) the last row
  const std::size_t k = static_cast<std::size_t>(after - times.begin());
  const double t0 = times[k - 1], t1 = times[k];
  const double u = (t_s - t0) / (t1 - t0);
  return Vec2(track.position[k - 1] + u * (track.position[k] - track.position[k - 1]));
}

ReplayedCrowd::ReplayedCrowd(const Scenario& scenario) {
  int index = static_cast<int>(scenario.people.size());  // World::replayed_begin
  for (const CrowdTracks& c : scenario.crowd_tracks) {
    if (!c.replay) continue;
    for (const ReplayTrack& track : *c.replay) {
      people_.push_back({c.replay, &track, index++, c.pause_on_collide, false});
      track_ids_.push_back(track.id);
    }
  }
}

void ReplayedCrowd::place(World& world) const {
  for (const Person& p : people_) {
    const std::optional<Vec2> at = replay_position(*p.track, world.time_s());
    world.set_person_present(p.world_index, at.has_value(), at.value_or(Vec2(0.0, 0.0)));
  }
}

void ReplayedCrowd::command(World& world, double dt_s) {
  const double t_next = world.time_s() + dt_s;
  for (const Person& p : people_) {
    if (p.paused) {
      world.move_kinematic(p.world_index, world.person(p.world_index).position, dt_s);
      continue;
    }
    const std::optional<Vec2> to = replay_position(*p.track, t_next);
    const bool present = world.person_present(p.world_index);
    if (!to) {
      if (present) world.set_person_present(p.world_index, false);
      continue;
    }
    if (!present) {
      // He enters where his row before the end of the step puts him (his first row if it
      // falls inside the step), and moves to the end of the step in it.
      const std::optional<Vec2> now = replay_position(*p.track, world.time_s());
      world.set_person_present(p.world_index, true, now.value_or(p.track->position.front()));
    }
    world.move_kinematic(p.world_index, *to, dt_s);
  }
}

void ReplayedCrowd::take_contacts(const World& world) {
  const std::vector<CollisionEvent>& all = world.collisions();
  for (; contacts_seen_ < all.size(); ++contacts_seen_) {
    for (const BodyRef& who : {all[contacts_seen_].a, all[contacts_seen_].b}) {
      if (who.kind != BodyKind::person || who.index < world.replayed_begin()) continue;
      Person& p = people_[static_cast<std::size_t>(who.index - world.replayed_begin())];
      if (p.pause_on_collide) p.paused = true;
    }
  }
}

}  // namespace sfgm
