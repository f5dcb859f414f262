#pragma once
// The scenario as plain data: what the JSON file holds, what the editor changes and what
// World is built from. No behaviour lives here; see scenario_io.hpp for the file format.
#include <cstdint>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "core/base/crowd_tracks.hpp"
#include "core/base/vec2.hpp"

namespace sfgm {

struct Bounds {
  Vec2 min{0.0, 0.0};
  Vec2 max{10.0, 10.0};
};

// A wall is a segment (two points) or an open polyline; a closed one is a loop.
struct WallObstacle {
  std::vector<Vec2> points;
  bool closed = false;
};

struct BoxObstacle {
  Vec2 center{0.0, 0.0};
  Vec2 half_extents_m{0.5, 0.5};
  double angle_rad = 0.0;
};

// A simple polygon (convex or not), vertices counter-clockwise or clockwise.
struct PolygonObstacle {
  std::vector<Vec2> vertices;
};

struct CircleObstacle {
  Vec2 center{0.0, 0.0};
  double radius_m = 0.5;
};

using Obstacle = std::variant<WallObstacle, BoxObstacle, PolygonObstacle, CircleObstacle>;

enum class PersonKind { static_person, route, free };

struct PersonSpec {
  std::string name;
  PersonKind kind = PersonKind::static_person;
  Vec2 start{0.0, 0.0};
  std::vector<Vec2> waypoints;  // route: visited in order after start
  double speed_mps = 1.0;       // preferred walking speed (route and free)
  bool loop = false;            // route: start again from the first waypoint
  double radius_m = 0.25;
  // Format version 2 (docs/SCENARIO.md); the defaults are what version 1 files mean.
  double start_delay_s = 0.0;      // stands at the start until then
  bool leave_at_end = false;       // route: leaves the scene at the last waypoint (not with loop)
  std::optional<Bounds> region{};  // free: draws its goals inside this box, not the whole bounds
  // Version 3: false = impassive, he ignores the robot and the partner entirely (no
  // repulsion, anticipation, headway or face-off with them); false = the give-way and
  // back-off rules are off for him (docs/MODEL.md, "People give way").
  bool reacts_to_robot = true;
  bool gives_way = true;
};

// Version 3: how the partner walks beyond the paper's U[0, max] speeds (docs/SCENARIO.md,
// "partner behaviour"). The defaults are the paper's partner; every draw is from the
// episode's engine.
struct PartnerBehaviourSpec {
  double min_speed_mps = 0.0;  // speeds are drawn in [min, max_speed_mps]
  // Stop-and-look pauses: after U[every_min, every_max] s of walking he stops for
  // U[duration_min, duration_max] s and looks aside. every_max == 0: no pauses.
  double pause_every_min_s = 0.0;
  double pause_every_max_s = 0.0;
  double pause_duration_min_s = 0.0;
  double pause_duration_max_s = 0.0;
  // false: the people do not give way to him in face-offs (the guided pair's right of way).
  bool right_of_way = true;
  bool pauses() const { return pause_every_max_s > 0.0; }
};

struct PartnerSpec {
  Vec2 start{0.0, 0.0};
  double radius_m = 0.25;
  double max_speed_mps = 0.75;  // speeds are drawn uniformly in [0, max]
  // Version 2: the partner has arrived when within this of the robot with a clear line of
  // sight (success needs the robot at the goal and the partner arrived).
  double arrival_m = 3.0;
  PartnerBehaviourSpec behaviour{};  // version 3
};

struct GoalSpec {
  Vec2 position{0.0, 0.0};
  double radius_m = 0.5;
};

enum class LrfPreset { urg_04lx, utm_30lx };

struct LrfSpec {
  LrfPreset preset = LrfPreset::urg_04lx;
  double noise_stddev_m = 0.0;  // Gaussian range noise, drawn from the episode's engine
};

struct Scenario {
  std::string name;
  std::string description;
  Bounds bounds;
  std::vector<Obstacle> obstacles;
  Pose robot_start;
  GoalSpec goal;
  PartnerSpec partner;
  std::vector<PersonSpec> people;
  LrfSpec lrf;
  double time_limit_s = 60.0;
  std::uint64_t seed = 1;
  // Version 3: the difficulty tier of a generated scenario ("medium", "hard", "stress";
  // empty = none, as in every version 1 and 2 file). Only reports read it.
  std::string tier;
  // Version 3: recorded people replayed without reacting (docs/SCENARIO.md, "Recorded crowds").
  std::vector<CrowdTracks> crowd_tracks;
};

}  // namespace sfgm
