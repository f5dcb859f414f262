#pragma once
// Export: screenshots as PNG (stb_image_write), a replay as an animated GIF (libcgif,
// frames quantised to a fixed 6x7x6 colour cube) and a trajectory as CSV.
#include <cstdint>
#include <filesystem>
#include <string>

#include "core/sim/trajectory.hpp"
#include "render/framebuffer_capture.hpp"

struct st_gif;

namespace sfgm::studio {

bool write_png(const std::filesystem::path& file, const render::RgbaImage& image);

class GifWriter {
 public:
  GifWriter(const std::filesystem::path& file, int width, int height);  // throws on failure
  ~GifWriter();
  GifWriter(const GifWriter&) = delete;
  GifWriter& operator=(const GifWriter&) = delete;
  void add_frame(const render::RgbaImage& image, int delay_centiseconds);
  bool close();  // false when writing failed

 private:
  st_gif* gif_ = nullptr;
  int width_, height_;
  std::vector<std::uint8_t> indices_;
};

// One row per frame: time, robot, partner, features, forces, reward, parameters.
void write_trajectory_csv(const Trajectory& t, const std::filesystem::path& file);

}  // namespace sfgm::studio
