// BatchRenderer::flush_cached: the scene drawn once into an offscreen copy of the framebuffer
// and blitted from there while the batch stays the same. The key is the exact input of the
// draw (every vertex byte, the clip matrix, the viewport, the sizes, the background), so a
// change of anything drawn redraws it: nothing has to remember to invalidate the cache.
#include <GL/gl.h>
#include <GL/glcorearb.h>

#include <algorithm>
#include <cstring>

#include "render/batch_renderer.hpp"
#include "render/offscreen_target.hpp"

namespace sfgm::render {

bool BatchRenderer::CacheKey::operator==(const CacheKey& o) const {
  return fb_width == o.fb_width && fb_height == o.fb_height && framebuffer_scale == o.framebuffer_scale &&
         std::equal(std::begin(viewport), std::end(viewport), std::begin(o.viewport)) &&
         std::equal(std::begin(clip), std::end(clip), std::begin(o.clip)) && background == o.background &&
         half_line_m == o.half_line_m;
}

RenderStats BatchRenderer::flush_cached(int fb_width, int fb_height, float framebuffer_scale, const Color& background,
                                        const CachedExtra& extra) {
  if (fb_width <= 0 || fb_height <= 0) return {};
  const ScreenRect& vp = camera_.viewport();
  const float s = framebuffer_scale;
  CacheKey key;
  key.fb_width = fb_width;
  key.fb_height = fb_height;
  key.framebuffer_scale = s;
  key.viewport[0] = vp.x, key.viewport[1] = vp.y, key.viewport[2] = vp.width, key.viewport[3] = vp.height;
  const auto clip = camera_.clip_from_world(static_cast<float>(fb_width) / s, static_cast<float>(fb_height) / s);
  std::copy(clip.begin(), clip.end(), std::begin(key.clip));
  key.background = pack_color(background);
  key.half_line_m = half_line_m_;
  static const std::vector<unsigned char> kNoExtra;
  const std::vector<unsigned char>& extra_key = extra.key != nullptr ? *extra.key : kNoExtra;
  auto same_bytes = [](const auto& a, const auto& b) {
    return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(a[0])) == 0);
  };
  const bool same = cache_ && key == cached_key_ && same_bytes(vertices_, cached_vertices_) &&
                    same_bytes(circles_, cached_circles_) && same_bytes(marks_, cached_marks_) &&
                    extra_key == cached_extra_;
  GLint window = 0;
  glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &window);
  RenderStats stats;
  if (same) {
    stats.vertices = vertices_.size();
    stats.circles = circles_.size();
    stats.from_cache = true;
  } else {
    if (!cache_ || cache_->width() != fb_width || cache_->height() != fb_height)
      cache_ = std::make_unique<OffscreenTarget>(fb_width, fb_height);
    cache_->bind();
    glClearColor(background.r, background.g, background.b, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    stats = flush(fb_width, fb_height, framebuffer_scale);
    if (extra.draw) extra.draw();
    glBindFramebuffer(GL_FRAMEBUFFER, static_cast<GLuint>(window));
    cached_key_ = key;
    cached_vertices_ = vertices_;
    cached_circles_ = circles_;
    cached_marks_ = marks_;
    cached_extra_ = extra_key;
  }
  // The viewport's rectangle in framebuffer pixels, from the bottom left (as the scissor).
  const int x = static_cast<int>(vp.x * s);
  const int y = static_cast<int>(static_cast<float>(fb_height) - (vp.y + vp.height) * s);
  cache_->blit_to(static_cast<unsigned>(window), x, y, static_cast<int>(vp.width * s), static_cast<int>(vp.height * s));
  glViewport(0, 0, fb_width, fb_height);
  return stats;
}

}  // namespace sfgm::render
