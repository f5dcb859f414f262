#include "render/framebuffer_capture.hpp"

#include <GL/gl.h>
#include <GL/glcorearb.h>

#include <algorithm>

namespace sfgm::render {

RgbaImage read_bound_pixels(int width, int height) {
  RgbaImage image;
  image.width = width;
  image.height = height;
  const std::size_t row = static_cast<std::size_t>(width) * 4;
  image.pixels.resize(row * static_cast<std::size_t>(height));
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, image.pixels.data());
  // GL's first row is the bottom one.
  for (int y = 0; y < height / 2; ++y) {
    auto* top = image.pixels.data() + row * static_cast<std::size_t>(y);
    auto* bottom = image.pixels.data() + row * static_cast<std::size_t>(height - 1 - y);
    std::swap_ranges(top, top + row, bottom);
  }
  for (std::size_t i = 3; i < image.pixels.size(); i += 4) image.pixels[i] = 255;
  return image;
}

RgbaImage capture_back_buffer(int fb_width, int fb_height) {
  glReadBuffer(GL_BACK);
  return read_bound_pixels(fb_width, fb_height);
}

}  // namespace sfgm::render
