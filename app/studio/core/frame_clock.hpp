#pragma once
// The studio's clock, advanced once per frame: what playing at 1x, an input script's `sleep`,
// the autosave period, the settings check, notices and ImGui's own timing (double clicks, key
// repeat) go by. Interactively it is the wall clock. A scripted or screenshot run advances it
// by a fixed step per frame instead (--frame-dt), so what such a run shows depends on its
// inputs and on how many frames it drew, not on how fast the machine drew them: on a loaded
// machine the frames come slower and each one still counts 1/60 s. (A test that played at 1x
// wall time saw more decisions per frame there: a drag's first recorded frames were taken
// before the mouse had moved, and gui_drag_recorded lost its hand line.)
namespace sfgm::studio {

class FrameClock {
 public:
  // step_s > 0: each frame advances by exactly step_s; 0: by the wall time since the last frame.
  explicit FrameClock(double step_s) : step_s_(step_s > 0 ? step_s : 0.0) {}

  bool fixed() const { return step_s_ > 0; }
  double step_s() const { return step_s_; }

  // At the start of a frame: the clock's time since the last frame, which `wall_dt_s` (the
  // wall time since then) gives unless the step is fixed.
  double advance(double wall_dt_s) {
    const double dt = fixed() ? step_s_ : (wall_dt_s > 0 ? wall_dt_s : 0.0);
    now_s_ += dt;
    return dt;
  }
  double now_s() const { return now_s_; }  // since the first frame

 private:
  double step_s_;
  double now_s_ = 0.0;
};

}  // namespace sfgm::studio
