#pragma once
// What a scenario file may hold at most (docs/SCENARIO.md, "Limits"). The caps keep every
// consumer's work bounded: the planner's grid, the world's bodies, the checks' pairs.
#include <cstddef>

namespace sfgm {

constexpr std::size_t kMaxScenarioFileBytes = 8u << 20;  // 8 MiB; the shipped files are < 10 KiB
constexpr double kMaxBoundsSide_m = 1000.0;              // each side of the bounds
constexpr std::size_t kMaxObstacles = 2000;
constexpr std::size_t kMaxShapePoints = 1000;  // points of a wall, vertices of a polygon
constexpr std::size_t kMaxPeople = 1000;
constexpr std::size_t kMaxWaypoints = 1000;       // per person
constexpr std::size_t kMaxNameBytes = 200;        // scenario and person names
constexpr std::size_t kMaxCrowdTrackFiles = 16;   // crowd_tracks entries (format version 3)
constexpr std::size_t kMaxReplayedPeople = 2000;  // people replayed from them in all

// Value ranges of single fields.
constexpr double kMinEdge_m = 0.005;  // Box2D's linear slop: shorter edges cannot be built
constexpr double kMaxPersonRadius_m = 1.0;
constexpr double kMaxPersonSpeed_mps = 3.0;
constexpr double kMaxPartnerSpeed_mps = 2.0;
constexpr double kMaxGoalRadius_m = 5.0;
constexpr double kMaxNoise_m = 0.5;
constexpr double kMaxTimeLimit_s = 3600.0;
constexpr double kMaxArrival_m = 20.0;  // the partner's arrival distance (format version 2)

}  // namespace sfgm
