#include "app/studio/core/training_worker.hpp"

#include <algorithm>

namespace sfgm::studio {
namespace {

// Heap and inline bytes of one kept episode's frames (no scans in training recordings).
std::size_t recording_bytes(const TrainingRecording& r) {
  std::size_t bytes = sizeof(TrainingRecording) + r.trajectory.frames.capacity() * sizeof(Frame);
  for (const Frame& f : r.trajectory.frames)
    bytes += f.people.capacity() * sizeof(AgentState) + f.collisions.capacity() * sizeof(CollisionEvent) +
             f.scan.ranges_m.capacity() * sizeof(float) + f.scan.hit_kinds.capacity() * sizeof(HitKind) +
             f.people_forces.capacity() * sizeof(PersonForces);
  return bytes;
}

}  // namespace

TrainingWorker::~TrainingWorker() { stop(); }

void TrainingWorker::start(TrainingRequest request) {
  stop();
  {
    std::lock_guard<std::mutex> lock(mutex_);
    summaries_.clear();
    validation_.clear();
    has_latest_ = false;
    to_play_ = {};
    played_serial_ = 0;
    recordings_.clear();
    recordings_bytes_ = 0;
    finished_.reset();
    paused_ = false;
    phase_ = TrainingPhase::running;
    target_episodes_ = request.episodes;
    scenarios_ = request.scenarios;
    q_.valid = false;
  }
  stop_ = false;
  thread_ = std::thread([this, r = std::move(request)]() mutable { run(std::move(r)); });
}

void TrainingWorker::pause() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (phase_ == TrainingPhase::running) {
    paused_ = true;
    phase_ = TrainingPhase::paused;
  }
}

void TrainingWorker::resume() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (phase_ != TrainingPhase::paused) return;
    paused_ = false;
    phase_ = TrainingPhase::running;
  }
  wake_.notify_all();
}

void TrainingWorker::stop() {
  stop_ = true;
  wake_.notify_all();
  if (thread_.joinable()) thread_.join();
}

TrainingPhase TrainingWorker::phase() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return phase_;
}

void TrainingWorker::summaries_since(std::size_t first, std::vector<EpisodeSummary>& out) const {
  std::lock_guard<std::mutex> lock(mutex_);
  for (std::size_t i = first; i < summaries_.size(); ++i) out.push_back(summaries_[i]);
}

std::vector<ValidationPoint> TrainingWorker::validation() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return validation_;
}

std::size_t TrainingWorker::summary_count() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return summaries_.size();
}

std::optional<LiveTrainingFrame> TrainingWorker::latest_frame() const {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!has_latest_) return std::nullopt;
  return latest_;
}

void TrainingWorker::request_q(std::uint32_t state, bool with_coverage) {
  std::lock_guard<std::mutex> lock(mutex_);
  q_state_ = state;
  q_coverage_ = with_coverage;
  q_requested_ = true;
}

QSnapshot TrainingWorker::q_snapshot() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return q_;
}

std::shared_ptr<const Trainer> TrainingWorker::finished_trainer() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return finished_;
}

void TrainingWorker::publish_q(const Trainer& trainer) {
  std::uint32_t state = 0;
  bool coverage = false;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!q_requested_) return;
    state = q_state_;
    coverage = q_coverage_;
  }
  QSnapshot s;
  s.state = state;
  s.table_count = trainer.learner().tables().table_count();
  for (int t = 0; t < s.table_count; ++t) {
    s.rows[static_cast<std::size_t>(t)] = trainer.q_values(t, state);
    s.counts[static_cast<std::size_t>(t)] = trainer.learner().tables().update_counts(t, state);
  }
  s.trusted_updates = trainer.config().q.trusted_updates;
  s.visits = trainer.visits(state);
  if (coverage) {
    s.visit_counts.resize(kStateCount);
    for (std::uint32_t x = 0; x < kStateCount; ++x) s.visit_counts[x] = trainer.visits(x);
  }
  s.valid = true;
  std::lock_guard<std::mutex> lock(mutex_);
  q_ = std::move(s);
}

void TrainingWorker::run(TrainingRequest request) {
  auto trainer = std::make_shared<Trainer>(request.scenarios, request.config, request.seed);
  trainer->set_recording(recording_config());
  if (request.validation_every > 0 && !request.validation.empty())
    trainer->set_validation({std::move(request.validation), request.validation_every, 1, 7});
  std::uint64_t serial = 0;
  while (!stop_ && trainer->episodes_done() < request.episodes) {
    {
      std::unique_lock<std::mutex> lock(mutex_);
      wake_.wait(lock, [this] { return !paused_ || stop_; });
    }
    if (stop_) break;
    const std::int64_t e = trainer->episodes_done();
    const bool shown = request.show_every > 0 && e % request.show_every == 0;
    const std::size_t scenario = trainer->scenario_for(e);
    Trainer::FrameCallback on_frame;
    if (shown && !request.play_shown) {
      on_frame = [&](const Episode& episode, const Frame& frame) {
        LiveTrainingFrame live;
        live.episode = e;
        live.scenario = scenario;
        live.frame = frame;
        // Training does not record scans; show the present one.
        if (live.frame.scan.ranges_m.empty()) live.frame.scan = episode.observation().scan;
        live.serial = ++serial;
        std::lock_guard<std::mutex> lock(mutex_);
        latest_ = std::move(live);
        has_latest_ = true;
      };
    }
    const EpisodeSummary summary = trainer->run_episode(on_frame);
    {
      std::lock_guard<std::mutex> lock(mutex_);
      summaries_.push_back(summary);
      validation_ = trainer->validation_history();
      recordings_.assign(trainer->milestone_episodes().begin(), trainer->milestone_episodes().end());
      for (const auto& r : trainer->recent_episodes())
        if (std::none_of(recordings_.begin(), recordings_.end(),
                         [&](const auto& m) { return m->summary.episode == r->summary.episode; }))
          recordings_.push_back(r);
      recordings_bytes_ = 0;
      for (const auto& r : recordings_) recordings_bytes_ += recording_bytes(*r);
    }
    publish_q(*trainer);
    if (shown && request.play_shown && !trainer->recent_episodes().empty()) {
      // Hand the episode over whole and wait until it has been played (or the training stops).
      std::unique_lock<std::mutex> lock(mutex_);
      to_play_ = {to_play_.serial + 1, scenario, trainer->recent_episodes().back()};
      const std::uint64_t handed = to_play_.serial;
      wake_.wait(lock, [&] { return played_serial_ >= handed || stop_; });
    }
  }
  publish_q(*trainer);
  std::lock_guard<std::mutex> lock(mutex_);
  finished_ = trainer;
  phase_ = TrainingPhase::finished;
}

RecordingConfig TrainingWorker::recording_config() {
  RecordingConfig recording;
  recording.keep_last = 200;
  recording.keep_every = 100;
  recording.max_milestones = 100;
  return recording;
}

std::size_t TrainingWorker::recordings_bytes() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return recordings_bytes_;
}

std::optional<TrainingWorker::EpisodeToPlay> TrainingWorker::episode_to_play() const {
  std::lock_guard<std::mutex> lock(mutex_);
  if (to_play_.serial == 0 || to_play_.serial <= played_serial_) return std::nullopt;
  return to_play_;
}

void TrainingWorker::played(std::uint64_t serial) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    played_serial_ = std::max(played_serial_, serial);
  }
  wake_.notify_all();
}

std::vector<std::shared_ptr<const TrainingRecording>> TrainingWorker::recordings() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return recordings_;
}

}  // namespace sfgm::studio
