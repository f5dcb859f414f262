#include "core/sim/world.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/sim/box2d_bodies.hpp"
#include "core/sim/obstacle_geometry.hpp"

namespace sfgm {

HitKind hit_kind_of(const b2Fixture& fixture) { return hit_kind_of_tag(tag_of(&fixture)); }

// Records every contact that begins between two bodies, unless both are static obstacles.
class World::ContactRecorder : public b2ContactListener {
 public:
  explicit ContactRecorder(World& world) : world_(world) {}
  void BeginContact(b2Contact* contact) override {
    const BodyRef* a = tag_of(contact->GetFixtureA());
    const BodyRef* b = tag_of(contact->GetFixtureB());
    if (!a || !b) return;
    if (a->kind == BodyKind::obstacle && b->kind == BodyKind::obstacle) return;
    CollisionEvent event;
    event.time_s = world_.time_s_;
    event.a = *a;
    event.b = *b;
    if (event.b.kind == BodyKind::robot) std::swap(event.a, event.b);
    b2WorldManifold manifold;
    contact->GetWorldManifold(&manifold);
    const int points = contact->GetManifold()->pointCount;
    event.point = points > 0 ? from_b2(manifold.points[0])
                             : 0.5 * (from_b2(contact->GetFixtureA()->GetBody()->GetPosition()) +
                                      from_b2(contact->GetFixtureB()->GetBody()->GetPosition()));
    world_.collisions_.push_back(event);
  }

 private:
  World& world_;
};

// Bodies in a fixed order (obstacles, robot, partner): Box2D steps them in that order. The
// people are discs of their own (people_bodies.hpp).
World::World(const Scenario& scenario, RobotSpec robot)
    : scenario_(scenario),
      robot_spec_(robot),
      robot_radius_m_(0.5 * std::hypot(robot.length_m, robot.width_m)),
      physics_(std::make_unique<b2World>(b2Vec2(0.0f, 0.0f))),
      contacts_(std::make_unique<ContactRecorder>(*this)),
      people_(scenario_) {
  physics_->SetContactListener(contacts_.get());
  for (std::size_t i = 0; i < scenario_.obstacles.size(); ++i) {
    const Obstacle& obstacle = scenario_.obstacles[i];
    obstacles_.push_back(add_obstacle_body(*physics_, obstacle, tags_, static_cast<int>(i)));
    const std::vector<Vec2> outline = obstacle_outline(obstacle);
    if (const auto* circle = std::get_if<CircleObstacle>(&obstacle)) {
      circles_.push_back({circle->center, circle->radius_m});
    } else {
      const std::size_t n = outline.size();
      const std::size_t edges = obstacle_is_closed(obstacle) ? n : n - 1;
      for (std::size_t e = 0; e < edges && n >= 2; ++e) segments_.push_back({outline[e], outline[(e + 1) % n]});
    }
  }
  robot_ = add_robot_body(*physics_, scenario_.robot_start, robot_spec_, tags_);
  partner_ =
      add_walker_body(*physics_, scenario_.partner.start, scenario_.partner.radius_m, BodyKind::partner, 0, tags_);
  std::vector<PersonBody>& people = people_.bodies();
  for (const PersonSpec& spec : scenario_.people) people.push_back({spec.start, {0.0, 0.0}, spec.radius_m});
  for (const CrowdTracks& c : scenario_.crowd_tracks) {
    if (!c.replay) continue;
    for (std::size_t k = 0; k < c.replay->size(); ++k) {
      people.push_back({{0.0, 0.0}, {0.0, 0.0}, c.radius_m, true, true});
      park(static_cast<int>(people.size()) - 1);
    }
  }
  refresh_agent_states();
}

World::~World() = default;

void World::command_robot(double forward_mps, double turn_rps) {
  robot_forward_mps_ = std::clamp(forward_mps, -robot_spec_.max_forward_mps, robot_spec_.max_forward_mps);
  robot_turn_rps_ = std::clamp(turn_rps, -robot_spec_.max_turn_rps, robot_spec_.max_turn_rps);
}

void World::command_partner(const Vec2& velocity) { partner_->SetLinearVelocity(to_b2(velocity)); }

bool World::person_present(int index) const { return people_.bodies().at(static_cast<std::size_t>(index)).present; }

void World::park(int index) {
  PersonBody& body = people_.bodies().at(static_cast<std::size_t>(index));
  body.position = Vec2(scenario_.bounds.max.x() + 1000.0 + 10.0 * index, scenario_.bounds.max.y() + 1000.0);
  body.target = body.position;
  body.velocity = Vec2(0.0, 0.0);
  body.present = false;
}

void World::remove_person(int index) {
  if (!person_present(index)) return;
  park(index);
  refresh_agent_states();
}

void World::set_person_present(int index, bool present, const Vec2& at) {
  if (person_present(index) == present) return;
  if (present) {
    PersonBody& body = people_.bodies().at(static_cast<std::size_t>(index));
    body.position = body.target = at;
    body.present = true;
  } else {
    park(index);
  }
  refresh_agent_states();
}

void World::remove_robot_and_partner() {
  const double x = scenario_.bounds.max.x() + 1000.0, y = scenario_.bounds.max.y() + 2000.0;
  robot_forward_mps_ = robot_turn_rps_ = 0.0;
  b2Body* const bodies[] = {robot_, partner_};
  for (std::size_t k = 0; k < 2; ++k) {
    bodies[k]->SetLinearVelocity(b2Vec2(0.0f, 0.0f));
    bodies[k]->SetAngularVelocity(0.0f);
    bodies[k]->SetTransform(b2Vec2(static_cast<float>(x + 10.0 * static_cast<double>(k)), static_cast<float>(y)), 0.0f);
    bodies[k]->SetEnabled(false);
  }
  refresh_agent_states();
}

void World::move_kinematic(int index, const Vec2& to, double dt_s) {
  PersonBody& body = people_.bodies().at(static_cast<std::size_t>(index));
  body.target = to;  // reached exactly: nothing pushes a replayed person
  body.velocity = (to - body.position) / dt_s;
}

void World::command_person(int index, const Vec2& velocity) {
  people_.bodies().at(static_cast<std::size_t>(index)).velocity = velocity;
}

namespace {
void update_person_state(AgentState& s, const Vec2& position, const Vec2& velocity, double radius_m,
                         World::Headings headings) {
  s.position = position;
  s.velocity = velocity;
  if (headings == World::Headings::refresh) s.heading_rad = s.velocity.norm() > 1e-6 ? angle_of(s.velocity) : 0.0;
  s.radius_m = radius_m;
}
}  // namespace

void World::step(double dt_s, Headings headings) {
  // Differential drive: the wheels give velocity along the heading only (no side slip).
  const double heading = robot_->GetAngle();
  robot_->SetLinearVelocity(to_b2(robot_forward_mps_ * unit_from_angle(heading)));
  robot_->SetAngularVelocity(static_cast<float>(robot_turn_rps_));
  physics_->Step(static_cast<float>(dt_s), 8, 3);
  time_s_ += dt_s;
  GuidedBodies guided;
  guided.robot_present = robot_->IsEnabled();
  guided.robot = {from_b2(robot_->GetPosition()), robot_->GetAngle()};
  guided.robot_half_length_m = 0.5 * robot_spec_.length_m;
  guided.robot_half_width_m = 0.5 * robot_spec_.width_m;
  guided.partner_present = partner_->IsEnabled();
  guided.partner = from_b2(partner_->GetPosition());
  guided.partner_radius_m = scenario_.partner.radius_m;
  people_.step(dt_s, time_s_, guided, collisions_);
  refresh_agent_states(headings);
}

AgentState World::robot() const {
  AgentState s;
  s.position = from_b2(robot_->GetPosition());
  s.velocity = from_b2(robot_->GetLinearVelocity());
  s.heading_rad = robot_->GetAngle();
  s.radius_m = robot_radius_m_;
  return s;
}

void World::refresh_agent_states(Headings headings) {
  update_person_state(partner_state_, from_b2(partner_->GetPosition()), from_b2(partner_->GetLinearVelocity()),
                      scenario_.partner.radius_m, headings == Headings::partner_only ? Headings::refresh : headings);
  const std::vector<PersonBody>& people = people_.bodies();
  people_states_.resize(people.size());
  for (std::size_t i = 0; i < people.size(); ++i)
    update_person_state(people_states_[i], people[i].position, people[i].velocity, people[i].radius_m,
                        headings == Headings::partner_only ? Headings::keep : headings);
}

void World::refresh_headings() { refresh_agent_states(Headings::refresh); }

RayHit World::ray_cast(const Vec2& from, const Vec2& to, bool ignore_robot) const {
  struct Closest : b2RayCastCallback {
    bool ignore_robot = true;
    RayHit hit;
    float ReportFixture(b2Fixture* fixture, const b2Vec2&, const b2Vec2&, float fraction) override {
      const BodyRef* tag = tag_of(fixture);
      if (ignore_robot && tag && tag->kind == BodyKind::robot) return -1.0f;
      hit.fraction = fraction;
      hit.kind = hit_kind_of_tag(tag);
      return fraction;
    }
  } callback;
  callback.ignore_robot = ignore_robot;
  // b2DynamicTree::RayCast asserts a ray of non-zero length in float.
  const b2Vec2 p1 = to_b2(from), p2 = to_b2(to);
  if (!((p2 - p1).LengthSquared() > 0.0f)) return {};
  physics_->RayCast(&callback, p1, p2);
  float fraction = static_cast<float>(callback.hit.fraction);
  people_ray_cast(p1.x, p1.y, p2.x, p2.y, fraction, callback.hit.kind);
  callback.hit.fraction = fraction;
  return callback.hit;
}

void World::people_ray_cast(float p1x, float p1y, float p2x, float p2y, float& fraction, HitKind& kind) const {
  // Box2D's own circle cast, on each present person's disc in float as a body would hold it.
  b2RayCastInput input;
  input.p1.Set(p1x, p1y);
  input.p2.Set(p2x, p2y);
  const b2Transform identity(b2Vec2(0.0f, 0.0f), b2Rot(0.0f));
  for (const PersonBody& p : people_.bodies()) {
    if (!p.present) continue;
    b2CircleShape disc;
    disc.m_p = to_b2(p.position);
    disc.m_radius = static_cast<float>(p.radius_m);
    input.maxFraction = fraction;
    b2RayCastOutput output;
    if (disc.RayCast(&output, input, identity, 0) && output.fraction < fraction) {
      fraction = output.fraction;
      kind = HitKind::person;
    }
  }
}

double World::distance_to_obstacles(const Vec2& point, Vec2* closest) const {
  double best = std::numeric_limits<double>::infinity();
  for (const auto& [a, b] : segments_) {
    Vec2 c;
    const double d = distance_to_segment(a, b, point, &c);
    if (d < best) {
      best = d;
      if (closest) *closest = c;
    }
  }
  for (const auto& [centre, radius] : circles_) {
    const Vec2 offset = point - centre;
    const double r = offset.norm();
    const double d = std::max(0.0, r - radius);
    if (d < best) {
      best = d;
      if (closest) *closest = r > 0.0 ? Vec2(centre + offset * (radius / r)) : centre;
    }
  }
  return best;
}

bool World::point_in_obstacle(const Vec2& point, double clearance_m) const {
  for (const Obstacle& obstacle : scenario_.obstacles)
    if (point_inside_obstacle(obstacle, point) || distance_to_obstacle(obstacle, point) < clearance_m) return true;
  return false;
}

}  // namespace sfgm

// Box2D's profiling clock, which only fills b2World::GetProfile() (read nowhere here), made a
// no-op. The library's b2Timer reads gettimeofday seven times per island and step (each awake
// body alone is an island): about 170 calls and 10 us of a 45 us decision of test_outdoor.
// The executable's definitions take the place of libbox2d.so's (ELF symbol interposition:
// the library calls them through its PLT); the simulation never sees the clock, so every
// trajectory is the same. Here, beside World, so every program that steps a world links it.
b2Timer::b2Timer() : m_start_sec(0), m_start_usec(0) {}
void b2Timer::Reset() {}
float b2Timer::GetMilliseconds() const { return 0.0f; }
