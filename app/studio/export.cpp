#include "app/studio/export.hpp"

#include <cgif.h>
#include <stb_image_write.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <stdexcept>

#include "core/draw/scene_draw.hpp"
#include "core/io/atomic_file.hpp"

namespace sfgm::studio {
namespace {

// A frame's palette: the 256 most frequent colours at 5 bits per channel (each the mean of
// the pixels in its bin), so the background, the obstacles and the translucent zones, which
// cover most pixels, keep their colours exactly instead of snapping to a fixed colour cube
// (which turned the dark background purple and banded the zones).
struct FramePalette {
  std::array<std::uint8_t, 256 * 3> rgb{};
  int count = 0;
  std::vector<std::uint8_t> index_of_bin;  // 32768 bins -> palette entry
};

int bin_of(const std::uint8_t* p) { return ((p[0] >> 3) << 10) | ((p[1] >> 3) << 5) | (p[2] >> 3); }

FramePalette frame_palette(const render::RgbaImage& image) {
  const std::size_t n = static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height);
  std::vector<std::uint32_t> count(32768, 0);
  std::vector<std::array<std::uint64_t, 3>> sum(32768, {0, 0, 0});
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint8_t* p = &image.pixels[4 * i];
    const int b = bin_of(p);
    ++count[static_cast<std::size_t>(b)];
    for (int c = 0; c < 3; ++c) sum[static_cast<std::size_t>(b)][static_cast<std::size_t>(c)] += p[c];
  }
  std::vector<int> bins;
  for (int b = 0; b < 32768; ++b)
    if (count[static_cast<std::size_t>(b)] > 0) bins.push_back(b);
  std::sort(bins.begin(), bins.end(), [&](int a, int b) {
    return count[static_cast<std::size_t>(a)] != count[static_cast<std::size_t>(b)]
               ? count[static_cast<std::size_t>(a)] > count[static_cast<std::size_t>(b)]
               : a < b;
  });
  FramePalette palette;
  palette.count = static_cast<int>(std::min<std::size_t>(bins.size(), 256));
  for (int k = 0; k < palette.count; ++k) {
    const auto b = static_cast<std::size_t>(bins[static_cast<std::size_t>(k)]);
    for (int c = 0; c < 3; ++c)
      palette.rgb[static_cast<std::size_t>(3 * k + c)] =
          static_cast<std::uint8_t>(sum[b][static_cast<std::size_t>(c)] / count[b]);
  }
  if (palette.count < 2) palette.count = 2;  // GIF needs at least two entries
  // Each bin present maps to its nearest palette colour (its own, for the 256 kept).
  palette.index_of_bin.assign(32768, 0);
  for (int b : bins) {
    const int r = ((b >> 10) & 31) * 8 + 4, g = ((b >> 5) & 31) * 8 + 4, bl = (b & 31) * 8 + 4;
    int best = 0;
    long best_d = -1;
    for (int k = 0; k < palette.count; ++k) {
      const long dr = r - palette.rgb[static_cast<std::size_t>(3 * k)],
                 dg = g - palette.rgb[static_cast<std::size_t>(3 * k + 1)],
                 db = bl - palette.rgb[static_cast<std::size_t>(3 * k + 2)];
      const long d = 2 * dr * dr + 4 * dg * dg + 3 * db * db;
      if (best_d < 0 || d < best_d) {
        best_d = d;
        best = k;
      }
    }
    palette.index_of_bin[static_cast<std::size_t>(b)] = static_cast<std::uint8_t>(best);
  }
  return palette;
}

void write_png_chunk(void* context, void* data, int size) {
  auto* out = static_cast<std::string*>(context);
  out->append(static_cast<const char*>(data), static_cast<std::size_t>(size));
}

}  // namespace

bool write_png(const std::filesystem::path& file, const render::RgbaImage& image) {
  std::string bytes;
  const int ok = stbi_write_png_to_func(write_png_chunk, &bytes, image.width, image.height, 4, image.pixels.data(),
                                        image.width * 4);
  if (ok == 0) return false;
  try {
    write_file_atomically(file, bytes);
  } catch (const std::exception&) {
    return false;
  }
  return true;
}

GifWriter::GifWriter(const std::filesystem::path& file, int width, int height) : width_(width), height_(height) {
  // Every frame brings its own palette (a local colour table); the global one is unused.
  std::array<std::uint8_t, 2 * 3> unused{};
  CGIF_Config config{};
  config.pGlobalPalette = unused.data();
  const std::string path = file.string();
  config.path = path.c_str();
  config.attrFlags = CGIF_ATTR_IS_ANIMATED | CGIF_ATTR_NO_GLOBAL_TABLE;
  config.width = static_cast<std::uint16_t>(width);
  config.height = static_cast<std::uint16_t>(height);
  config.numGlobalPaletteEntries = 2;
  config.numLoops = CGIF_INFINITE_LOOP;
  gif_ = cgif_newgif(&config);
  if (gif_ == nullptr) throw std::runtime_error("cannot create GIF " + path);
  indices_.resize(static_cast<std::size_t>(width) * static_cast<std::size_t>(height));
}

GifWriter::~GifWriter() { close(); }

void GifWriter::add_frame(const render::RgbaImage& image, int delay_centiseconds) {
  if (gif_ == nullptr || image.width != width_ || image.height != height_) return;
  FramePalette palette = frame_palette(image);
  for (std::size_t i = 0; i < indices_.size(); ++i)
    indices_[i] = palette.index_of_bin[static_cast<std::size_t>(bin_of(&image.pixels[4 * i]))];
  CGIF_FrameConfig frame{};
  frame.pImageData = indices_.data();
  frame.pLocalPalette = palette.rgb.data();
  frame.numLocalPaletteEntries = static_cast<std::uint16_t>(palette.count);
  frame.attrFlags = CGIF_FRAME_ATTR_USE_LOCAL_TABLE;
  frame.delay = static_cast<std::uint16_t>(delay_centiseconds);
  frame.genFlags = CGIF_FRAME_GEN_USE_DIFF_WINDOW;
  cgif_addframe(gif_, &frame);
}

bool GifWriter::close() {
  if (gif_ == nullptr) return true;
  const int result = cgif_close(gif_);
  gif_ = nullptr;
  return result == CGIF_OK;
}

bool Mp4Writer::ffmpeg_available() { return std::system("command -v ffmpeg >/dev/null 2>&1") == 0; }

Mp4Writer::Mp4Writer(const std::filesystem::path& file, int width, int height, double frames_per_s)
    : width_(width & ~1), height_(height & ~1) {
  if (!ffmpeg_available())
    throw std::runtime_error("MP4 export needs the ffmpeg program (Debian package ffmpeg: apt-get install ffmpeg)");
  if (width_ < 2 || height_ < 2) throw std::runtime_error("the viewport is too small to record");
  char command[1024];
  std::snprintf(command, sizeof command,
                "ffmpeg -loglevel error -y -f rawvideo -pix_fmt rgba -s %dx%d -r %.3f -i - -an -c:v libx264 -f mp4 "
                "-preset veryfast -crf 20 -pix_fmt yuv420p -movflags +faststart '%s'",
                width_, height_, frames_per_s, file.string().c_str());
  if (file.string().find('\'') != std::string::npos) throw std::runtime_error("the path may not contain a quote");
  pipe_ = popen(command, "w");
  if (pipe_ == nullptr) throw std::runtime_error("cannot start ffmpeg");
}

Mp4Writer::~Mp4Writer() { close(); }

void Mp4Writer::add_frame(const render::RgbaImage& image) {
  if (pipe_ == nullptr || image.width < width_ || image.height < height_) return;
  for (int y = 0; y < height_; ++y) {
    const std::uint8_t* row = &image.pixels[static_cast<std::size_t>(y) * static_cast<std::size_t>(image.width) * 4];
    if (std::fwrite(row, 4, static_cast<std::size_t>(width_), pipe_) != static_cast<std::size_t>(width_)) ok_ = false;
  }
}

bool Mp4Writer::close() {
  if (pipe_ == nullptr) return ok_;
  const int status = pclose(pipe_);
  pipe_ = nullptr;
  ok_ = ok_ && status == 0;
  return ok_;
}

void write_trajectory_csv(const Trajectory& t, const std::filesystem::path& file) {
  std::ostringstream out;
  out << std::setprecision(9);
  out << "frame,time_s,robot_x_m,robot_y_m,robot_heading_rad,robot_forward_mps,robot_turn_rps,partner_x_m,"
         "partner_y_m,rho_m,alpha_rad,beta_rad,state";
  for (std::size_t i = 0; i < kForceTermCount; ++i) out << ',' << force_term_name(force_term_at(i)) << "_N";
  out << ",r_theta,r_kappa,r_h,r_partner,r_success,reward";
  for (std::size_t i = 0; i < kParameterCount; ++i) out << ',' << parameter_name(parameter_at(i));
  out << ",collisions";
  // The people last, where each one is (dragged ones where the hand held them): as many
  // column pairs as the most people of a frame, empty where a person has left.
  std::size_t people = 0;
  for (const Frame& f : t.frames) people = std::max(people, f.people.size());
  for (std::size_t i = 0; i < people; ++i) out << ",person_" << i << "_x_m,person_" << i << "_y_m";
  out << '\n';
  for (const Frame& f : t.frames) {
    out << f.index << ',' << f.time_s << ',' << f.robot.position.x() << ',' << f.robot.position.y() << ','
        << f.robot.heading_rad << ',' << f.robot_forward_mps << ',' << f.robot_turn_rps << ',' << f.partner.position.x()
        << ',' << f.partner.position.y() << ',' << f.partner_features.rho_m << ',' << f.partner_features.alpha_rad
        << ',' << f.partner_features.beta_rad << ',' << f.state_index;
    for (std::size_t i = 0; i < kForceTermCount; ++i)
      out << ',' << force_term_vector(f.forces, force_term_at(i)).norm();
    out << ',' << f.reward.r_theta << ',' << f.reward.r_kappa << ',' << f.reward.r_h << ',' << f.reward.r_partner << ','
        << f.reward.r_success << ',' << f.reward.total();
    for (std::size_t i = 0; i < kParameterCount; ++i) out << ',' << f.parameters.get(parameter_at(i));
    out << ',' << f.collisions.size();
    for (std::size_t i = 0; i < people; ++i) {
      if (i < f.people.size())
        out << ',' << f.people[i].position.x() << ',' << f.people[i].position.y();
      else
        out << ",,";
    }
    out << '\n';
  }
  write_file_atomically(file, out.str());
}

}  // namespace sfgm::studio
