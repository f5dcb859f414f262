#pragma once
// What a scenario file may hold at most (docs/SCENARIO.md, "Limits"). The caps keep every
// consumer's work bounded: the planner's grid, the world's bodies, the checks' pairs.
#include <cstddef>
#include <cstdint>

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
// Exact distance and containment tests the geometric checks may make (after their spatial
// index has picked the obstacle edges near each start, waypoint and route leg): a bound on
// validation time (docs/SCENARIO.md, "Limits") that only routes running along dense
// obstacles for hundreds of kilometres in total reach.
constexpr std::uint64_t kMaxCheckWork = 200'000'000;
// Steps the global path planner may take to rasterise the obstacles on its grid (an edge sample
// every 0.3 cells, and a row crossed by a solid obstacle's edge; core/sim/planner_grid.hpp):
// a bound on planning time that only hundreds of kilometres of edges reach (the shipped
// scenarios need under 10,000).
constexpr std::uint64_t kMaxPlannerWork = 500'000'000;

// Every coordinate (the bounds, and so all that must lie inside them): Box2D computes in
// float, whose spacing is at most 2^-12 m (0.24 mm) below 4,096 m and 0.49 mm at it, a tenth
// of Box2D's linear slop and a fifth of the 2.5 mm the robot moves in one 50 ms sub-step at
// 0.05 m/s. At 1e7 m the spacing is 1 m and the robot cannot move at all.
constexpr double kMaxCoordinate_m = 4096.0;
// Angles (box angle, robot heading): within ten turns either way, so their float is finite
// and its sine and cosine are those of an angle.
constexpr double kMaxAngle_deg = 3600.0;
// The smallest radius of a person or the partner (their Box2D mass is 70 kg over the disc).
constexpr double kMinPersonRadius_m = 0.05;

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
