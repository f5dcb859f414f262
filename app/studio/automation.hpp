#pragma once
// The studio's automation flags (docs/STUDIO.md, "Automation"): --screenshot after N frames,
// --info (what was shown), --bench-frames (frame-time percentiles and an fps line), and
// --train-episodes (a training started from the UI that the screenshot waits for). The main
// loop asks it, once per frame, whether to capture and whether to stop.
#include <array>
#include <chrono>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "app/studio/core/input_script.hpp"
#include "app/studio/studio_options.hpp"
#include "render/framebuffer_capture.hpp"

namespace sfgm::studio {

struct BenchFrameStats {
  int width = 0, height = 0;
  std::string scenario;
  std::size_t scene_vertices = 0;
  std::size_t scene_circles = 0;  // instanced, a square each
  int scene_draw_calls = 0;
  int overlay_vertices = 0;  // the viewport's labels, legend and scale bar (drawn into the scene's copy)
  int ui_vertices = 0, ui_draw_calls = 0;
};

// The phases of a frame that --bench-profile times (the GPU ones end with glFinish, so a
// software rasteriser's work is counted where it is caused, not at the swap).
enum class BenchPhase : std::size_t { simulate, ui_build, scene_build, scene_raster, ui_raster, swap };
constexpr std::size_t kBenchPhaseCount = 6;

class Automation {
 public:
  explicit Automation(const StudioOptions& options);

  bool bench() const { return options_.bench_frames > 0; }
  bool screenshot() const { return !options_.screenshot_path.empty(); }
  bool automated() const { return bench() || screenshot(); }
  bool wants_training() const { return options_.train_episodes > 0; }
  int train_episodes() const { return options_.train_episodes; }
  // Settings are neither read nor written by tests and benchmarks.
  bool persists_settings() const { return !options_.no_settings && !automated(); }

  // True when `frame` (0-based) is the last one: the screenshot is taken, the loop ends.
  // A training asked for by --train-episodes holds it while `training_busy`.
  bool is_last_frame(int frame, bool training_busy) const;
  // Writes the screenshot (and --info) of the last frame; false if it could not be written.
  bool write_outputs(const render::RgbaImage& image, const nlohmann::json& info);
  bool failed() const { return failed_; }
  // A training from --train-episodes must end within this wall time.
  bool training_overdue(double now_s) const { return wants_training() && now_s > 300.0; }

  void frame_done(int frame, double frame_ms, double since_start_ms);
  bool profiling() const { return bench() && options_.bench_profile; }
  void add_phase(BenchPhase phase, double ms) { frame_phase_ms_[static_cast<std::size_t>(phase)] += ms; }
  void scene_shown(bool from_cache) {
    ++(from_cache ? scenes_copied_ : scenes_drawn_);
    frame_copied_ = from_cache;
  }
  void print_bench(const BenchFrameStats& stats, int frames) const;
  // The --input-script replay, when one was given.
  std::optional<InputScript>& script() { return script_; }

 private:
  void print_phases() const;
  StudioOptions options_;
  int frame_limit_ = -1;
  std::vector<double> frame_ms_;
  // --bench-profile: this frame's phases, then the sums over frames whose scene was drawn
  // ([0]) and copied from the cache ([1]), with their frame times.
  std::array<double, kBenchPhaseCount> frame_phase_ms_{};
  std::array<std::array<double, kBenchPhaseCount>, 2> phase_ms_{};
  std::array<std::vector<double>, 2> frame_ms_by_kind_;
  bool frame_copied_ = false;
  int scenes_drawn_ = 0, scenes_copied_ = 0;
  double first_frame_ms_ = -1.0;
  bool failed_ = false;
  std::optional<InputScript> script_;
};

}  // namespace sfgm::studio
