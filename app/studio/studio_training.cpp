// A training on the worker thread as the studio starts, watches and lists it.
#include <GLFW/glfw3.h>
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <iterator>
#include <stdexcept>

#include "app/studio/core/validation_set.hpp"
#include "app/studio/export.hpp"
#include "app/studio/studio_app.hpp"
#include "core/base/source_dir.hpp"
#include "core/io/policy_io.hpp"
#include "core/io/scenario_io.hpp"
#include "render/framebuffer_capture.hpp"
#include "render/grid.hpp"

namespace sfgm::studio {
namespace {

// The validation scenarios the Training tab asks for and the caption naming them; a folder
// that cannot be read throws its loader's error (file, place, what).
std::vector<Scenario> validation_scenarios(const TrainingInputs& in, const std::vector<Scenario>& training,
                                           std::string& caption) {
  const auto on = static_cast<ValidateOn>(std::clamp(in.validate_on, 0, 3));
  if (on == ValidateOn::none) return {};
  if (on == ValidateOn::training) {
    caption = "the greedy policy on the training scenarios";
    return training;
  }
  std::vector<Scenario> all;
  const std::vector<std::filesystem::path> folders =
      on == ValidateOn::tiers ? tier_folders(sfgm::data_dir()) : std::vector<std::filesystem::path>{in.validate_folder};
  for (const auto& folder : folders) {
    if (!std::filesystem::is_directory(folder)) throw std::runtime_error(folder.string() + ": not a folder");
    std::vector<Scenario> some = load_folder(folder);
    all.insert(all.end(), std::make_move_iterator(some.begin()), std::make_move_iterator(some.end()));
  }
  std::vector<Scenario> kept = sample_per_tier(all, in.validate_per_tier);
  caption = "the greedy policy on " + std::to_string(kept.size()) + " held-out scenarios (at most " +
            std::to_string(in.validate_per_tier) + " a tier) of " +
            (on == ValidateOn::tiers ? std::string("the tier folders") : in.validate_folder);
  return kept;
}

}  // namespace

void Studio::start_training() {
  TrainingRequest r;
  const TrainingInputs& in = training_.inputs;
  if (in.training_set) {
    for (const char* name : {"train_indoor", "train_outdoor", "train_narrow"}) {
      const auto path = sfgm::data_dir() / "scenarios" / (std::string(name) + ".json");
      try {
        r.scenarios.push_back(load_scenario(path));
      } catch (const std::exception& e) {
        notify(e.what());
      }
    }
  }
  if (r.scenarios.empty()) r.scenarios.push_back(live_->scenario());
  r.episodes = in.episodes;
  r.seed = static_cast<std::uint64_t>(in.seed);
  r.config.q.layout = in.layout == 1 ? ActionLayout::joint : ActionLayout::per_parameter;
  r.config.q.epsilon_start = in.epsilon_start;
  r.config.q.epsilon_decay = in.epsilon_decay;
  r.config.q.epsilon_min = in.epsilon_min;
  r.show_every = in.view_live ? std::max(in.show_every, 0) : 0;
  r.play_shown = in.view_live && in.play_whole;
  r.validation_every = training_.plots.validation_every;
  std::string validation_on;
  try {
    r.validation = validation_scenarios(in, r.scenarios, validation_on);
    if (in.validate_on > 1 && r.validation.empty()) notify("validate on: no scenario in " + in.validate_folder);
  } catch (const std::exception& e) {
    notify(std::string("validate on: ") + e.what() + " (training without validation)");
  }
  training_.plots.clear();
  training_.plots.validation_on = r.validation.empty() ? std::string() : validation_on;
  if (!policies_.in_use.learner) policies_.coverage.clear();
  training_.has_frame = false;
  training_.trail.clear();
  training_.worker.start(std::move(r));
  ++training_.run;
  training_.recordings_listed = false;
  training_.listed.clear();
  training_.playing_serial = 0;
  training_.playing_acked = true;
  training_.unsaved = true;
  dialogs_.training_quit_confirmed = false;
  if (in.view_live) view_.source = ViewSource::training;
}

void Studio::frame_training() {
  // The phase first, then the summaries: the worker publishes every summary and recording
  // before it says "finished", so a frame that sees "finished" has all of them. Read twice in
  // a frame (here and again at the screenshot), the training could end in between: the
  // screenshot then went by "finished" with the kept episodes not yet listed.
  training_.phase_seen = training_.worker.phase();
  std::vector<EpisodeSummary> fresh;
  training_.worker.summaries_since(training_.plots.summaries.size(), fresh);
  for (const EpisodeSummary& s : fresh) training_.plots.append(s);
  if (!fresh.empty()) training_.plots.set_validation(training_.worker.validation());
  if (auto latest = training_.worker.latest_frame()) {
    if (!training_.has_frame || latest->serial != training_.frame.serial) {
      if (training_.has_frame && latest->episode != training_.frame.episode) training_.trail.clear();
      training_.frame = std::move(*latest);
      training_.has_frame = true;
      Frame trail = training_.frame.frame;
      trail.scan = {};
      training_.trail.push_back(std::move(trail));
    }
  }
  if (view_.source == ViewSource::training && !training_.has_frame && training_.phase_seen == TrainingPhase::idle)
    view_.source = ViewSource::live;
  // The live view's timeline counts the frames of the episode being watched.
  // (the head is the latest published frame: frame k of k + 1 so far).
  if (view_.source == ViewSource::training && training_.has_frame)
    view_.cursor = static_cast<std::size_t>(std::max(training_.frame.frame.index, 0));
  watch_whole_training_episodes();
  if (training_.phase_seen == TrainingPhase::finished && !training_.recordings_listed) {
    // The trainer's ring of recorded episodes joins the episode list: each can be scrubbed,
    // replayed, continued from (B) or exported like any recording.
    training_.recordings_listed = true;
    for (const auto& r : training_.worker.recordings()) list_training_episode(*r, 0);
  }
}

std::size_t Studio::list_training_episode(const TrainingRecording& r, std::size_t scenario_hint) {
  if (const auto it = training_.listed.find(r.summary.episode); it != training_.listed.end()) return it->second;
  auto recording = std::make_shared<RecordedEpisode>();
  const auto& scenarios = training_.worker.scenarios();
  if (scenario_hint < scenarios.size()) recording->scenario = scenarios[scenario_hint];
  for (const Scenario& sc : scenarios)
    if (sc.name == r.summary.scenario) recording->scenario = sc;
  recording->trajectory = r.trajectory;
  SessionEpisode e;
  // A second training's episodes are told from the first's by its run number.
  const std::string run = training_.run > 1 ? "(run " + std::to_string(training_.run) + ") " : std::string();
  e.label = "training ep " + std::to_string(r.summary.episode + 1) + " " + run + r.summary.scenario + ": " +
            status_name(r.summary.status);
  e.recording = recording;
  session_.episodes.push_back(std::move(e));
  training_.listed[r.summary.episode] = session_.episodes.size() - 1;
  return session_.episodes.size() - 1;
}

void Studio::watch_whole_training_episodes() {
  if (auto next = training_.worker.episode_to_play(); next && next->serial != training_.playing_serial) {
    // Played at the chosen speed from its first frame; the training waits until its end.
    training_.playing_serial = next->serial;
    training_.playing_episode = list_training_episode(*next->recording, next->scenario);
    training_.playing_acked = false;
    view_.source = ViewSource::episode;
    view_.episode = training_.playing_episode;
    view_.cursor = 0;
    view_.follow_head = false;
    steps_.play();
  }
  if (training_.playing_acked) return;
  const bool watching = view_.source == ViewSource::episode && view_.episode == training_.playing_episode;
  const std::size_t frames = session_.episodes[training_.playing_episode].recording->trajectory.frames.size();
  // Its last frame reached (or the user looks at something else): the training goes on.
  if (!watching || view_.cursor + 1 >= frames) {
    training_.worker.played(training_.playing_serial);
    training_.playing_acked = true;
  }
}

void Studio::play_kept_training_episode(const TrainingRecording& r) {
  const bool pausing = training_.worker.phase() == TrainingPhase::running;
  if (pausing) training_.worker.pause();
  view_.source = ViewSource::episode;
  view_.episode = list_training_episode(r, 0);
  view_.cursor = 0;
  view_.follow_head = false;
  steps_.set_speed(1.0);
  steps_.play();
  // "paused" only when this paused it: after the training's end there is nothing to pause.
  notify(std::string(pausing ? "training paused: " : "") + "playing training episode " +
         std::to_string(r.summary.episode + 1) + " at 1x");
}

std::pair<std::shared_ptr<const QLearner>, std::string> Studio::shown_learner() const {
  // A kept episode of the training that has ended: that training's tables, whatever drives the
  // live robot (before, a replayed training episode showed the loaded policy's).
  const bool kept = view_.source == ViewSource::episode &&
                    std::any_of(training_.listed.begin(), training_.listed.end(),
                                [this](const auto& entry) { return entry.second == view_.episode; });
  auto trainer = training_.worker.finished_trainer();
  if (kept && trainer)
    return {std::shared_ptr<const QLearner>(trainer, &trainer->learner()), "the training that ran this episode"};
  // The policy driving the robot, else the one a finished training left.
  if (policies_.in_use.learner) return {policies_.in_use.learner, policies_.in_use.name};
  if (trainer)
    return {std::shared_ptr<const QLearner>(trainer, &trainer->learner()), "trained in the studio (not driving)"};
  return {nullptr, ""};
}

QView Studio::q_view() {
  QView q;
  const ShownEpisode s = shown();
  const std::uint32_t state = s.frame->state_index;
  const TrainingPhase phase = training_.worker.phase();
  if (phase == TrainingPhase::running || phase == TrainingPhase::paused) {
    training_.worker.request_q(state, training_.want_coverage);
    training_.q = training_.worker.q_snapshot();
    if (!training_.q.valid) return q;
    q.valid = true;
    q.source = "training in progress (refreshed between episodes)";
    q.table_count = training_.q.table_count;
    q.layout = q.table_count == 1 ? ActionLayout::joint : ActionLayout::per_parameter;
    q.rows = training_.q.rows;
    q.counts = training_.q.counts;
    q.trusted_updates = training_.q.trusted_updates;
    q.state = training_.q.state;
    q.visits = training_.q.visits;
    q.coverage = &training_.q.visit_counts;
    return q;
  }
  auto [learner, source] = shown_learner();
  if (learner && learner != policies_.in_use.learner && policies_.coverage.size() != kStateCount) {
    policies_.coverage.resize(kStateCount);
    for (std::uint32_t x = 0; x < kStateCount; ++x) policies_.coverage[x] = learner->tables().visits(x);
  }
  if (!learner) return q;
  const QTables& t = learner->tables();
  q.valid = true;
  q.source = source;
  q.table_count = t.table_count();
  q.layout = t.layout();
  // A policy trained with --state-extras keeps a row per situation ahead as well.
  const std::uint32_t row = learner->table_state(state, s.frame->ahead);
  for (int i = 0; i < q.table_count; ++i) {
    q.rows[static_cast<std::size_t>(i)] = t.row(i, row);
    q.counts[static_cast<std::size_t>(i)] = t.update_counts(i, row);
  }
  q.trusted_updates = learner->config().trusted_updates;
  q.state = state;
  q.visits = t.visits(row);
  // The coverage counted is the driving policy's (or, with none, the finished training's).
  q.coverage = policies_.in_use.learner && learner != policies_.in_use.learner ? nullptr : &policies_.coverage;
  return q;
}

}  // namespace sfgm::studio
