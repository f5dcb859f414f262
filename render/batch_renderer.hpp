#pragma once
// The batched 2D renderer behind the viewport: implements the core's DebugDraw by
// appending triangles to one CPU buffer (lines become thin quads of `line_width_px`, so
// submission order is kept and widths are exact) and circles to a second one, one instance
// each: a square round the circle whose fragment shader fills the disc and strokes its
// outline (render/batch_circles.cpp). flush() uploads both and draws them in submission
// order, one call per run of triangles or of circles. Software rasterisers (Mesa llvmpipe)
// pay per triangle and per draw call, so this keeps the viewport cheap: a crowd's discs and
// proxemic rings are two triangles each, not 20-80.
#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "core/draw/debug_draw.hpp"
#include "render/camera.hpp"

namespace sfgm::render {

class ShaderProgram;

struct RenderStats {
  std::size_t vertices = 0;  // of the triangles
  std::size_t circles = 0;   // drawn as instances (a square each)
  int draw_calls = 0;
  bool from_cache = false;  // flush_cached: the same batch as last time, copied, not drawn
};

class OffscreenTarget;

// What BatchRenderer::flush_cached draws into its copy after the batch: `key` holds the bytes
// that determine what `draw` draws, compared like the vertices.
struct CachedExtra {
  const std::vector<unsigned char>* key = nullptr;
  std::function<void()> draw;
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
  // As flush() over a framebuffer cleared to `background`, through a cache: the batch is
  // drawn into an offscreen copy of the framebuffer, and while the next frames submit the
  // very same vertices for the same camera, the copy's viewport is blitted instead of drawing
  // them again. A software rasteriser pays per triangle, and the scene changes only when a
  // decision is taken, the camera moves or a layer changes (render/batch_cache.cpp).
  // `extra` (optional) is drawn into the copy after the batch (the viewport's labels).
  RenderStats flush_cached(int fb_width, int fb_height, float framebuffer_scale, const Color& background,
                           const CachedExtra& extra = {});

  void segment(const Vec2& a, const Vec2& b, const Color& color) override;
  void polygon(const Vec2* points, int count, const Color& fill, const Color& outline) override;
  void circle(const Vec2& center, double radius_m, const Color& fill, const Color& outline) override;
  void point(const Vec2& p, float size_px, const Color& color) override;

 private:
  struct Vertex {
    float x, y;
    std::uint32_t rgba;
  };
  // One circle drawn by the circle shader: centre and radius in metres, colours packed.
  struct CircleInstance {
    float x, y, radius;
    std::uint32_t fill, outline;
  };
  // Where the batch switches between triangles and circles: how many of each came before.
  struct RunMark {
    std::uint32_t vertices, circles;
  };
  void push(const Vec2& p, std::uint32_t rgba) {
    if (in_circles_) mark_run(false);
    vertices_.push_back({static_cast<float>(p.x()), static_cast<float>(p.y()), rgba});
  }
  void mark_run(bool circles);
  void line(const Vec2& a, const Vec2& b, std::uint32_t rgba);
  int circle_segments(double radius_m) const;
  void tessellated_circle(const Vec2& center, double radius_m, const Color& fill, const Color& outline);
  bool outside_view(const Vec2& center, double reach_m) const;
  void create_circle_pipeline();
  void destroy_circle_pipeline();
  int draw_runs(const std::array<float, 16>& clip);
  void prepare_circles(const std::array<float, 16>& clip);
  void draw_circles(std::uint32_t first, std::uint32_t count);

  std::unique_ptr<ShaderProgram> program_;
  unsigned vao_ = 0, vbo_ = 0;
  std::size_t vbo_capacity_ = 0;
  int clip_uniform_ = -1;
  std::unique_ptr<ShaderProgram> circle_program_;
  unsigned circle_vao_ = 0, circle_vbo_ = 0;
  std::size_t circle_vbo_capacity_ = 0;
  int circle_clip_uniform_ = -1, circle_half_line_uniform_ = -1, circle_margin_uniform_ = -1;
  Camera camera_;
  double half_line_m_ = 0.0125;
  Vec2 view_min_{0, 0}, view_max_{0, 0};  // the viewport in world metres (circles outside are not drawn)
  std::vector<Vertex> vertices_;
  std::vector<CircleInstance> circles_;
  std::vector<RunMark> marks_;
  bool in_circles_ = false;
  // flush_cached: the copy and what was drawn into it.
  struct CacheKey {
    int fb_width = 0, fb_height = 0;
    float framebuffer_scale = 0.0f;
    float viewport[4] = {0, 0, 0, 0};
    float clip[16] = {};
    std::uint32_t background = 0;
    double half_line_m = 0.0;
    bool operator==(const CacheKey& o) const;
  };
  std::unique_ptr<OffscreenTarget> cache_;
  CacheKey cached_key_;
  std::vector<Vertex> cached_vertices_;
  std::vector<CircleInstance> cached_circles_;
  std::vector<RunMark> cached_marks_;
  std::vector<unsigned char> cached_extra_;
  std::vector<Vec2> circle_scratch_;
  std::vector<int> ear_scratch_;
};

// Triangulates a simple polygon (either winding) by ear clipping; appends index triples.
void triangulate_polygon(const Vec2* points, int count, std::vector<int>& triangles);

std::uint32_t pack_color(const Color& c);

}  // namespace sfgm::render
