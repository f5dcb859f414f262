#include "core/sim/naive_world.hpp"

#include "core/sim/box2d_bodies.hpp"
#include "core/sim/lrf_scan.hpp"

namespace sfgm {

NaiveWorld::NaiveWorld(const Scenario& scenario, RobotSpec robot)
    : physics_(std::make_unique<b2World>(b2Vec2(0.0f, 0.0f))) {
  for (std::size_t i = 0; i < scenario.obstacles.size(); ++i)
    add_obstacle_body(*physics_, scenario.obstacles[i], tags_, static_cast<int>(i));
  robot_ = add_robot_body(*physics_, scenario.robot_start, robot, tags_);
  add_walker_body(*physics_, scenario.partner.start, scenario.partner.radius_m, BodyKind::partner, 0, tags_);
  for (std::size_t i = 0; i < scenario.people.size(); ++i)
    people_.push_back(add_walker_body(*physics_, scenario.people[i].start, scenario.people[i].radius_m,
                                      BodyKind::person, static_cast<int>(i), tags_));
}

NaiveWorld::~NaiveWorld() = default;

void NaiveWorld::command_person(int index, const Vec2& velocity) {
  people_.at(static_cast<std::size_t>(index))->SetLinearVelocity(to_b2(velocity));
}

void NaiveWorld::command_robot(double forward_mps, double turn_rps) {
  forward_mps_ = forward_mps;
  turn_rps_ = turn_rps;
}

void NaiveWorld::step(double dt_s) {
  robot_->SetLinearVelocity(to_b2(forward_mps_ * unit_from_angle(robot_->GetAngle())));
  robot_->SetAngularVelocity(static_cast<float>(turn_rps_));
  physics_->Step(static_cast<float>(dt_s), 8, 3);
  time_s_ += dt_s;
}

void NaiveWorld::scan(const LrfModel& model, double noise_stddev_m, std::mt19937_64& rng, LrfScan& out) const {
  AgentState robot;
  robot.position = from_b2(robot_->GetPosition());
  robot.heading_rad = robot_->GetAngle();
  float p1x = 0, p1y = 0;
  std::vector<float> p2x, p2y;
  lrf_detail::beam_fan(robot, model, out, p1x, p1y, p2x, p2y);
  std::vector<float> fraction(p2x.size(), 1.0f);
  for (std::size_t k = 0; k < p2x.size(); ++k) {
    const Box2dHit hit = closest_box2d_hit(*physics_, b2Vec2(p1x, p1y), b2Vec2(p2x[k], p2y[k]));
    fraction[k] = hit.fraction;
    out.hit_kinds[k] = hit.kind;
  }
  lrf_detail::finish_ranges(model, fraction, noise_stddev_m, &rng, out);
}

}  // namespace sfgm
