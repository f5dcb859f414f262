#include "app/studio/core/step_controller.hpp"

#include <algorithm>
#include <cmath>

namespace sfgm::studio {

void StepController::set_speed(double speed) { speed_ = std::clamp(speed, kMinSpeed, kMaxSpeed); }
void StepController::faster() { set_speed(speed_ * 2.0); }
void StepController::slower() { set_speed(speed_ * 0.5); }

int StepController::decisions_due(double dt_s, double decision_period_s, StepStatus* status) {
  if (single_steps_ > 0) {
    // Every step asked for is taken (five quick taps, five steps), at most a frame's worth now.
    const int due = std::min(single_steps_, kMaxDecisionsPerFrame);
    single_steps_ -= due;
    paused_ = true;
    accumulator_s_ = 0.0;
    if (status) *status = StepStatus::stepped;
    return due;
  }
  if (paused_) {
    if (status) *status = StepStatus::paused;
    return 0;
  }
  if (status) *status = StepStatus::playing;
  // A long stall (window dragged, breakpoint) must not trigger a burst of catching up.
  accumulator_s_ += std::min(dt_s, 0.25) * speed_;
  const int due = static_cast<int>(std::floor(accumulator_s_ / decision_period_s));
  accumulator_s_ -= due * decision_period_s;
  if (due > kMaxDecisionsPerFrame) {
    accumulator_s_ = 0.0;
    return kMaxDecisionsPerFrame;
  }
  return due;
}

}  // namespace sfgm::studio
