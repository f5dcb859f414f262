#include "render/batch_renderer.hpp"

#include <GL/gl.h>
#include <GL/glcorearb.h>

#include <algorithm>
#include <cmath>

#include "render/gl_shader.hpp"
#include "render/offscreen_target.hpp"

namespace sfgm::render {
namespace {

constexpr const char* kVertexShader = R"(#version 330 core
layout(location = 0) in vec2 world_position;
layout(location = 1) in vec4 vertex_color;
uniform mat4 clip_from_world;
out vec4 color;
void main() {
  gl_Position = clip_from_world * vec4(world_position, 0.0, 1.0);
  color = vertex_color;
}
)";

constexpr const char* kFragmentShader = R"(#version 330 core
in vec4 color;
out vec4 frag_color;
void main() { frag_color = color; }
)";

std::uint8_t to_byte(float v) { return static_cast<std::uint8_t>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f)); }

double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

bool point_in_triangle(const Vec2& p, const Vec2& a, const Vec2& b, const Vec2& c) {
  const double d1 = cross(b - a, p - a), d2 = cross(c - b, p - b), d3 = cross(a - c, p - c);
  const bool has_neg = d1 < 0 || d2 < 0 || d3 < 0;
  const bool has_pos = d1 > 0 || d2 > 0 || d3 > 0;
  return !(has_neg && has_pos);
}

}  // namespace

std::uint32_t pack_color(const Color& c) {
  // Little-endian RGBA bytes, read by GL as GL_UNSIGNED_BYTE x4, normalised.
  return static_cast<std::uint32_t>(to_byte(c.r)) | (static_cast<std::uint32_t>(to_byte(c.g)) << 8) |
         (static_cast<std::uint32_t>(to_byte(c.b)) << 16) | (static_cast<std::uint32_t>(to_byte(c.a)) << 24);
}

void triangulate_polygon(const Vec2* points, int count, std::vector<int>& triangles) {
  if (count < 3) return;
  std::vector<int> remaining(static_cast<std::size_t>(count));
  for (int i = 0; i < count; ++i) remaining[static_cast<std::size_t>(i)] = i;
  double area2 = 0.0;
  for (int i = 0; i < count; ++i) area2 += cross(points[i], points[(i + 1) % count]);
  const double orientation = area2 >= 0.0 ? 1.0 : -1.0;
  int guard = 2 * count * count;
  while (remaining.size() > 3 && guard-- > 0) {
    bool clipped = false;
    const std::size_t n = remaining.size();
    for (std::size_t i = 0; i < n; ++i) {
      const int ia = remaining[(i + n - 1) % n], ib = remaining[i], ic = remaining[(i + 1) % n];
      const Vec2 &a = points[ia], &b = points[ib], &c = points[ic];
      if (orientation * cross(b - a, c - b) <= 0.0) continue;  // reflex or degenerate
      bool contains = false;
      for (std::size_t j = 0; j < n && !contains; ++j) {
        const int k = remaining[j];
        if (k == ia || k == ib || k == ic) continue;
        contains = point_in_triangle(points[k], a, b, c);
      }
      if (contains) continue;
      triangles.insert(triangles.end(), {ia, ib, ic});
      remaining.erase(remaining.begin() + static_cast<std::ptrdiff_t>(i));
      clipped = true;
      break;
    }
    if (!clipped) break;  // not simple: fall back to a fan over what is left
  }
  for (std::size_t i = 1; i + 1 < remaining.size(); ++i)
    triangles.insert(triangles.end(), {remaining[0], remaining[i], remaining[i + 1]});
}

BatchRenderer::BatchRenderer() : program_(std::make_unique<ShaderProgram>(kVertexShader, kFragmentShader)) {
  clip_uniform_ = program_->uniform("clip_from_world");
  glGenVertexArrays(1, &vao_);
  glGenBuffers(1, &vbo_);
  glBindVertexArray(vao_);
  glBindBuffer(GL_ARRAY_BUFFER, vbo_);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, sizeof(Vertex), nullptr);
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 4, GL_UNSIGNED_BYTE, GL_TRUE, sizeof(Vertex),
                        reinterpret_cast<const void*>(offsetof(Vertex, rgba)));
  glBindVertexArray(0);
  vertices_.reserve(1 << 16);
  create_circle_pipeline();
}

BatchRenderer::~BatchRenderer() {
  destroy_circle_pipeline();
  glDeleteBuffers(1, &vbo_);
  glDeleteVertexArrays(1, &vao_);
}

void BatchRenderer::begin(const Camera& camera, float line_width_px) {
  camera_ = camera;
  half_line_m_ = 0.5 * static_cast<double>(line_width_px) / camera.pixels_per_m();
  const ScreenRect& vp = camera.viewport();
  view_min_ = camera.screen_to_world({vp.x, vp.y + vp.height});
  view_max_ = camera.screen_to_world({vp.x + vp.width, vp.y});
  vertices_.clear();
  circles_.clear();
  marks_.clear();
  in_circles_ = false;
}

void BatchRenderer::mark_run(bool circles) {
  marks_.push_back({static_cast<std::uint32_t>(vertices_.size()), static_cast<std::uint32_t>(circles_.size())});
  in_circles_ = circles;
}

void BatchRenderer::line(const Vec2& a, const Vec2& b, std::uint32_t rgba) {
  const Vec2 d = b - a;
  const double length = d.norm();
  if (length <= 0.0) return;
  // A quad one line-width wide, extended by half a width at each end so joints close.
  const Vec2 u = d * (half_line_m_ / length);
  const Vec2 n(-u.y(), u.x());
  const Vec2 p0 = a - u + n, p1 = a - u - n, p2 = b + u - n, p3 = b + u + n;
  push(p0, rgba);
  push(p1, rgba);
  push(p2, rgba);
  push(p0, rgba);
  push(p2, rgba);
  push(p3, rgba);
}

void BatchRenderer::segment(const Vec2& a, const Vec2& b, const Color& color) {
  if (color.a <= 0.0f) return;
  line(a, b, pack_color(color));
}

void BatchRenderer::polygon(const Vec2* points, int count, const Color& fill, const Color& outline) {
  if (count < 2) return;
  if (fill.a > 0.0f && count >= 3) {
    const std::uint32_t c = pack_color(fill);
    ear_scratch_.clear();
    triangulate_polygon(points, count, ear_scratch_);
    for (int index : ear_scratch_) push(points[index], c);
  }
  if (outline.a > 0.0f) {
    const std::uint32_t c = pack_color(outline);
    for (int i = 0; i < count; ++i) line(points[i], points[(i + 1) % count], c);
  }
}

int BatchRenderer::circle_segments(double radius_m) const {
  const double radius_px = radius_m * camera_.pixels_per_m();
  // A circle under 12 px (a crowd seen whole: 400 walkers and their zones) gets as few sides
  // as keep each chord within half a pixel of the arc, r (1 - cos(pi / n)) <= 0.5, at least 6:
  // the rasteriser pays per triangle.
  if (radius_px < 12.0) {
    const double sides = radius_px > 0.5 ? kPi / std::acos(1.0 - 0.5 / radius_px) : 6.0;
    return std::clamp(static_cast<int>(std::ceil(sides)), 6, 12);
  }
  return std::clamp(static_cast<int>(std::ceil(radius_px * 0.4)), 12, 64);
}

void BatchRenderer::tessellated_circle(const Vec2& center, double radius_m, const Color& fill, const Color& outline) {
  const int n = circle_segments(radius_m);
  const double step = 2.0 * kPi / n;
  circle_scratch_.clear();
  for (int i = 0; i <= n; ++i) circle_scratch_.push_back(center + radius_m * unit_from_angle(step * i));
  if (fill.a > 0.0f) {
    const std::uint32_t c = pack_color(fill);
    for (int i = 0; i < n; ++i) {
      push(center, c);
      push(circle_scratch_[static_cast<std::size_t>(i)], c);
      push(circle_scratch_[static_cast<std::size_t>(i + 1)], c);
    }
  }
  if (outline.a > 0.0f) {
    const std::uint32_t c = pack_color(outline);
    for (int i = 0; i < n; ++i)
      line(circle_scratch_[static_cast<std::size_t>(i)], circle_scratch_[static_cast<std::size_t>(i + 1)], c);
  }
}

void BatchRenderer::point(const Vec2& p, float size_px, const Color& color) {
  if (color.a <= 0.0f) return;
  const double h = 0.5 * size_px / camera_.pixels_per_m();
  const std::uint32_t c = pack_color(color);
  const Vec2 a(p.x() - h, p.y() - h), b(p.x() + h, p.y() - h), cc(p.x() + h, p.y() + h), d(p.x() - h, p.y() + h);
  for (const Vec2* v : {&a, &b, &cc, &a, &cc, &d}) push(*v, c);
}

RenderStats BatchRenderer::flush(int fb_width, int fb_height, float framebuffer_scale) {
  RenderStats stats;
  stats.vertices = vertices_.size();
  stats.circles = circles_.size();
  if ((vertices_.empty() && circles_.empty()) || fb_width <= 0 || fb_height <= 0) return stats;
  const ScreenRect& vp = camera_.viewport();
  // The camera works in window pixels; the framebuffer may be larger on HiDPI screens.
  const float s = framebuffer_scale;
  glEnable(GL_SCISSOR_TEST);
  glScissor(static_cast<GLint>(vp.x * s), static_cast<GLint>(static_cast<float>(fb_height) - (vp.y + vp.height) * s),
            static_cast<GLsizei>(vp.width * s), static_cast<GLsizei>(vp.height * s));
  glViewport(0, 0, fb_width, fb_height);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_CULL_FACE);
  const auto clip = camera_.clip_from_world(static_cast<float>(fb_width) / s, static_cast<float>(fb_height) / s);
  stats.draw_calls = draw_runs(clip);
  glBindVertexArray(0);
  glUseProgram(0);
  glDisable(GL_SCISSOR_TEST);
  return stats;
}

// Each run of triangles or circles in the order submitted: one draw call each.
int BatchRenderer::draw_runs(const std::array<float, 16>& clip) {
  glUseProgram(program_->id());
  glUniformMatrix4fv(clip_uniform_, 1, GL_FALSE, clip.data());
  glBindVertexArray(vao_);
  glBindBuffer(GL_ARRAY_BUFFER, vbo_);
  const std::size_t bytes = vertices_.size() * sizeof(Vertex);
  if (bytes > vbo_capacity_) {
    vbo_capacity_ = std::max(bytes, 2 * vbo_capacity_);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vbo_capacity_), nullptr, GL_STREAM_DRAW);
  }
  if (bytes > 0) glBufferSubData(GL_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(bytes), vertices_.data());
  if (!circles_.empty()) prepare_circles(clip);
  int calls = 0;
  RunMark from{0, 0};
  for (std::size_t i = 0; i <= marks_.size(); ++i) {
    const RunMark to = i < marks_.size() ? marks_[i]
                                         : RunMark{static_cast<std::uint32_t>(vertices_.size()),
                                                   static_cast<std::uint32_t>(circles_.size())};
    if (to.vertices > from.vertices) {
      glUseProgram(program_->id());
      glBindVertexArray(vao_);
      glDrawArrays(GL_TRIANGLES, static_cast<GLint>(from.vertices), static_cast<GLsizei>(to.vertices - from.vertices));
      ++calls;
    }
    if (to.circles > from.circles) {
      draw_circles(from.circles, to.circles - from.circles);
      ++calls;
    }
    from = to;
  }
  return calls;
}

}  // namespace sfgm::render
