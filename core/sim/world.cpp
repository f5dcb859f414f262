#include "core/sim/world.hpp"

#include <box2d/box2d.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/sim/box2d_exact.hpp"
#include "core/sim/obstacle_geometry.hpp"

namespace sfgm {
namespace {

b2Vec2 to_b2(const Vec2& v) { return {static_cast<float>(v.x()), static_cast<float>(v.y())}; }
Vec2 from_b2(const b2Vec2& v) { return {v.x, v.y}; }

constexpr double kPersonMass_kg = 70.0;

// Box2D polygons hold at most b2_maxPolygonVertices convex vertices.
bool is_small_convex(const std::vector<Vec2>& v) {
  const std::size_t n = v.size();
  if (n < 3 || n > static_cast<std::size_t>(b2_maxPolygonVertices)) return false;
  int sign = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 a = v[(i + 1) % n] - v[i], b = v[(i + 2) % n] - v[(i + 1) % n];
    const double cross = a.x() * b.y() - a.y() * b.x();
    if (std::abs(cross) < 1e-9) return false;  // collinear: leave it to the chain
    const int s = cross > 0 ? 1 : -1;
    if (sign != 0 && s != sign) return false;
    sign = s;
  }
  return true;
}

const BodyRef* tag_of(const b2Fixture* fixture) {
  return reinterpret_cast<const BodyRef*>(const_cast<b2Fixture*>(fixture)->GetUserData().pointer);
}

HitKind hit_kind_of_tag(const BodyRef* tag) {
  if (!tag) return HitKind::obstacle;
  switch (tag->kind) {
    case BodyKind::person:
      return HitKind::person;
    case BodyKind::partner:
      return HitKind::partner;
    case BodyKind::robot:
      return HitKind::none;
    case BodyKind::obstacle:
      return HitKind::obstacle;
  }
  return HitKind::obstacle;
}

}  // namespace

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

namespace {

// The fixture user data naming a body: a BodyRef that `tags` owns.
b2FixtureUserData tag_body(std::vector<std::unique_ptr<BodyRef>>& tags, BodyKind kind, int index) {
  tags.push_back(std::make_unique<BodyRef>(BodyRef{kind, index}));
  b2FixtureUserData data;
  data.pointer = reinterpret_cast<uintptr_t>(tags.back().get());
  return data;
}

// A static obstacle's body: one shape where Box2D has one that is the obstacle as given, else
// edges or a chain.
b2Body* add_obstacle_body(b2World& physics, const Obstacle& obstacle, std::vector<std::unique_ptr<BodyRef>>& tags,
                          int index) {
  b2BodyDef def;
  def.type = b2_staticBody;
  b2Body* body = physics.CreateBody(&def);
  b2FixtureDef fixture;
  fixture.userData = tag_body(tags, BodyKind::obstacle, index);
  fixture.friction = 0.3f;
  if (const auto* circle = std::get_if<CircleObstacle>(&obstacle)) {
    b2CircleShape shape;
    shape.m_p = to_b2(circle->center);
    shape.m_radius = static_cast<float>(circle->radius_m);
    fixture.shape = &shape;
    body->CreateFixture(&fixture);
  } else if (const auto* box = std::get_if<BoxObstacle>(&obstacle)) {
    b2PolygonShape shape;
    shape.SetAsBox(static_cast<float>(box->half_extents_m.x()), static_cast<float>(box->half_extents_m.y()),
                   to_b2(box->center), static_cast<float>(box->angle_rad));
    fixture.shape = &shape;
    body->CreateFixture(&fixture);
  } else if (const auto* polygon = std::get_if<PolygonObstacle>(&obstacle);
             polygon && is_small_convex(polygon->vertices) && box2d_polygon_as_given(polygon->vertices)) {
    // One shape to ray cast instead of one edge per side.
    std::vector<b2Vec2> points;
    for (const Vec2& p : polygon->vertices) points.push_back(to_b2(p));
    b2PolygonShape shape;
    shape.Set(points.data(), static_cast<int32>(points.size()));
    fixture.shape = &shape;
    body->CreateFixture(&fixture);
  } else {
    // Walls, and polygons that are concave or have more than 8 vertices, become edges or chains.
    const std::vector<Vec2> outline = obstacle_outline(obstacle);
    const bool closed = obstacle_is_closed(obstacle);
    std::vector<b2Vec2> points;
    for (const Vec2& p : outline) points.push_back(to_b2(p));
    if (points.size() == 2) {
      b2EdgeShape shape;
      shape.SetTwoSided(points[0], points[1]);
      fixture.shape = &shape;
      body->CreateFixture(&fixture);
    } else if (points.size() > 2) {
      b2ChainShape shape;
      if (closed) {
        shape.CreateLoop(points.data(), static_cast<int32>(points.size()));
      } else {
        const b2Vec2 before = points[0] + (points[0] - points[1]);
        const b2Vec2 after = points.back() + (points.back() - points[points.size() - 2]);
        shape.CreateChain(points.data(), static_cast<int32>(points.size()), before, after);
      }
      fixture.shape = &shape;
      body->CreateFixture(&fixture);
    }
  }
  return body;
}

// The P3DX's box, its mass spread over its footprint.
b2Body* add_robot_body(b2World& physics, const Pose& start, const RobotSpec& spec,
                       std::vector<std::unique_ptr<BodyRef>>& tags) {
  b2BodyDef def;
  def.type = b2_dynamicBody;
  def.position = to_b2(start.position);
  def.angle = static_cast<float>(start.heading_rad);
  b2Body* robot = physics.CreateBody(&def);
  b2PolygonShape shape;
  shape.SetAsBox(static_cast<float>(0.5 * spec.length_m), static_cast<float>(0.5 * spec.width_m));
  b2FixtureDef fixture;
  fixture.shape = &shape;
  fixture.density = static_cast<float>(spec.mass_kg / (spec.length_m * spec.width_m));
  fixture.friction = 0.3f;
  fixture.userData = tag_body(tags, BodyKind::robot, 0);
  robot->CreateFixture(&fixture);
  return robot;
}

// A walker (the partner or a person): a disc that does not rotate.
b2Body* add_person_body(b2World& physics, const Vec2& start, double radius_m, BodyKind kind, int index,
                        std::vector<std::unique_ptr<BodyRef>>& tags) {
  b2BodyDef def;
  def.type = b2_dynamicBody;
  def.position = to_b2(start);
  def.fixedRotation = true;
  b2Body* body = physics.CreateBody(&def);
  b2CircleShape shape;
  shape.m_radius = static_cast<float>(radius_m);
  b2FixtureDef fixture;
  fixture.shape = &shape;
  fixture.density = static_cast<float>(kPersonMass_kg / (kPi * radius_m * radius_m));
  fixture.friction = 0.3f;
  fixture.userData = tag_body(tags, kind, index);
  body->CreateFixture(&fixture);
  return body;
}

}  // namespace

// Bodies in a fixed order (obstacles, robot, partner, people): Box2D steps them in that order.
World::World(const Scenario& scenario, RobotSpec robot)
    : scenario_(scenario),
      robot_spec_(robot),
      robot_radius_m_(0.5 * std::hypot(robot.length_m, robot.width_m)),
      physics_(std::make_unique<b2World>(b2Vec2(0.0f, 0.0f))),
      contacts_(std::make_unique<ContactRecorder>(*this)) {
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
      add_person_body(*physics_, scenario_.partner.start, scenario_.partner.radius_m, BodyKind::partner, 0, tags_);
  for (std::size_t i = 0; i < scenario_.people.size(); ++i) {
    people_.push_back(add_person_body(*physics_, scenario_.people[i].start, scenario_.people[i].radius_m,
                                      BodyKind::person, static_cast<int>(i), tags_));
    people_radii_m_.push_back(scenario_.people[i].radius_m);
  }
  for (const CrowdTracks& c : scenario_.crowd_tracks) {
    if (!c.replay) continue;
    for (std::size_t k = 0; k < c.replay->size(); ++k) {
      const int index = static_cast<int>(people_.size());
      b2Body* body = add_person_body(*physics_, Vec2(0.0, 0.0), c.radius_m, BodyKind::person, index, tags_);
      body->SetType(b2_kinematicBody);
      park(index, body);
      people_.push_back(body);
      people_radii_m_.push_back(c.radius_m);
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

bool World::person_present(int index) const { return people_.at(static_cast<std::size_t>(index))->IsEnabled(); }

void World::park(int index, b2Body* body) const {
  const b2Vec2 parking(static_cast<float>(scenario_.bounds.max.x() + 1000.0 + 10.0 * index),
                       static_cast<float>(scenario_.bounds.max.y() + 1000.0));
  body->SetLinearVelocity(b2Vec2(0.0f, 0.0f));
  body->SetTransform(parking, 0.0f);
  body->SetEnabled(false);
}

void World::remove_person(int index) {
  b2Body* body = people_.at(static_cast<std::size_t>(index));
  if (!body->IsEnabled()) return;
  park(index, body);
  refresh_agent_states();
}

void World::set_person_present(int index, bool present, const Vec2& at) {
  b2Body* body = people_.at(static_cast<std::size_t>(index));
  if (body->IsEnabled() == present) return;
  if (present) {
    body->SetTransform(to_b2(at), 0.0f);
    body->SetEnabled(true);
  } else {
    park(index, body);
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
  b2Body* body = people_.at(static_cast<std::size_t>(index));
  // Box2D integrates p + dt v in float: the step lands on `to` within a few float ulps, and the
  // next one aims from where it landed, so no error accumulates.
  body->SetLinearVelocity(to_b2((to - from_b2(body->GetPosition())) / dt_s));
}

void World::command_person(int index, const Vec2& velocity) {
  people_.at(static_cast<std::size_t>(index))->SetLinearVelocity(to_b2(velocity));
}

namespace {
void update_person_state(AgentState& s, const b2Body* body, double radius_m, World::Headings headings) {
  s.position = from_b2(body->GetPosition());
  s.velocity = from_b2(body->GetLinearVelocity());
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
  update_person_state(partner_state_, partner_, scenario_.partner.radius_m, headings);
  people_states_.resize(people_.size());
  for (std::size_t i = 0; i < people_.size(); ++i)
    update_person_state(people_states_[i], people_[i], people_radii_m_[i], headings);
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
  return callback.hit;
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
