#pragma once
// One episode's step loop: sense -> state -> (parameters from outside) -> forces -> PID ->
// physics sub-steps -> record. The caller chooses the parameters each decision, so the
// same loop serves fixed-parameter runs, Q-learning and the studio.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>
#include <optional>
#include <random>

#include "core/base/mt19937_64.hpp"
#include "core/model/decision.hpp"
#include "core/model/forces.hpp"
#include "core/model/scan_hits.hpp"
#include "core/model/state.hpp"
#include "core/model/state_extras.hpp"
#include "core/sim/lrf_scan.hpp"
#include "core/sim/narrow_passages.hpp"
#include "core/sim/partner.hpp"
#include "core/sim/path_planner.hpp"
#include "core/sim/pedestrians.hpp"
#include "core/sim/plan_cache.hpp"
#include "core/sim/replayed_crowd.hpp"
#include "core/sim/robot.hpp"
#include "core/sim/sight_lines.hpp"
#include "core/sim/stage_profile.hpp"
#include "core/sim/trajectory.hpp"
#include "core/sim/world.hpp"

namespace sfgm {

// The physics sub-steps of a decision: the period's nearest whole number of physics steps, at
// least one (each then period / count long).
inline int physics_substeps(double decision_period_s, double physics_step_s) {
  return std::max(1, static_cast<int>(std::lround(decision_period_s / physics_step_s)));
}

struct EpisodeConfig {
  double decision_period_s = 0.1;          // 10 Hz decisions, as the URG-04LX scans
  double physics_step_s = 0.05;            // 2 Box2D sub-steps per decision (docs/MODEL.md)
  double partner_lost_m = kPartnerLost_m;  // beyond this the partner counts as lost
  // The guide waits for a partner left behind: full speed up to partner_slow_m, none from
  // partner_stop_m (below the loss limit, so a standing partner is never walked away from).
  double partner_slow_m = 3.0;
  double partner_stop_m = 4.0;
  // The guide does not walk on out of its partner's sight: with the partner farther than
  // this along the robot's trail (the way he walks) and a wall or obstacle between them, it
  // waits until he comes round into view
  // (docs/MODEL.md, "waiting where the partner would go out of sight"); 0 turns the rule off.
  double partner_sight_wait_m = 2.0;
  // Who backs out of a passage too narrow for the robot and a person to pass: the robot waits
  // before one while somebody comes the other way through it (docs/MODEL.md, "Giving way
  // before a narrow passage"). Passages narrower than this are narrow; 0 turns the rule off.
  double pass_width_m = kNarrowPassage_m;  // the passage-width feature's first bin (state_extras.hpp)
  bool end_on_partner_lost = true;
  // Without frames recorded, the people's headings (in World and the frame step() returns) are
  // not refreshed: nothing but recordings and drawing reads them.
  bool record_frames = true;
  bool record_scans = true;
  // Each frame also carries every person's social-force terms (Frame::people_forces), for
  // the studio's people-forces layer; off for the CLI and training (no cost there).
  bool record_people_forces = false;
  RobotConstants robot;
  PlannerConfig planner;
  double path_lookahead_m = 1.2;
  // Bumpless gain scheduling: the parameters in force follow the chosen ones with this time
  // constant (first-order, exact over a decision), so a state change that moves a gain from
  // level 3 to 22 does not kick the heading. Constant parameters are applied unchanged;
  // 0 applies every choice at once (docs/MODEL.md, "parameter blending").
  double parameter_blend_time_s = 1.0;
  // The motion guard (core/sim/motion_safety.hpp): a command that would sweep the footprint onto
  // an obstacle point the LRF sees is scaled down. The margin is kept clear around the box.
  bool guard_motion = true;
  double guard_margin_m = 0.03;
  // The analytic scan, or the plain Box2D ray cast per beam it is checked against (same
  // readings; the reference is several times slower).
  LrfMethod lrf_method = LrfMethod::analytic;
  // Plans shared between the episodes of a run (null: every episode plans its own path; the
  // same path either way).
  std::shared_ptr<PlanCache> plan_cache;
};

// What the robot senses at the start of a decision.
struct Observation {
  LrfScan scan;
  ForceInputs force_inputs;
  PartnerFeatures partner;
  StateFeatures features;
  StateCode state;
  // Whether the partner is out of the robot's sight behind an obstacle outline, farther than
  // EpisodeConfig::partner_sight_wait_m along the trail, with the robot clear of any narrow
  // passage (what makes the guide wait for him).
  bool partner_hidden = false;
  // Whether the robot stands before a narrow passage somebody comes through the other way,
  // and where it waits meanwhile (NarrowPassages::waiting_point; e0 aims there).
  bool giving_way = false;
  Vec2 waiting_point{0.0, 0.0};
  // The passage width and the turn ahead on the global path, binned (state_extras.hpp): a
  // policy trained with --state-extras reads them; nothing else does.
  SituationAhead ahead;
};

class Episode {
 public:
  Episode(const Scenario& scenario, std::uint64_t seed, EpisodeConfig config = {});

  const Observation& observation() const { return observation_; }
  // Runs one decision: its parameters are blended into the ones in force (see
  // EpisodeConfig::parameter_blend_time_s); returns the frame recorded for it.
  const Frame& step(const Decision& decision);
  // The frame step(decision) would record for the present state, without stepping: what the
  // robot senses now and the forces it would apply.
  Frame preview(const Decision& decision) const;

  EpisodeStatus status() const { return status_; }
  bool done() const { return status_ != EpisodeStatus::running; }
  const World& world() const { return *world_; }
  const Crowd& crowd() const { return crowd_; }
  const ReplayedCrowd& replayed() const { return replayed_; }
  const Partner& partner() const { return *partner_; }
  const Trajectory& trajectory() const { return trajectory_; }
  const Frame& last_frame() const { return last_frame_; }
  const EpisodeConfig& config() const { return config_; }
  int decisions() const { return decisions_; }
  const Scenario& scenario() const { return scenario_; }
  // The parameters in force: those the last decision applied.
  const SfgmParameters& applied_parameters() const { return applied_; }
  // What the next step would apply for `chosen` (the blending), without stepping.
  SfgmParameters blended(const SfgmParameters& chosen) const;
  // The global path e0 follows (empty when the goal is unreachable: e0 then aims straight).
  const Path& planned_path() const { return follower_.path(); }
  // The hand applies to the following steps until cleared (std::nullopt).
  void set_hand(const std::optional<Hand>& hand) { hand_ = hand; }
  const std::optional<Hand>& hand() const { return hand_; }
  // Adds each stage's time of the following steps to `profile` (null: no clock is read).
  void set_profile(StageProfile* profile) { profile_ = profile; }

 private:
  void sense();
  void sense_guide_rules(Observation& o);
  void check_end();
  // Moves the parameters in force towards `chosen` by one decision's blending.
  const SfgmParameters& blend_towards(const SfgmParameters& chosen);
  // Physics sub-steps with the people, the partner and the robot driven by `command`.
  void advance(const RobotCommand& command);
  // Contacts since the last decision go into the frame.
  void take_new_collisions(Frame& frame);
  // The decision's reward (core/model/reward.hpp), read after sensing the new state.
  RewardTerms reward_of(const Observation& before, const ForceBreakdown& forces, const RobotCommand& command) const;
  // Appends the decision's frame, last_frame_ (and, at the end, a terminal frame), to the trajectory.
  void record(const SfgmParameters& parameters, const ParameterLevels& levels);
  // The world as it is now, with the observation it was sensed as and what was decided on it,
  // into `frame`: every field set, in the buffers it already has.
  void snapshot_into(Frame& frame, const Observation& o, const ForceBreakdown& forces, const Vec2& v_desired,
                     const SfgmParameters& parameters, const ParameterLevels& levels) const;
  // A snapshot with the forces the parameters give in observation `o`.
  Frame snapshot_with(const Observation& o, const SfgmParameters& parameters, const ParameterLevels& levels) const;
  Scenario scenario_;
  EpisodeConfig config_;
  Mt19937_64 rng_;
  std::unique_ptr<World> world_;
  Crowd crowd_;
  ReplayedCrowd replayed_;  // the recorded people (format 3), after the crowd in the world
  std::unique_ptr<Partner> partner_;
  LrfModel lrf_;
  LrfScanner scanner_;
  // The obstacle hits of observation_.scan seen from the robot: shared by the choice of h, the
  // state and the motion guard (rebuilt by every sense()).
  ScanHits scan_hits_;
  StateInputs state_inputs_;  // sense()'s, refilled in place: its people keep their buffer
  PathFollower follower_;
  std::shared_ptr<const SightLines> sight_lines_;  // the plan cache's, shared with the scenario's other episodes
  NarrowPassages narrow_;                          // its layout shared likewise
  RobotDrive drive_;
  Observation observation_;
  Observation previous_;  // during step(): the observation the decision acts on
  std::optional<Hand> hand_;
  Trajectory trajectory_;
  Frame last_frame_;
  EpisodeStatus status_ = EpisodeStatus::running;
  int decisions_ = 0;
  std::size_t collisions_seen_ = 0;
  SfgmParameters applied_;
  bool has_applied_ = false;
  StageProfile* profile_ = nullptr;
};

// Runs a whole episode with one fixed parameter set (no levels); see
// core/learn/parameter_source.hpp for episodes driven by a policy.
Trajectory run_fixed_episode(const Scenario& scenario, std::uint64_t seed, const SfgmParameters& parameters,
                             EpisodeConfig config = {});

}  // namespace sfgm
