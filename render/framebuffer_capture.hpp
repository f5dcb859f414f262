#pragma once
// Reads the current framebuffer (the back buffer, before the swap) into an RGBA image
// with the first row at the top.
#include <cstdint>
#include <vector>

namespace sfgm::render {

struct RgbaImage {
  int width = 0, height = 0;
  std::vector<std::uint8_t> pixels;  // width * height * 4, top row first
};

// The bound read framebuffer's current read buffer, top row first, alpha forced opaque.
RgbaImage read_bound_pixels(int width, int height);
RgbaImage capture_back_buffer(int fb_width, int fb_height);  // the window's back buffer

}  // namespace sfgm::render
