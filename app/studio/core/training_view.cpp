#include "app/studio/core/training_view.hpp"

namespace sfgm::studio {

bool TrainingView::active() const {
  const TrainingPhase phase = worker.phase();
  return phase == TrainingPhase::running || phase == TrainingPhase::paused;
}

const char* training_phase_name(TrainingPhase p) {
  switch (p) {
    case TrainingPhase::idle:
      return "idle";
    case TrainingPhase::running:
      return "running";
    case TrainingPhase::paused:
      return "paused";
    case TrainingPhase::finished:
      return "finished";
  }
  return "?";
}

}  // namespace sfgm::studio
