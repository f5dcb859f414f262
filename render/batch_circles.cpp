// BatchRenderer's circles: each one instance of a square round it, whose fragment shader fills
// the disc and strokes the outline by the distance from the centre. Software rasterisers
// (Mesa llvmpipe) pay per triangle much more than per pixel, and a crowd is mostly circles:
// 400 walkers' discs and three proxemic rings each were some 110,000 vertices of triangle fans
// and outline quads; as instances they are 1,600 squares. A circle too large on screen is
// still tessellated, since its square's pixels would then cost more than its triangles.
#include <GL/gl.h>
#include <GL/glcorearb.h>

#include <cstddef>

#include "render/batch_renderer.hpp"
#include "render/gl_shader.hpp"

namespace sfgm::render {
namespace {

// Corner k of the square (a triangle strip of 4) from gl_VertexID: no per-vertex buffer.
constexpr const char* kCircleVertexShader = R"(#version 330 core
layout(location = 0) in vec3 centre_radius;
layout(location = 1) in vec4 fill_colour;
layout(location = 2) in vec4 outline_colour;
uniform mat4 clip_from_world;
uniform float half_line;
uniform float margin;
out vec2 local;
flat out float radius;
flat out vec4 fill;
flat out vec4 outline;
void main() {
  vec2 corner = vec2((gl_VertexID & 1) != 0 ? 1.0 : -1.0, (gl_VertexID & 2) != 0 ? 1.0 : -1.0);
  float reach = centre_radius.z + (outline_colour.a > 0.0 ? half_line : 0.0) + margin;
  local = corner * reach;
  radius = centre_radius.z;
  fill = fill_colour;
  outline = outline_colour;
  gl_Position = clip_from_world * vec4(centre_radius.xy + local, 0.0, 1.0);
}
)";

// As the triangles drew it: the disc filled, then the outline (a line's width, centred on the
// circle) blended over it; both in one fragment, so where they meet the result is the two
// blends in a row.
constexpr const char* kCircleFragmentShader = R"(#version 330 core
in vec2 local;
flat in float radius;
flat in vec4 fill;
flat in vec4 outline;
uniform float half_line;
out vec4 frag_color;
void main() {
  float d = length(local);
  bool in_fill = fill.a > 0.0 && d <= radius;
  bool in_line = outline.a > 0.0 && abs(d - radius) <= half_line;
  if (!in_fill && !in_line) discard;
  if (!in_line) {
    frag_color = fill;
  } else if (!in_fill) {
    frag_color = outline;
  } else {
    float a = outline.a + fill.a * (1.0 - outline.a);
    frag_color = vec4((outline.rgb * outline.a + fill.rgb * fill.a * (1.0 - outline.a)) / a, a);
  }
}
)";

// Above these radii on screen a circle's square costs more in pixels than its triangles would.
// llvmpipe, measured on the 400-walker plaza: about 0.37 us of processor time per triangle and
// 4.4 ns per pixel of the square (most of them discarded), so one triangle is worth some 85
// pixels. A filled disc of r px tessellated is about 1.2 r triangles (fan and outline) and
// covers pi r^2 pixels anyway, its square 4 r^2: the square wins up to some 100 px. A ring alone
// is 0.8 r triangles against 4 r^2 mostly empty pixels: the square wins only up to some 16 px.
constexpr double kInstancedDiscMaxPx = 96.0;
constexpr double kInstancedRingMaxPx = 16.0;

}  // namespace

void BatchRenderer::create_circle_pipeline() {
  circle_program_ = std::make_unique<ShaderProgram>(kCircleVertexShader, kCircleFragmentShader);
  circle_clip_uniform_ = circle_program_->uniform("clip_from_world");
  circle_half_line_uniform_ = circle_program_->uniform("half_line");
  circle_margin_uniform_ = circle_program_->uniform("margin");
  glGenVertexArrays(1, &circle_vao_);
  glGenBuffers(1, &circle_vbo_);
}

void BatchRenderer::destroy_circle_pipeline() {
  glDeleteBuffers(1, &circle_vbo_);
  glDeleteVertexArrays(1, &circle_vao_);
}

bool BatchRenderer::outside_view(const Vec2& center, double reach_m) const {
  return center.x() + reach_m < view_min_.x() || center.x() - reach_m > view_max_.x() ||
         center.y() + reach_m < view_min_.y() || center.y() - reach_m > view_max_.y();
}

void BatchRenderer::circle(const Vec2& center, double radius_m, const Color& fill, const Color& outline) {
  if (fill.a <= 0.0f && outline.a <= 0.0f) return;
  // Off the viewport it would be clipped whole anyway (the scissor is the viewport).
  if (outside_view(center, radius_m + 2.0 * half_line_m_)) return;
  if (radius_m * camera_.pixels_per_m() > (fill.a > 0.0f ? kInstancedDiscMaxPx : kInstancedRingMaxPx)) {
    tessellated_circle(center, radius_m, fill, outline);
    return;
  }
  if (!in_circles_) mark_run(true);
  circles_.push_back({static_cast<float>(center.x()), static_cast<float>(center.y()), static_cast<float>(radius_m),
                      fill.a > 0.0f ? pack_color(fill) : 0u, outline.a > 0.0f ? pack_color(outline) : 0u});
}

void BatchRenderer::prepare_circles(const std::array<float, 16>& clip) {
  glUseProgram(circle_program_->id());
  glUniformMatrix4fv(circle_clip_uniform_, 1, GL_FALSE, clip.data());
  glUniform1f(circle_half_line_uniform_, static_cast<float>(half_line_m_));
  // A pixel of margin round the outline, so the square holds every pixel centre it covers.
  glUniform1f(circle_margin_uniform_, static_cast<float>(1.0 / camera_.pixels_per_m()));
  glBindVertexArray(circle_vao_);
  glBindBuffer(GL_ARRAY_BUFFER, circle_vbo_);
  const std::size_t bytes = circles_.size() * sizeof(CircleInstance);
  if (bytes > circle_vbo_capacity_) {
    circle_vbo_capacity_ = std::max(bytes, 2 * circle_vbo_capacity_);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(circle_vbo_capacity_), nullptr, GL_STREAM_DRAW);
  }
  glBufferSubData(GL_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(bytes), circles_.data());
  for (GLuint attribute = 0; attribute < 3; ++attribute) {
    glEnableVertexAttribArray(attribute);
    glVertexAttribDivisor(attribute, 1);
  }
}

void BatchRenderer::draw_circles(std::uint32_t first, std::uint32_t count) {
  glUseProgram(circle_program_->id());
  glBindVertexArray(circle_vao_);
  glBindBuffer(GL_ARRAY_BUFFER, circle_vbo_);
  // GL 3.3 has no base instance: the run's first instance is where the attributes start.
  const std::size_t base = static_cast<std::size_t>(first) * sizeof(CircleInstance);
  const auto at = [base](std::size_t offset) { return reinterpret_cast<const void*>(base + offset); };
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(CircleInstance), at(offsetof(CircleInstance, x)));
  glVertexAttribPointer(1, 4, GL_UNSIGNED_BYTE, GL_TRUE, sizeof(CircleInstance), at(offsetof(CircleInstance, fill)));
  glVertexAttribPointer(2, 4, GL_UNSIGNED_BYTE, GL_TRUE, sizeof(CircleInstance), at(offsetof(CircleInstance, outline)));
  glDrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, static_cast<GLsizei>(count));
}

}  // namespace sfgm::render
