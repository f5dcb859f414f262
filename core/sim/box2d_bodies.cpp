#include "core/sim/box2d_bodies.hpp"

#include <cmath>
#include <variant>

#include "core/sim/box2d_exact.hpp"
#include "core/sim/obstacle_geometry.hpp"

namespace sfgm {
namespace {

constexpr double kWalkerMass_kg = 70.0;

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

}  // namespace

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

b2Body* add_walker_body(b2World& physics, const Vec2& start, double radius_m, BodyKind kind, int index,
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
  fixture.density = static_cast<float>(kWalkerMass_kg / (kPi * radius_m * radius_m));
  fixture.friction = 0.3f;
  fixture.userData = tag_body(tags, kind, index);
  body->CreateFixture(&fixture);
  return body;
}

Box2dHit closest_box2d_hit(const b2World& physics, const b2Vec2& p1, const b2Vec2& p2) {
  struct Closest : b2RayCastCallback {
    Box2dHit hit;
    float ReportFixture(b2Fixture* fixture, const b2Vec2&, const b2Vec2&, float hit_fraction) override {
      const HitKind k = hit_kind_of_tag(tag_of(fixture));
      if (k == HitKind::none) return -1.0f;  // the robot's own body
      hit = {hit_fraction, k};
      return hit_fraction;
    }
  } closest;
  physics.RayCast(&closest, p1, p2);
  return closest.hit;
}

}  // namespace sfgm
