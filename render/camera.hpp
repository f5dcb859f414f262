#pragma once
// A 2D orthographic camera: a world-space centre, a zoom in pixels per metre and the
// viewport it maps onto. Screen coordinates have their origin top-left, y down (as
// ImGui and GLFW); world coordinates are metres, y up.
#include <array>

#include "core/base/scenario.hpp"
#include "core/base/vec2.hpp"

namespace sfgm::render {

struct ScreenRect {
  float x = 0, y = 0, width = 1, height = 1;  // pixels, top-left origin
};

class Camera {
 public:
  void set_viewport(const ScreenRect& viewport) { viewport_ = viewport; }
  const ScreenRect& viewport() const { return viewport_; }

  Vec2 center() const { return center_; }
  double pixels_per_m() const { return pixels_per_m_; }
  void set(const Vec2& center, double pixels_per_m);

  Vec2 world_to_screen(const Vec2& world) const;
  Vec2 screen_to_world(const Vec2& screen) const;

  void pan_pixels(double dx_px, double dy_px);
  // Zooms by `factor`, keeping the world point under `screen_px` where it is.
  void zoom_at(const Vec2& screen_px, double factor);
  // Shows the whole rectangle with a margin of `margin_fraction` on each side.
  void fit(const Bounds& bounds, double margin_fraction = 0.05);

  // Column-major 4x4 matrix from world metres to GL clip space, for a framebuffer of
  // `fb_width` x `fb_height` pixels (the viewport is placed where it is on screen).
  std::array<float, 16> clip_from_world(float fb_width, float fb_height) const;

  static constexpr double kMinPixelsPerM = 2.0;
  static constexpr double kMaxPixelsPerM = 2000.0;

 private:
  ScreenRect viewport_;
  Vec2 center_{0, 0};
  double pixels_per_m_ = 40.0;
};

}  // namespace sfgm::render
