#pragma once
// Play, pause, single step and speed as a multiple of the studio's clock (real time
// interactively, a fixed step per frame in scripted runs: frame_clock.hpp); no UI here. The caller
// asks each frame how many decisions are due and carries them out (stepping the live
// episode or moving the replay cursor), so live and replay play through one code path.
namespace sfgm::studio {

enum class StepStatus { paused, playing, stepped };

class StepController {
 public:
  static constexpr double kMinSpeed = 0.1;
  static constexpr double kMaxSpeed = 64.0;
  static constexpr int kMaxDecisionsPerFrame = 16;  // keeps the UI at frame rate at 64x

  void play() { paused_ = false; }
  void pause() {
    paused_ = true;
    accumulator_s_ = 0.0;
  }
  void toggle() { paused_ ? play() : pause(); }
  bool paused() const { return paused_; }
  void request_single_step() { ++single_steps_; }

  double speed() const { return speed_; }
  void set_speed(double speed);
  void faster();  // x2, up to kMaxSpeed
  void slower();  // /2, down to kMinSpeed

  // Decisions due after `dt_s` of the studio's clock with one decision per `decision_period_s`
  // of simulated time.
  int decisions_due(double dt_s, double decision_period_s, StepStatus* status = nullptr);

 private:
  bool paused_ = true;
  int single_steps_ = 0;  // asked for and not yet taken
  double speed_ = 1.0;
  double accumulator_s_ = 0.0;
};

}  // namespace sfgm::studio
