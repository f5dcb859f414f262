#pragma once
// Drawing callbacks, after Box2D's b2Draw: the core describes a scene in primitives; the
// studio's renderer (render/) implements them with batched OpenGL. No GL here.
#include <cstdint>

#include "core/sim/trajectory.hpp"

namespace sfgm {

struct Color {
  float r = 1, g = 1, b = 1, a = 1;
};

class DebugDraw {
 public:
  virtual ~DebugDraw() = default;
  virtual void segment(const Vec2& a, const Vec2& b, const Color& color) = 0;
  virtual void polygon(const Vec2* points, int count, const Color& fill, const Color& outline) = 0;
  virtual void circle(const Vec2& center, double radius_m, const Color& fill, const Color& outline) = 0;
  virtual void point(const Vec2& p, float size_px, const Color& color) = 0;
};

}  // namespace sfgm
