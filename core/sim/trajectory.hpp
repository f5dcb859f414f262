#pragma once
// One recorded frame per decision, and the episode's trajectory. These are what the
// studio replays, the metrics read and `sfgm run --record` writes (trajectory_io.hpp).
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/model/forces.hpp"
#include "core/model/lrf.hpp"
#include "core/model/parameters.hpp"
#include "core/model/reward.hpp"
#include "core/model/state_extras.hpp"
#include "core/sim/agents.hpp"
#include "core/sim/partner.hpp"

namespace sfgm {

enum class EpisodeStatus { running, success, collision, partner_lost, timeout };
const char* status_name(EpisodeStatus s);
const char* body_kind_label(BodyKind k);  // "robot", "partner", "person", "obstacle"

struct Frame {
  int index = 0;
  double time_s = 0.0;
  AgentState robot;
  double robot_forward_mps = 0.0;
  double robot_turn_rps = 0.0;
  AgentState partner;
  PartnerFeatures partner_features;
  std::vector<AgentState> people;
  // The file's id of each replayed person (scenario format 3): they are the last
  // track_ids.size() of `people`. Empty without recorded crowds; not part of trajectory_hash.
  std::vector<std::int64_t> track_ids;
  ForceBreakdown forces;  // evaluated at this frame's state, applied until the next
  Vec2 desired_velocity{0, 0};
  Vec2 local_goal{0, 0};  // where e0 aimed: the look-ahead point on the global path
  SfgmParameters parameters;
  ParameterLevels levels{};
  std::uint32_t state_index = 0;
  // The situation ahead on the path (Observation::ahead), which a policy trained with
  // --state-extras adds to the index. Derived for display: not part of trajectory_hash and
  // not written to recordings (a replayed file has the default).
  SituationAhead ahead;
  RewardTerms reward;  // for the transition from this frame to the next
  LrfScan scan;
  std::vector<CollisionEvent> collisions;  // contacts that began since the previous frame
  // Each person's social-force terms at this frame's state, in `people` order; empty unless
  // the episode was asked for them (EpisodeConfig::record_people_forces). Not part of
  // trajectory_hash: it is derived from the state for display.
  std::vector<PersonForces> people_forces;
  // The hand (the studio's drag to perturb) the step from this frame ran with; none in an
  // ordinary episode. Recorded so a replay shows the drag and a branch re-simulates it.
  std::optional<Hand> hand;
};

struct Trajectory {
  std::string scenario_name;
  std::uint64_t seed = 0;
  double decision_period_s = 0.1;
  HeadModel head_model = HeadModel::look_at_robot;
  std::vector<Frame> frames;
  EpisodeStatus status = EpisodeStatus::running;
  double end_time_s = 0.0;
  // Reported apart from the status: the robot reached the goal (at some decision), and the
  // partner had arrived (within the scenario's arrival_m, clear line of sight) when it ended.
  bool robot_arrived = false;
  bool partner_arrived = false;
  // What the measures read beside the frames (docs/RECORDING.md, "Metrics"); set by the
  // episode, not part of trajectory_hash and not written to recordings.
  double planned_path_m = 0.0;         // the shortest planned path to the goal's disc (Episode)
  double partner_top_speed_mps = 0.0;  // the scenario's partner.max_speed_mps
  int give_ways = 0;                   // Crowd::give_ways_to_guide when it ended
  std::vector<double> route_end_s;     // Crowd::route_end_time_s per person when it ended
};

// FNV-1a's step over 64-bit words of every number of every frame (two LRF ranges a word), bit
// for bit: the determinism check (core/sim/trajectory.cpp says why words, not bytes).
std::uint64_t trajectory_hash(const Trajectory& t);

}  // namespace sfgm
