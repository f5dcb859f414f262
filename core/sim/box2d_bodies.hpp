#pragma once
// The Box2D bodies of a scenario's rigid things: the static obstacles, the P3DX and the
// partner's disc, each tagged with the BodyRef the contacts and the LRF report. World builds
// its world of them; the naive program of `sfgm bench` (naive_world.hpp) adds the people as
// discs too. Box2D's header is included here, so only sources of core/sim include this.
#include <box2d/box2d.h>

#include <memory>
#include <vector>

#include "core/base/scenario.hpp"
#include "core/model/lrf.hpp"
#include "core/sim/agents.hpp"
#include "core/sim/robot_spec.hpp"

namespace sfgm {

inline b2Vec2 to_b2(const Vec2& v) { return {static_cast<float>(v.x()), static_cast<float>(v.y())}; }
inline Vec2 from_b2(const b2Vec2& v) { return {v.x, v.y}; }

// The BodyRef a fixture was tagged with (null for none).
const BodyRef* tag_of(const b2Fixture* fixture);
// What a beam sees of a body so tagged (none for the robot itself).
HitKind hit_kind_of_tag(const BodyRef* tag);

// The fixture user data naming a body: a BodyRef that `tags` owns.
b2FixtureUserData tag_body(std::vector<std::unique_ptr<BodyRef>>& tags, BodyKind kind, int index);

// A static obstacle's body: one shape where Box2D has one that is the obstacle as given, else
// edges or a chain.
b2Body* add_obstacle_body(b2World& physics, const Obstacle& obstacle, std::vector<std::unique_ptr<BodyRef>>& tags,
                          int index);
// The P3DX's box, its mass spread over its footprint.
b2Body* add_robot_body(b2World& physics, const Pose& start, const RobotSpec& spec,
                       std::vector<std::unique_ptr<BodyRef>>& tags);
// A walker of 70 kg (the partner; the naive program's people): a disc that does not rotate.
b2Body* add_walker_body(b2World& physics, const Vec2& start, double radius_m, BodyKind kind, int index,
                        std::vector<std::unique_ptr<BodyRef>>& tags);

// The closest hit of one b2World::RayCast from p1 to p2, the robot's own body ignored: its
// fraction of the segment (1 for none) and what it is. The reference scans cast their beams so.
struct Box2dHit {
  float fraction = 1.0f;
  HitKind kind = HitKind::none;
};
Box2dHit closest_box2d_hit(const b2World& physics, const b2Vec2& p1, const b2Vec2& p2);

}  // namespace sfgm
