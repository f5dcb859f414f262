#pragma once
// The studio's frame timing: its clock (frame_clock.hpp), the frame count, the wall times a
// frame starts at (for the fps and --bench-frames), the start of the phase --bench-profile
// times, and the swap interval set last.
#include <chrono>

#include "app/studio/core/frame_clock.hpp"

namespace sfgm::studio {

struct FrameTiming {
  explicit FrameTiming(double step_s) : clock(step_s) {}
  FrameClock clock;    // the studio's time: wall time, or a fixed step per frame for scripted runs
  double now_s = 0.0;  // clock's time at this frame's start
  int frame = 0;       // frames drawn
  float fps = 0.0f;    // the machine's, smoothed
  bool vsync = false;  // the swap interval asked for last
  std::chrono::steady_clock::time_point start_time = std::chrono::steady_clock::now();
  std::chrono::steady_clock::time_point frame_start, last_frame_start, phase_start;
};

}  // namespace sfgm::studio
