#pragma once
// The people of a scenario's recorded tracks (format version 3, crowd_tracks): replayed as
// recorded, reacting to nobody. Each is a kinematic body of the world (World::replayed_begin)
// that exists from his first row in the window to his last, at the file's positions linearly
// interpolated to the physics step; his velocity, and so his heading, is the finite
// difference over the step. The LRF sees them, they collide, and the robot's state and forces
// take them in like any person; no social force is computed for them (docs/MODEL.md,
// "Recorded crowds").
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "core/base/scenario.hpp"

namespace sfgm {

class World;

// The track's position at episode time t, linearly interpolated between its rows; nothing
// before its first row or after its last (beyond a nanosecond of clock rounding).
std::optional<Vec2> replay_position(const ReplayTrack& track, double t_s);

class ReplayedCrowd {
 public:
  explicit ReplayedCrowd(const Scenario& scenario);

  bool empty() const { return people_.empty(); }
  // The file's id of each replayed person, in the world's order.
  const std::vector<std::int64_t>& track_ids() const { return track_ids_; }
  // Puts those present at the world's time into the scene.
  void place(World& world) const;
  // Before a physics step of dt_s: each one's move to his position at the end of the step
  // (entering or leaving the scene as his rows begin and end).
  void command(World& world, double dt_s);
  // After the step: with pause_on_collide, who was in a contact stops where he is for good.
  void take_contacts(const World& world);

 private:
  struct Person {
    std::shared_ptr<const std::vector<ReplayTrack>> tracks;  // keeps the track alive
    const ReplayTrack* track = nullptr;
    int world_index = 0;
    bool pause_on_collide = false;
    bool paused = false;
  };
  std::vector<Person> people_;
  std::vector<std::int64_t> track_ids_;
  std::size_t contacts_seen_ = 0;
};

}  // namespace sfgm
