#include "core/sim/partner.hpp"

#include <algorithm>
#include <cmath>

#include "core/sim/world.hpp"

namespace sfgm {
namespace {

double uniform(Mt19937_64& rng, double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); }

double logistic(double x) { return 1.0 / (1.0 + std::exp(-x)); }

// 0 at x <= 0, 1 at x >= 1, smooth in between.
double smoothstep(double x) {
  const double t = std::clamp(x, 0.0, 1.0);
  return t * t * (3.0 - 2.0 * t);
}

SocialAgent social_agent(const AgentState& s) { return {s.position, s.velocity, s.radius_m}; }

}  // namespace

Partner::Partner(const Scenario& scenario, Mt19937_64& rng, PartnerModel model)
    : spec_(scenario.partner), model_(model), walls_(wall_geometry(scenario)) {
  // The draws always happen in this order, whatever the model, so one engine state gives
  // one episode (Sec. IV-B: model and timing are random per episode).
  const int model_index = std::uniform_int_distribution<int>(0, 2)(rng);
  behaviour_.head_model = static_cast<HeadModel>(model_index);
  behaviour_.head_start_s = uniform(rng, 0.0, model_.head_start_max_s);
  const double sinusoid_amplitude = uniform(rng, model_.sinusoid_amplitude_min_rad, model_.sinusoid_amplitude_max_rad);
  const double sinusoid_period = uniform(rng, model_.sinusoid_period_min_s, model_.sinusoid_period_max_s);
  const double sigmoid_offset = uniform(rng, model_.sigmoid_offset_min_rad, model_.sigmoid_offset_max_rad);
  const bool sigmoid_left = std::uniform_int_distribution<int>(0, 1)(rng) == 1;
  const double sigmoid_steepness = uniform(rng, model_.sigmoid_steepness_min, model_.sigmoid_steepness_max);
  if (behaviour_.head_model == HeadModel::sinusoidal) {
    behaviour_.head_amplitude_rad = sinusoid_amplitude;
    behaviour_.head_period_s = sinusoid_period;
  } else if (behaviour_.head_model == HeadModel::sigmoid_turn) {
    behaviour_.head_amplitude_rad = sigmoid_left ? sigmoid_offset : -sigmoid_offset;
    behaviour_.head_steepness = sigmoid_steepness;
  }

  // U[min, max]; the paper's partner (min 0, format 1 and 2) draws the very same bits.
  speed_mps_ = uniform(rng, spec_.behaviour.min_speed_mps, spec_.max_speed_mps);
  next_speed_change_s_ = uniform(rng, model_.speed_interval_min_s, model_.speed_interval_max_s);
  // Pauses draw after everything above, so files without them keep the engine's sequence.
  if (spec_.behaviour.pauses()) draw_next_pause(0.0, rng);

  // Initially he faces the robot.
  const Vec2 to_robot = scenario.robot_start.position - spec_.start;
  last_walk_ = to_robot.squaredNorm() > 1e-12 ? to_robot : Vec2(1.0, 0.0);  // angle 0 without one
}

void Partner::draw_next_pause(double after_s, Mt19937_64& rng) {
  const PartnerBehaviourSpec& b = spec_.behaviour;
  pause_start_s_ = after_s + uniform(rng, b.pause_every_min_s, b.pause_every_max_s);
  pause_end_s_ = pause_start_s_ + uniform(rng, b.pause_duration_min_s, b.pause_duration_max_s);
  const double aside = uniform(rng, model_.look_aside_min_rad, model_.look_aside_max_rad);
  look_aside_rad_ = std::uniform_int_distribution<int>(0, 1)(rng) == 1 ? aside : -aside;
}

double Partner::head_offset_rad(double time_s) const {
  if (pausing(time_s)) return look_aside_rad_;  // stop and look: the head turns aside
  const double t = time_s - behaviour_.head_start_s;
  if (t < 0.0) return 0.0;
  switch (behaviour_.head_model) {
    case HeadModel::look_at_robot:
      return 0.0;
    case HeadModel::sinusoidal:
      // A sin(2 pi (t - t0) / T): the head alternates left and right of the robot.
      return behaviour_.head_amplitude_rad * std::sin(2.0 * kPi * t / behaviour_.head_period_s);
    case HeadModel::sigmoid_turn: {
      // A logistic turn, shifted and rescaled so it starts at exactly 0 at t0 and tends to
      // A; it is half way at t0 + 4 / k.
      const double k = behaviour_.head_steepness;
      const double s0 = logistic(-4.0);
      return behaviour_.head_amplitude_rad * (logistic(k * t - 4.0) - s0) / (1.0 - s0);
    }
  }
  return 0.0;
}

Vec2 Partner::update(const World& world, double dt_s, Mt19937_64& rng) {
  const double t = world.time_s();
  while (t >= next_speed_change_s_) {
    speed_mps_ = uniform(rng, spec_.behaviour.min_speed_mps, spec_.max_speed_mps);
    next_speed_change_s_ += uniform(rng, model_.speed_interval_min_s, model_.speed_interval_max_s);
  }
  while (t >= pause_end_s_) draw_next_pause(pause_end_s_, rng);  // never true without pauses

  const AgentState robot = world.robot();
  const AgentState me = world.partner();

  // Breadcrumbs of the robot's path; he heads for the oldest one not yet reached.
  if (robot_trail_.empty() || (robot.position - robot_trail_.back()).norm() >= model_.breadcrumb_spacing_m)
    robot_trail_.push_back(robot.position);
  while (robot_trail_.size() > model_.max_breadcrumbs) robot_trail_.pop_front();
  // A breadcrumb counts as reached when he is near it, or within a spacing of being abreast
  // of it along the path (walls may hold him off the robot's line by a few decimetres; the
  // robot may pass closer to a wall than he would walk).
  auto reached = [&](const Vec2& crumb, const Vec2& next) {
    const double d = (me.position - crumb).norm();
    if (d < model_.breadcrumb_reach_m) return true;
    const Vec2 along = unit_or_zero(next - crumb);
    return d < model_.breadcrumb_abreast_m && (me.position - crumb).dot(along) > -model_.breadcrumb_spacing_m;
  };
  while (robot_trail_.size() > 1 && reached(robot_trail_[0], robot_trail_[1])) robot_trail_.pop_front();
  const Vec2 target = robot_trail_.size() > 1 ? robot_trail_.front() : robot.position;

  // Goal term of the social force model with the drawn speed, slowed smoothly to zero as
  // he comes within stop_distance of the robot.
  const Vec2 to_robot = robot.position - me.position;
  const double rho = to_robot.norm();
  const Vec2 e = unit_or_zero(target - me.position);
  double v_desired =
      pausing(t) ? 0.0 : speed_mps_ * smoothstep((rho - model_.stop_distance_m) / model_.slow_down_range_m);
  const PedestrianModel& social = model_.social;
  const SocialAgent self = social_agent(me);
  // Nor into the back of someone on his line (the crowd's headway rule).
  double headway = 1.0;
  for (int j = 0; j < world.person_count(); ++j)
    headway = std::min(headway, headway_factor(self, e, v_desired, social_agent(world.person(j)), social));
  v_desired *= headway;
  Vec2 a = (v_desired * e - me.velocity) / model_.relaxation_time_s;

  // Repulsion from walls and people, as for the crowd (pedestrians.hpp).
  const Vec2 heading = v_desired > 1e-6 ? e : unit_or_zero(me.velocity);
  for (int j = 0; j < world.person_count(); ++j) {
    const SocialAgent other = social_agent(world.person(j));
    a += agent_repulsion(self, heading, other, social.person_strength_mps2, social.person_range_m,
                         social.person_anisotropy);
    a += collision_anticipation(self, heading, other, social.person_passing_clearance_m, social);
  }
  const SocialAgent robot_agent = social_agent(robot);
  a += agent_repulsion(self, heading, robot_agent, social.person_strength_mps2, social.person_range_m,
                       social.person_anisotropy);
  // He steps aside when the robot comes at him (not when he catches up with it).
  const Vec2 away_from_robot = unit_or_zero(-to_robot);
  if (robot.velocity.dot(away_from_robot) > 0.1)
    a += collision_anticipation(self, heading, robot_agent, model_.robot_clearance_m, social);
  a += wall_repulsion(walls_, me.position, me.radius_m, social);

  // Semi-implicit Euler, speed within [0, max].
  Vec2 v = me.velocity + dt_s * a;
  const double speed = v.norm();
  if (speed > spec_.max_speed_mps) v *= spec_.max_speed_mps / speed;
  // He holds his ground on the guide's trail: people coming the other way may push him
  // aside but not back along it (a follower steps aside, he does not retreat).
  if (v_desired > 1e-6) {
    const double backwards = v.dot(e);
    if (backwards < 0.0) v -= backwards * e;
  }
  // He never walks into the robot: inside stop_distance the approaching part is removed.
  if (rho < model_.stop_distance_m && rho > 1e-9) {
    const Vec2 towards = to_robot / rho;
    const double closing = v.dot(towards);
    if (closing > 0.0) v -= closing * towards;
  }

  if (v.norm() > model_.moving_threshold_mps) last_walk_ = v;
  velocity_ = v;
  return v;
}

PartnerFeatures Partner::features(const World& world) const {
  const AgentState robot = world.robot();
  const AgentState me = world.partner();
  const Vec2 to_robot = robot.position - me.position;
  PartnerFeatures f;
  f.rho_m = to_robot.norm();
  f.movement_direction_rad = movement_direction_rad();
  const double bearing_to_robot = f.rho_m > 1e-9 ? angle_of(to_robot) : f.movement_direction_rad;
  f.head_direction_rad = wrap_angle(bearing_to_robot + head_offset_rad(world.time_s()));
  f.alpha_rad = wrap_angle(f.movement_direction_rad - bearing_to_robot);
  f.beta_rad = wrap_angle(f.head_direction_rad - bearing_to_robot);
  f.phi_rad = f.rho_m > 1e-9 ? angle_of(-to_robot) : 0.0;
  f.speed_mps = me.velocity.norm();
  return f;
}

PartnerObservation Partner::observation(const World& world) const { return observation(world, features(world)); }

PartnerObservation Partner::observation(const World& world, const PartnerFeatures& f) const {
  PartnerObservation o;
  o.position = world.partner().position;
  o.movement_direction_rad = f.movement_direction_rad;
  o.head_direction_rad = f.head_direction_rad;
  return o;
}

}  // namespace sfgm
