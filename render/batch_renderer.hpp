#pragma once
// The batched 2D renderer behind the viewport: implements the core's DebugDraw by
// appending triangles to one CPU buffer (lines become thin quads of `line_width_px`, so
// submission order is kept and widths are exact); flush() uploads it as one VBO and draws
// it with one call. Software rasterisers (Mesa llvmpipe) pay per draw call and per state
// change, so this keeps the viewport cheap.
#include <cstdint>
#include <memory>
#include <vector>

#include "core/draw/debug_draw.hpp"
#include "render/camera.hpp"

namespace sfgm::render {

class ShaderProgram;

struct RenderStats {
  std::size_t vertices = 0;
  int draw_calls = 0;
};

class BatchRenderer final : public DebugDraw {
 public:
  BatchRenderer();  // needs a current GL 3.3 core context
  ~BatchRenderer() override;
  BatchRenderer(const BatchRenderer&) = delete;
  BatchRenderer& operator=(const BatchRenderer&) = delete;

  // Starts a frame for this camera (circle tessellation and point sizes follow its zoom).
  void begin(const Camera& camera, float line_width_px = 1.0f);
  // Draws everything submitted since begin() into the current framebuffer
  // (`fb_width` x `fb_height` pixels), clipped to the camera's viewport.
  RenderStats flush(int fb_width, int fb_height, float framebuffer_scale = 1.0f);

  void segment(const Vec2& a, const Vec2& b, const Color& color) override;
  void polygon(const Vec2* points, int count, const Color& fill, const Color& outline) override;
  void circle(const Vec2& center, double radius_m, const Color& fill, const Color& outline) override;
  void point(const Vec2& p, float size_px, const Color& color) override;

 private:
  struct Vertex {
    float x, y;
    std::uint32_t rgba;
  };
  void push(const Vec2& p, std::uint32_t rgba) {
    vertices_.push_back({static_cast<float>(p.x()), static_cast<float>(p.y()), rgba});
  }
  void line(const Vec2& a, const Vec2& b, std::uint32_t rgba);
  int circle_segments(double radius_m) const;

  std::unique_ptr<ShaderProgram> program_;
  unsigned vao_ = 0, vbo_ = 0;
  std::size_t vbo_capacity_ = 0;
  int clip_uniform_ = -1;
  Camera camera_;
  double half_line_m_ = 0.0125;
  std::vector<Vertex> vertices_;
  std::vector<Vec2> circle_scratch_;
  std::vector<int> ear_scratch_;
};

// Triangulates a simple polygon (either winding) by ear clipping; appends index triples.
void triangulate_polygon(const Vec2* points, int count, std::vector<int>& triangles);

std::uint32_t pack_color(const Color& c);

}  // namespace sfgm::render
