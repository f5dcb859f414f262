#pragma once
// A training on the worker thread and what the studio shows of it: the Training panel's
// inputs, the plots, the live frame and trail, the Q-tables' snapshot, the kept episodes
// listed, and the whole episode being watched.
#include <cstdint>
#include <map>
#include <vector>

#include "app/studio/core/studio_state.hpp"
#include "app/studio/core/training_worker.hpp"

namespace sfgm::studio {

struct TrainingView {
  TrainingWorker worker;
  TrainingInputs inputs;
  TrainingPlots plots;
  LiveTrainingFrame frame;
  bool has_frame = false;
  std::vector<Frame> trail;
  QSnapshot q;
  bool want_coverage = false;
  bool unsaved = false;                        // a training ran and its policy has not been saved since
  bool recordings_listed = false;              // its recorded episodes are in the episode list
  int run = 0;                                 // trainings started in this session (names their episodes)
  std::map<std::int64_t, std::size_t> listed;  // training episode -> its place in the session's episodes
  // Watching whole episodes: the one handed over last, where it is listed, and whether
  // the worker was told it was played.
  std::uint64_t playing_serial = 0;
  std::size_t playing_episode = 0;
  bool playing_acked = true;
  // The worker's phase as this frame saw it, read once at the top of frame_training: the
  // listing, the status line, --info and --screenshot's wait all go by this one reading.
  TrainingPhase phase_seen = TrainingPhase::idle;

  bool active() const;  // running or paused, as the worker is now
  // As this frame saw it: a frame of a training that runs (or is paused) is at hand.
  bool frame_in_progress() const {
    return has_frame && (phase_seen == TrainingPhase::running || phase_seen == TrainingPhase::paused);
  }
  // Ended, and its kept episodes are in the episode list.
  bool ended_and_listed() const { return phase_seen == TrainingPhase::finished && recordings_listed; }
};

// "idle", "running", "paused", "finished" (--info's training_phase).
const char* training_phase_name(TrainingPhase p);

}  // namespace sfgm::studio
