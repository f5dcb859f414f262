#pragma once
// Live learning: a worker thread that runs the core's Trainer episode after episode while
// the UI stays at frame rate. The UI never touches the trainer while it runs; it reads
// what the worker publishes under a mutex between decisions and episodes: the summaries
// (for the plots), the latest frame of a shown episode, and Q rows for one state.
#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "core/learn/trainer.hpp"

namespace sfgm::studio {

struct TrainingRequest {
  std::vector<Scenario> scenarios;
  std::int64_t episodes = 200;
  std::uint64_t seed = 1;
  TrainingConfig config;
  int show_every = 1;  // publish the frames of every n-th episode (0: none)
  // Watch whole episodes: every n-th episode, once trained, is handed over whole
  // (episode_to_play) and the training waits until the studio has played it (played()).
  // Otherwise the latest frame of every n-th episode is published as it runs.
  bool play_shown = false;
  // The greedy policy's success on `validation` (one trial each, evaluation seed 7) every n
  // episodes (Trainer::set_validation); 0 or no scenarios: none.
  std::int64_t validation_every = 0;
  std::vector<Scenario> validation;
};

struct LiveTrainingFrame {
  std::int64_t episode = -1;
  std::size_t scenario = 0;
  Frame frame;
  std::uint64_t serial = 0;  // grows with every published frame
};

struct QSnapshot {
  std::uint32_t state = 0;
  std::array<QRow, kParameterCount> rows{};
  std::array<CountRow, kParameterCount> counts{};  // updates per entry
  std::uint32_t trusted_updates = 0;
  int table_count = 0;
  std::uint32_t visits = 0;
  std::vector<std::uint32_t> visit_counts;  // all states, when coverage was asked for
  bool valid = false;
};

enum class TrainingPhase { idle, running, paused, finished };

class TrainingWorker {
 public:
  TrainingWorker() = default;
  ~TrainingWorker();
  TrainingWorker(const TrainingWorker&) = delete;
  TrainingWorker& operator=(const TrainingWorker&) = delete;

  void start(TrainingRequest request);  // stops a running training first
  void pause();
  void resume();
  void stop();  // waits for the episode in progress to end
  TrainingPhase phase() const;
  std::int64_t target_episodes() const { return target_episodes_; }

  // Summaries published so far (the UI keeps its own copy and asks only for new ones).
  void summaries_since(std::size_t first, std::vector<EpisodeSummary>& out) const;
  std::size_t summary_count() const;
  std::vector<ValidationPoint> validation() const;  // the validations measured so far
  std::optional<LiveTrainingFrame> latest_frame() const;
  const std::vector<Scenario>& scenarios() const { return scenarios_; }

  // Q rows (and optionally every state's visit count) for `state`, refreshed between
  // episodes; the snapshot answers the last request.
  void request_q(std::uint32_t state, bool with_coverage);
  QSnapshot q_snapshot() const;

  // The trainer's recording ring (the last episodes and milestones), as of the last episode.
  std::vector<std::shared_ptr<const TrainingRecording>> recordings() const;
  // The ring the studio keeps: the last 200 episodes and every 100th (at most 100 of those,
  // then thinned to every 200th, ...). Episodes are a few hundred frames of ~1 KiB without
  // scans, so the ring holds some 50-150 MB at its fullest (measured: README).
  static RecordingConfig recording_config();
  std::size_t recordings_bytes() const;  // the ring's frames, as of the last episode

  // play_shown: the episode waiting to be played (serial grows with each), and the studio's
  // word that it was played (or skipped), which lets the training go on.
  struct EpisodeToPlay {
    std::uint64_t serial = 0;
    std::size_t scenario = 0;
    std::shared_ptr<const TrainingRecording> recording;
  };
  std::optional<EpisodeToPlay> episode_to_play() const;
  void played(std::uint64_t serial);

  // After the worker ended: the learner it trained (for greedy replay and saving).
  std::shared_ptr<const Trainer> finished_trainer() const;

 private:
  void run(TrainingRequest request);
  void publish_q(const Trainer& trainer);

  std::thread thread_;
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  std::atomic<bool> stop_{false};
  bool paused_ = false;
  TrainingPhase phase_ = TrainingPhase::idle;
  std::int64_t target_episodes_ = 0;
  std::vector<Scenario> scenarios_;
  std::vector<EpisodeSummary> summaries_;
  std::vector<ValidationPoint> validation_;
  LiveTrainingFrame latest_;
  bool has_latest_ = false;
  std::uint32_t q_state_ = 0;
  bool q_coverage_ = false;
  bool q_requested_ = false;
  QSnapshot q_;
  std::shared_ptr<const Trainer> finished_;
  std::vector<std::shared_ptr<const TrainingRecording>> recordings_;
  std::size_t recordings_bytes_ = 0;
  EpisodeToPlay to_play_;
  std::uint64_t played_serial_ = 0;
};

}  // namespace sfgm::studio
