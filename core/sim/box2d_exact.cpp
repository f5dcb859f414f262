// The Box2D 2.4.1 preconditions of box2d_exact.hpp, replayed in float.
#include "core/sim/box2d_exact.hpp"

#include <cfloat>
#include <cmath>
#include <cstddef>

namespace sfgm {
namespace {

struct F2 {
  float x, y;
};

F2 to_f2(const Vec2& v) { return {box2d_float(v.x()), box2d_float(v.y())}; }

// b2DistanceSquared: the float difference, then the sum of squares.
float distance_squared(F2 a, F2 b) {
  const float dx = a.x - b.x, dy = a.y - b.y;
  const float sx = dx * dx, sy = dy * dy;
  return sx + sy;
}

constexpr float kMargin = 1.0001f;

}  // namespace

bool box2d_points_apart(const Vec2& p, const Vec2& q) {
  const float slop_squared = kBox2dLinearSlop_m * kBox2dLinearSlop_m;
  return distance_squared(to_f2(p), to_f2(q)) > slop_squared * kMargin;
}

bool box2d_polygon_as_given(const std::vector<Vec2>& vertices) {
  const std::size_t n = vertices.size();
  if (n < 3 || n > 8) return false;
  std::vector<F2> v;
  for (const Vec2& p : vertices) v.push_back(to_f2(p));
  const float weld = 0.5f * kBox2dLinearSlop_m;
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (!(distance_squared(v[i], v[j]) >= weld * weld * kMargin)) return false;
  // A strict turn at every corner, all the same way: then the gift wrapping keeps every
  // vertex (it drops collinear ones, and a reflex one is no hull corner).
  int sign = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const F2 a = v[i], b = v[(i + 1) % n], c = v[(i + 2) % n];
    const float ex = b.x - a.x, ey = b.y - a.y, fx = c.x - b.x, fy = c.y - b.y;
    const float cross = ex * fy - ey * fx;
    const float lengths = std::sqrt((ex * ex + ey * ey) * (fx * fx + fy * fy));
    if (!(std::fabs(cross) > 1e-4f * lengths)) return false;
    const int s = cross > 0.0f ? 1 : -1;
    if (sign != 0 && s != sign) return false;
    sign = s;
  }
  // ComputeCentroid's area: triangles fanned from the first vertex, relative to it.
  float area = 0.0f;
  for (std::size_t i = 1; i + 1 < n; ++i) {
    const float e1x = v[i].x - v[0].x, e1y = v[i].y - v[0].y;
    const float e2x = v[i + 1].x - v[0].x, e2y = v[i + 1].y - v[0].y;
    area += 0.5f * (e1x * e2y - e1y * e2x);
  }
  return std::fabs(area) > 2.0f * FLT_EPSILON;
}

}  // namespace sfgm
