#pragma once
// What Box2D 2.4.1 accepts, checked the way Box2D sees it: in single precision, against its
// own constants. Debian's Box2D keeps its assertions on, so a shape it would assert on must
// be refused before a World is built (the scenario checks) or built another way (World).
// No Box2D include here: the checks in core/io use it.
#include <vector>

#include "core/base/vec2.hpp"

namespace sfgm {

// b2_linearSlop (0.005 m), as the float Box2D uses.
constexpr float kBox2dLinearSlop_m = 0.005f;

// Whether p and q, rounded to float, are farther apart than Box2D's linear slop, as
// b2ChainShape::CreateChain / CreateLoop assert (b2DistanceSquared(v1, v2) > slop^2 in float),
// with a margin of 0.01 % so that no difference in rounding can cross the line.
bool box2d_points_apart(const Vec2& p, const Vec2& q);

// Whether b2PolygonShape::Set builds these vertices (3 to 8) as they are: no two welded
// (closer than half the slop in float), each one a strict corner of the convex hull, and an
// area above FLT_EPSILON as its centroid computation asserts, all in float with a margin.
// World uses a chain loop for any polygon this refuses.
bool box2d_polygon_as_given(const std::vector<Vec2>& vertices);

// The same float conversion World gives Box2D.
inline float box2d_float(double v) { return static_cast<float>(v); }

}  // namespace sfgm
