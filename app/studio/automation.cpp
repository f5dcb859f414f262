#include "app/studio/automation.hpp"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <iostream>

#include "app/studio/export.hpp"

namespace sfgm::studio {
namespace {

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const double pos = q * static_cast<double>(v.size() - 1);
  const std::size_t i = static_cast<std::size_t>(pos);
  const double frac = pos - static_cast<double>(i);
  return i + 1 < v.size() ? v[i] * (1.0 - frac) + v[i + 1] * frac : v[i];
}

}  // namespace

Automation::Automation(const StudioOptions& options) : options_(options) {
  frame_limit_ = bench() ? options_.bench_frames : (screenshot() ? std::max(1, options_.frames) : -1);
  if (frame_limit_ > 0) frame_ms_.reserve(static_cast<std::size_t>(frame_limit_));
}

bool Automation::is_last_frame(int frame, bool training_busy) const {
  return frame_limit_ > 0 && frame + 1 >= frame_limit_ && !training_busy;
}

bool Automation::write_outputs(const render::RgbaImage& image, const nlohmann::json& info) {
  if (!screenshot()) return true;
  bool ok = write_png(options_.screenshot_path, image);
  if (!ok) std::cerr << "sfgm-studio: cannot write " << options_.screenshot_path << "\n";
  if (!options_.info_path.empty()) {
    std::ofstream out(options_.info_path);
    out << info.dump(2) << "\n";
    if (!out) {
      std::cerr << "sfgm-studio: cannot write " << options_.info_path << "\n";
      ok = false;
    }
  }
  if (!ok) failed_ = true;
  return ok;
}

void Automation::frame_done(int frame, double frame_ms, double since_start_ms) {
  if (first_frame_ms_ < 0) first_frame_ms_ = since_start_ms;
  if (bench() && frame > 0) {
    frame_ms_.push_back(frame_ms);
    const std::size_t kind = frame_copied_ ? 1 : 0;
    frame_ms_by_kind_[kind].push_back(frame_ms);
    for (std::size_t i = 0; i < kBenchPhaseCount; ++i) phase_ms_[kind][i] += frame_phase_ms_[i];
  }
  frame_phase_ms_.fill(0.0);
  frame_copied_ = false;
}

void Automation::print_phases() const {
  static const char* const kNames[kBenchPhaseCount] = {"simulate",     "ui_build",  "scene_build",
                                                       "scene_raster", "ui_raster", "swap"};
  std::printf("phase_ms (mean per frame after the first, GPU phases end with glFinish):");
  for (std::size_t i = 0; i < kBenchPhaseCount; ++i)
    std::printf(" %s %.2f", kNames[i], (phase_ms_[0][i] + phase_ms_[1][i]) / static_cast<double>(frame_ms_.size()));
  std::printf("\n");
  // The frames that drew the scene and those that copied it: what each kind costs, since the
  // median is the kind most frames are.
  static const char* const kKinds[2] = {"drawn", "copied"};
  for (std::size_t kind = 0; kind < 2; ++kind) {
    const std::vector<double>& ms = frame_ms_by_kind_[kind];
    if (ms.empty()) continue;
    std::printf("%s frames %zu: frame_ms p50 %.2f; phase_ms", kKinds[kind], ms.size(), percentile(ms, 0.5));
    for (std::size_t i = 0; i < kBenchPhaseCount; ++i)
      std::printf(" %s %.2f", kNames[i], phase_ms_[kind][i] / static_cast<double>(ms.size()));
    std::printf("\n");
  }
}

void Automation::print_bench(const BenchFrameStats& s, int frames) const {
  if (!bench()) return;
  // Frame time: wall time from one frame's start to the end of its swap, vsync off.
  std::printf("sfgm-studio bench: %d frames at %dx%d, every layer on, scenario %s\n", frames, s.width, s.height,
              s.scenario.c_str());
  std::printf("first_frame_ms %.1f\n", first_frame_ms_);
  std::printf("frame_ms p50 %.2f p90 %.2f p99 %.2f max %.2f\n", percentile(frame_ms_, 0.5), percentile(frame_ms_, 0.9),
              percentile(frame_ms_, 0.99), percentile(frame_ms_, 1.0));
  std::printf(
      "last frame: scene %zu vertices and %zu circles in %d draw call(s), its labels %d vertices; ui %d vertices in %d "
      "draw calls\n",
      s.scene_vertices, s.scene_circles, s.scene_draw_calls, s.overlay_vertices, s.ui_vertices, s.ui_draw_calls);
  std::printf("scene drawn in %d frames, copied from the cache in %d (unchanged batch)\n", scenes_drawn_,
              scenes_copied_);
  if (profiling() && !frame_ms_.empty()) print_phases();
  const double median = percentile(frame_ms_, 0.5);
  std::printf("fps %.1f\n", median > 0 ? 1000.0 / median : 0.0);
  std::fflush(stdout);
}

}  // namespace sfgm::studio
