#include "core/sim/episode.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <optional>
#include <utility>

#include "core/sim/obstacle_geometry.hpp"
#include "core/sim/plan_cache.hpp"
#include "core/sim/static_obstacle.hpp"

namespace sfgm {
namespace {

// Within this of its waiting point the robot giving way stands still.
constexpr double kAtWaitingPoint_m = 0.25;

// How far the partner has to walk to the robot: to the oldest breadcrumb, along the trail, and
// from the newest to the robot.
double trail_distance(const std::deque<Vec2>& trail, const Vec2& partner, const Vec2& robot) {
  if (trail.empty()) return (robot - partner).norm();
  double total = (trail.front() - partner).norm() + (robot - trail.back()).norm();
  for (std::size_t i = 1; i < trail.size(); ++i) total += (trail[i] - trail[i - 1]).norm();
  return total;
}

}  // namespace

Episode::Episode(const Scenario& scenario, std::uint64_t seed, EpisodeConfig config)
    : scenario_(scenario),
      config_(config),
      rng_(seed),
      world_(std::make_unique<World>(scenario_)),
      crowd_(scenario_),
      replayed_(scenario_),
      lrf_(lrf_model(scenario_.lrf.preset)),
      scanner_(*world_, lrf_),
      drive_(world_->robot_spec(), DriveConfig{config_.guard_motion, config_.guard_margin_m}) {
  partner_ = std::make_unique<Partner>(scenario_, rng_);
  // The global path goes round people who stand for the whole episode as round a cabinet
  // (their positions come from the simulator, Sec. IV-A); if they close every way, it is
  // planned through them and the social forces handle them (docs/MODEL.md).
  const Vec2 start = scenario_.robot_start.position, goal = scenario_.goal.position;
  // Without a shared cache, one of its own: e0's path and the measures' path share one grid.
  PlanCache own;
  PlanCache& plans = config_.plan_cache ? *config_.plan_cache : own;
  sight_lines_ = plans.sight_lines(scenario_);
  auto plan_with = [&](const Scenario& map, const PlannerConfig& planner) {
    return plans.plan(map, start, goal, planner);
  };
  // Without standing people both maps are the scenario's own: one plan, no copy of it.
  const bool standing = has_standing_people(scenario_);
  auto plan = [&](const PlannerConfig& planner) {
    std::optional<Path> p = plan_with(standing ? with_standing_people(scenario_) : scenario_, planner);
    if (!p && standing) p = plan_with(scenario_, planner);
    return p;
  };
  std::optional<Path> path = plan(config_.planner);
  if (path) follower_ = PathFollower(std::move(*path), config_.path_lookahead_m);
  if (!follower_.empty())
    narrow_ = NarrowPassages(plans.narrow_passages(scenario_, follower_.path(), config_.pass_width_m));
  trajectory_.scenario_name = scenario_.name;
  trajectory_.seed = seed;
  trajectory_.decision_period_s = config_.decision_period_s;
  trajectory_.head_model = partner_->behaviour().head_model;
  // The measures' planned path (spl, time_ratio): the planner's shortest path, without the cost
  // that keeps e0's path off the walls, to the goal's disc (docs/RECORDING.md, "Metrics").
  PlannerConfig shortest = config_.planner;
  shortest.wall_cost = 0.0;
  shortest.comfort_m = shortest.clearance_m + 0.01;  // the string pulling keeps only the clearance
  const std::optional<Path> shortest_path = plan(shortest);
  const double planned_m = shortest_path ? shortest_path->length_m() : (goal - start).norm();
  trajectory_.planned_path_m = std::max(0.0, planned_m - scenario_.goal.radius_m);
  trajectory_.partner_top_speed_mps = scenario_.partner.max_speed_mps;
  replayed_.place(*world_);
  sense();
}

void Episode::sense() {
  Observation& o = observation_;
  {
    const StageTimer timer(profile_, Stage::scan);
    if (config_.lrf_method == LrfMethod::box2d)
      reference_scan(*world_, lrf_, scenario_.lrf.noise_stddev_m, &rng_, o.scan);
    else
      scanner_.scan(*world_, scenario_.lrf.noise_stddev_m, &rng_, o.scan);
  }
  const AgentState robot = world_->robot();
  ForceInputs& in = o.force_inputs;
  // e0 of eq. (1) aims at the local goal on the global path (docs/MODEL.md).
  {
    const StageTimer timer(profile_, Stage::planner);
    in.goal = follower_.empty() ? scenario_.goal.position : follower_.local_goal(robot.position);
  }
  StageTimer state_timer(profile_, Stage::state);
  in.robot = {robot.position, robot.heading_rad};
  in.robot_velocity = robot.velocity;

  // h: the obstacle that reaches furthest into the interaction ellipse, the largest
  // r_R(phi) - d (docs/MODEL.md, "which obstacle"); the nearest one when none reaches in. Only
  // hits within the ellipse's major axis (plus the sensor offset) can reach into it.
  const RobotConstants& c = config_.robot;
  scan_hits_.assign(o.scan, in.robot);
  in.closest_static_point = closest_static_point(o.scan, scan_hits_, c, c.ellipse_major_m + 2.0 * lrf_.mount_offset_m);
  auto reach_of = [&](const Vec2& p, double radius_m) {
    const Vec2 d = p - robot.position;
    return interaction_radius(c, wrap_angle(angle_of(d) - robot.heading_rad)) + radius_m - d.norm();
  };
  // Farther than this beyond his radius, a person's reach is below 0, never chosen: his
  // bearing's atan2 and sincos are skipped (most people of a crowd are that far).
  const double reach_bound_m = interaction_radius_bound(c);

  // kappa: dynamic obstacle positions come from the simulator, as in the paper (Sec. IV-A).
  in.closest_person.reset();
  std::vector<DynamicObstacle>& people = state_inputs_.people;  // its buffer kept: no allocation
  people.clear();
  double best_person = std::numeric_limits<double>::infinity(), best_person_reach = 0.0;
  std::optional<DynamicObstacle> nearest_person;
  for (int i = 0; i < world_->person_count(); ++i) {
    if (!world_->person_present(i)) continue;
    const AgentState& p = world_->person(i);
    people.push_back({p.position, p.radius_m});
    const double d = (p.position - robot.position).norm() - p.radius_m;
    if (d < best_person) {
      best_person = d;
      nearest_person = DynamicObstacle{p.position, p.radius_m};
    }
    if (!(d <= reach_bound_m)) continue;
    const double reach = reach_of(p.position, p.radius_m);
    if (reach > best_person_reach) {
      best_person_reach = reach;
      in.closest_person = DynamicObstacle{p.position, p.radius_m};
    }
  }
  if (!in.closest_person) in.closest_person = nearest_person;
  sense_guide_rules(o);

  state_timer.stop();
  {
    const StageTimer timer(profile_, Stage::partner);
    o.partner = partner_->features(*world_);
    in.partner = partner_->observation(*world_, o.partner);
  }
  const StageTimer classify_timer(profile_, Stage::state);

  StateInputs& state_in = state_inputs_;
  state_in.robot = in.robot;
  state_in.goal = in.goal;
  state_in.partner.reset();
  if (o.partner.rho_m <= config_.partner_lost_m) state_in.partner = in.partner;
  state_in.partner_speed_mps = o.partner.speed_mps;
  state_in.scan = &o.scan;
  state_in.hits = &scan_hits_;
  o.features = classify_state(state_in, config_.robot);
  o.state = encode_state(o.features);
}

// The guide's rules beyond the paper (docs/MODEL.md): is the partner out of sight, and does
// somebody come the other way through the narrow passage ahead (then e0 aims at the waiting
// point beside it)?
void Episode::sense_guide_rules(Observation& o) {
  const AgentState robot = world_->robot();
  ForceInputs& in = o.force_inputs;
  o.giving_way = false;
  const NarrowStretch* entrance = narrow_.entrance_ahead(robot.position);
  o.ahead = {passage_bin(narrow_.width_ahead_m(kAheadLook_m)), turn_bin(narrow_.turn_ahead_rad(kAheadLook_m))};
  // Out of sight and farther than the wait distance along the trail he walks: the guide waits,
  // but not in a narrow passage or in its mouth, where it would block whoever comes out.
  const Vec2 partner_at = world_->partner().position;
  // The cheap tests first: the trail's length sums every breadcrumb (the same answer in any
  // order, all four being pure).
  o.partner_hidden = config_.partner_sight_wait_m > 0.0 && !narrow_.in_or_at_exit() &&
                     !sight_lines_->clear(robot.position, partner_at) &&
                     trail_distance(partner_->robot_trail(), partner_at, robot.position) > config_.partner_sight_wait_m;
  if (entrance) {
    for (int i = 0; i < world_->person_count() && !o.giving_way; ++i) {
      if (!world_->person_present(i)) continue;
      const AgentState& p = world_->person(i);
      // The replayed people (after the crowd) have no goal the robot could guess.
      const Vec2 to_goal = i < crowd_.size() ? Vec2(crowd_.current_goal(i) - p.position) : Vec2(0.0, 0.0);
      const Vec2 wants = to_goal.norm() > 1e-9 ? Vec2(to_goal.normalized()) : Vec2(0.0, 0.0);
      o.giving_way = narrow_.comes_the_other_way(*entrance, p, wants);
    }
    if (o.giving_way) {
      narrow_.note_wait(*entrance, config_.decision_period_s);
      o.waiting_point = narrow_.waiting_point(*entrance, *sight_lines_);
      in.goal = o.waiting_point;  // e0 of eq. (1) aims aside, off the passage's mouth
    }
  }
}

SfgmParameters Episode::blended(const SfgmParameters& chosen) const {
  if (!has_applied_ || config_.parameter_blend_time_s <= 0.0) return chosen;
  const double follow = 1.0 - std::exp(-config_.decision_period_s / config_.parameter_blend_time_s);
  SfgmParameters out = applied_;
  for (std::size_t i = 0; i < kParameterCount; ++i) {
    const Parameter p = parameter_at(i);
    const double now = applied_.get(p);
    out.set(p, now + (chosen.get(p) - now) * follow);  // exactly `now` when unchanged
  }
  return out;
}

const SfgmParameters& Episode::blend_towards(const SfgmParameters& chosen) {
  applied_ = blended(chosen);
  has_applied_ = true;
  return applied_;
}

const Frame& Episode::step(const Decision& decision) {
  if (done()) return last_frame_;
  const double T = config_.decision_period_s;
  const ParameterLevels& levels = decision.levels;
  const SfgmParameters parameters = blend_towards(decision.parameters);
  // The observation this decision acts on moves to previous_; sense() refills observation_
  // in the buffers of the one before (no copy of the scan per decision).
  std::swap(previous_, observation_);
  const Observation& before = previous_;
  StageTimer forces_timer(profile_, Stage::forces);
  const ForceBreakdown forces = evaluate_forces(before.force_inputs, parameters, config_.robot);  // eq. 1-15
  const Vec2 v_desired = desired_velocity(before.force_inputs, forces, config_.robot);
  GuideContext guide;
  guide.partner_distance_m = before.partner.rho_m;
  guide.coordination_velocity = forces.F_coord / config_.robot.force_per_speed_Ns_per_m;
  guide.at_goal = (before.force_inputs.robot.position - scenario_.goal.position).norm() <= scenario_.goal.radius_m;
  guide.slow_m = config_.partner_slow_m;
  guide.stop_m = config_.partner_stop_m;
  guide.partner_hidden = before.partner_hidden;
  // Giving way, it drives to its waiting point and stands there.
  guide.giving_way =
      before.giving_way && (before.force_inputs.robot.position - before.waiting_point).norm() < kAtWaitingPoint_m;
  forces_timer.stop();
  StageTimer guard_timer(profile_, Stage::guard);  // the drive: PID and motion guard
  // scan_hits_ still holds before.scan's hits: the next sense() comes after the drive.
  const RobotCommand command =
      drive_.command(before.force_inputs, before.scan, v_desired, parameters, T, guide, &scan_hits_);
  guard_timer.stop();
  // The frame is built in last_frame_'s buffers (nothing reads it until the step ends): no
  // allocation per decision.
  Frame& frame = last_frame_;
  snapshot_into(frame, before, forces, v_desired, parameters, levels);
  frame.robot_forward_mps = command.forward_mps;
  frame.robot_turn_rps = command.turn_rps;
  frame.hand = hand_;
  advance(command);
  take_new_collisions(frame);
  ++decisions_;
  sense();  // the next decision's observation, eq. (16)-(17)
  check_end();
  frame.reward = reward_of(before, forces, command);  // eq. (19)-(21)
  record(parameters, levels);
  return last_frame_;
}

void Episode::advance(const RobotCommand& command) {
  // Physics sub-steps; the forward speed relaxes to its target with the exact solution of
  // eq. (1)'s relaxation, dv/dt = (v_target - v)/tau, so any step length is stable.
  const double T = config_.decision_period_s;
  const int substeps = physics_substeps(T, config_.physics_step_s);
  const double dt = T / substeps;
  const double relax = std::exp(-dt / config_.robot.relaxation_time_s);
  const AgentState robot = world_->robot();
  double forward = robot.velocity.dot(unit_from_angle(robot.heading_rad));
  for (int s = 0; s < substeps; ++s) {
    StageTimer partner_timer(profile_, Stage::partner);
    // A hand (the studio's drag) overrides the agent's velocity; its model still runs (same
    // random draws), so letting go resumes it in step.
    const auto held = [this](const Vec2& from) {
      Vec2 v = (hand_->target_m - from) / std::max(hand_->time_constant_s, 1e-3);
      if (v.norm() > hand_->max_speed_mps) v *= hand_->max_speed_mps / v.norm();
      return v;
    };
    const Vec2 partner_velocity = partner_->update(*world_, dt, rng_);
    const bool hold_partner = hand_ && hand_->agent == Hand::Agent::partner;
    world_->command_partner(hold_partner ? held(world_->partner().position) : partner_velocity);
    partner_timer.stop();
    StageTimer crowd_timer(profile_, Stage::pedestrians);
    // The crowd's goals, face-offs and pair terms once a decision, its own terms every sub-step.
    if (s == 0) crowd_.begin_decision(*world_, T, rng_);
    const std::vector<Vec2>& velocities = crowd_.substep(*world_, dt);
    crowd_timer.stop();
    const int held_person = hand_ && hand_->agent == Hand::Agent::person ? hand_->person : -1;
    const StageTimer physics_timer(profile_, Stage::physics);
    for (std::size_t i = 0; i < velocities.size(); ++i) {
      const int person = static_cast<int>(i);
      if (crowd_.has_left(person))
        world_->remove_person(person);
      else
        world_->command_person(person, person == held_person ? held(world_->person(person).position) : velocities[i]);
    }
    replayed_.command(*world_, dt);
    forward = command.forward_mps + (forward - command.forward_mps) * relax;
    world_->command_robot(forward, command.turn_rps);
    // Nothing reads the headings before the last sub-step: only it refreshes them, and the
    // people's only for frames that are recorded (nothing else reads them).
    const bool last = s + 1 == substeps;
    const World::Headings last_headings =
        config_.record_frames ? World::Headings::refresh : World::Headings::partner_only;
    world_->step(dt, last ? last_headings : World::Headings::keep);
    replayed_.take_contacts(*world_);
    bool robot_hit = false;
    for (std::size_t k = collisions_seen_; k < world_->collisions().size(); ++k)
      robot_hit = robot_hit || world_->collisions()[k].a.kind == BodyKind::robot;
    if (robot_hit && !last) world_->refresh_headings();
    if (robot_hit) break;
  }
}

void Episode::take_new_collisions(Frame& frame) {
  for (; collisions_seen_ < world_->collisions().size(); ++collisions_seen_)
    frame.collisions.push_back(world_->collisions()[collisions_seen_]);
}

RewardTerms Episode::reward_of(const Observation& before, const ForceBreakdown& forces,
                               const RobotCommand& command) const {
  const AgentState robot_after = world_->robot();
  DecisionAftermath after;
  after.robot_heading_rad = robot_after.heading_rad;
  after.goal_direction_rad = angle_of(observation_.force_inputs.goal - robot_after.position);
  after.turn_rps = command.turn_rps;
  after.partner_distance_before_m = before.partner.rho_m;
  after.partner_distance_after_m = observation_.partner.rho_m;
  if (done()) after.end = status_ == EpisodeStatus::success ? DecisionEnd::success : DecisionEnd::failure;
  return decision_reward(before.features, forces, after, config_.robot);
}

void Episode::record(const SfgmParameters& parameters, const ParameterLevels& levels) {
  if (config_.record_frames) trajectory_.frames.push_back(last_frame_);
  if (done() && config_.record_frames) {
    // A terminal frame with the final state, so replays and metrics see where it ended.
    trajectory_.frames.push_back(snapshot_with(observation_, parameters, levels));
  }
  trajectory_.status = status_;
  trajectory_.end_time_s = world_->time_s();
  trajectory_.give_ways = crowd_.give_ways_to_guide();
  // The scenario's own people only: replayed ones (after them in the world) have no route.
  trajectory_.route_end_s.resize(static_cast<std::size_t>(world_->replayed_begin()));
  for (int i = 0; i < world_->replayed_begin(); ++i)
    trajectory_.route_end_s[static_cast<std::size_t>(i)] = crowd_.route_end_time_s(i);
}

Frame Episode::preview(const Decision& decision) const {
  Frame frame = snapshot_with(observation_, blended(decision.parameters), decision.levels);
  frame.hand = hand_;  // the hand the next step would run with
  return frame;
}

Frame Episode::snapshot_with(const Observation& o, const SfgmParameters& parameters,
                             const ParameterLevels& levels) const {
  const ForceBreakdown forces = evaluate_forces(o.force_inputs, parameters, config_.robot);
  Frame frame;
  snapshot_into(frame, o, forces, desired_velocity(o.force_inputs, forces, config_.robot), parameters, levels);
  return frame;
}

void Episode::snapshot_into(Frame& frame, const Observation& o, const ForceBreakdown& forces, const Vec2& v_desired,
                            const SfgmParameters& parameters, const ParameterLevels& levels) const {
  frame.index = decisions_;
  frame.time_s = world_->time_s();
  frame.robot = world_->robot();
  frame.robot_forward_mps = 0.0;
  frame.robot_turn_rps = 0.0;
  frame.partner = world_->partner();
  frame.partner_features = o.partner;
  frame.people.resize(static_cast<std::size_t>(world_->person_count()));
  for (int i = 0; i < world_->person_count(); ++i) frame.people[static_cast<std::size_t>(i)] = world_->person(i);
  frame.forces = forces;
  frame.desired_velocity = v_desired;
  frame.local_goal = o.force_inputs.goal;
  frame.parameters = parameters;
  frame.levels = levels;
  frame.state_index = o.state.index;
  frame.ahead = o.ahead;
  frame.reward = RewardTerms{};
  if (config_.record_scans)
    frame.scan = o.scan;  // copy-assigned: into the frame's own buffers
  else
    frame.scan = LrfScan{};
  frame.collisions.clear();
  frame.people_forces = config_.record_people_forces ? crowd_.forces_now(*world_) : std::vector<PersonForces>{};
  if (config_.record_people_forces) frame.people_forces.resize(frame.people.size());  // the replayed: none
  frame.track_ids = replayed_.track_ids();
  frame.hand.reset();
}

void Episode::check_end() {
  const AgentState robot = world_->robot();
  for (const CollisionEvent& e : world_->collisions()) {
    if (e.a.kind == BodyKind::robot) {
      status_ = EpisodeStatus::collision;
      return;
    }
  }
  const bool partner_lost = observation_.partner.rho_m > config_.partner_lost_m;
  if (partner_lost && config_.end_on_partner_lost) {
    status_ = EpisodeStatus::partner_lost;
    return;
  }
  // Success: the robot at the goal with its partner arrived - within arrival_m and in
  // sight (docs/MODEL.md, "Success"). Until he arrives the robot waits at the goal.
  if ((robot.position - scenario_.goal.position).norm() <= scenario_.goal.radius_m) {
    trajectory_.robot_arrived = true;
    const AgentState partner = world_->partner();
    trajectory_.partner_arrived = (partner.position - robot.position).norm() <= scenario_.partner.arrival_m &&
                                  line_of_sight(scenario_.obstacles, robot.position, partner.position);
    if (partner_lost) {
      status_ = EpisodeStatus::partner_lost;
      return;
    }
    if (trajectory_.partner_arrived) {
      status_ = EpisodeStatus::success;
      return;
    }
  }
  if (world_->time_s() >= scenario_.time_limit_s - 1e-9) status_ = EpisodeStatus::timeout;
}

Trajectory run_fixed_episode(const Scenario& scenario, std::uint64_t seed, const SfgmParameters& parameters,
                             EpisodeConfig config) {
  Episode episode(scenario, seed, config);
  const Decision decision = Decision::of_parameters(parameters);
  while (!episode.done()) episode.step(decision);
  return episode.trajectory();
}

}  // namespace sfgm
