#pragma once
// An offscreen framebuffer (a GL framebuffer object with one RGBA8 colour buffer) of a fixed
// size: the replay export draws its frames here, so they neither depend on nor disturb what
// the window shows, and a resized window does not change a video half-way. Needs the GL
// context current; RAII.
#include "render/framebuffer_capture.hpp"

namespace sfgm::render {

class OffscreenTarget {
 public:
  OffscreenTarget(int width, int height);  // throws std::runtime_error if GL refuses it
  ~OffscreenTarget();
  OffscreenTarget(const OffscreenTarget&) = delete;
  OffscreenTarget& operator=(const OffscreenTarget&) = delete;

  int width() const { return width_; }
  int height() const { return height_; }
  void bind() const;          // draw here (and set the GL viewport to the whole target)
  static void bind_window();  // back to the window's framebuffer
  RgbaImage read() const;     // the target's pixels, top row first (bound or not)
  // Copies the rectangle (x, y from the bottom left, in pixels) to the same place of the
  // framebuffer `draw_framebuffer` (0: the window's).
  void blit_to(unsigned draw_framebuffer, int x, int y, int width, int height) const;

 private:
  int width_, height_;
  unsigned framebuffer_ = 0, colour_ = 0;
};

}  // namespace sfgm::render
