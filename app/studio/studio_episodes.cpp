// The episodes the studio shows: the live one, the session's list, opened files, the policy in use.
#include <GLFW/glfw3.h>
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>

#include "app/studio/export.hpp"
#include "app/studio/studio_app.hpp"
#include "core/base/source_dir.hpp"
#include "core/io/policy_io.hpp"
#include "core/io/scenario_io.hpp"
#include "render/framebuffer_capture.hpp"
#include "render/grid.hpp"

namespace sfgm::studio {
namespace {

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

}  // namespace

void Studio::use_policy(std::shared_ptr<const QLearner> learner, const std::string& name) {
  policies_.in_use = learner ? greedy_policy_method(learner, name) : fixed_levels_method(mid_levels(), name);
  policies_.coverage.clear();
  if (learner) {
    policies_.coverage.resize(kStateCount);
    for (std::uint32_t x = 0; x < kStateCount; ++x) policies_.coverage[x] = learner->tables().visits(x);
  }
  live_->set_source(current_source(), name);
  refresh_ghosts();
}

// The live episode's source draws nothing (greedy or fixed levels): the seed is unused.
std::shared_ptr<ParameterSource> Studio::current_source() const { return policies_.in_use.source(0); }

void Studio::open_scenario(Scenario scenario, const std::string& path) {
  archive_live_episode();
  const std::shared_ptr<ParameterSource> source = current_source();
  const std::uint64_t seed = scenario.seed;
  live_ = std::make_unique<LiveSimulation>(std::move(scenario), seed, source);
  live_->set_source(source, policies_.in_use.name);
  session_.live_archived = false;
  session_.scenario_path = path;
  view_ = ViewState{};
  actions_.fit = true;
}

bool Studio::open_file(const std::string& path) {
  try {
    if (ends_with(path, ".jsonl")) {
      // A recording is whole: the live episode, the title, the editor (E) and B all take the
      // recorded scenario and seed, not whatever was open before.
      auto recording = std::make_shared<RecordedEpisode>(read_trajectory(path));
      Scenario scenario = recording->scenario;
      open_scenario(std::move(scenario), "");
      live_->reset(recording->trajectory.seed);
      session_.replay_name = std::filesystem::path(path).filename().string();
      if (edit_ && !edit_->session().dirty()) edit_->session().open(recording->scenario, "");
      SessionEpisode e;
      e.label = session_.replay_name + ": " + status_name(recording->trajectory.status);
      e.recording = recording;
      session_.episodes.push_back(std::move(e));
      view_.source = ViewSource::episode;
      view_.episode = session_.episodes.size() - 1;
      view_.cursor = 0;
      view_.follow_head = false;
      steps_.pause();
      actions_.fit = true;
    } else {
      open_scenario(load_scenario(path), path);
      session_.replay_name.clear();
    }
    settings_.add_recent(path);
    return true;
  } catch (const std::exception& e) {
    notify(e.what());
    return false;
  }
}

void Studio::archive_live_episode() {
  if (live_ == nullptr || session_.live_archived || live_->trajectory().frames.empty()) return;
  auto recording = std::make_shared<RecordedEpisode>();
  recording->scenario = live_->scenario();
  recording->trajectory = live_->trajectory();
  SessionEpisode e;
  e.label =
      "live " + live_->scenario().name + " seed " + std::to_string(live_->seed()) + ": " + status_name(live_->status());
  e.recording = recording;
  session_.episodes.push_back(std::move(e));
  session_.live_archived = true;
}

Studio::ShownEpisode Studio::shown() const {
  ShownEpisode s;
  if (view_.source == ViewSource::episode && view_.episode < session_.episodes.size() &&
      !session_.episodes[view_.episode].recording->trajectory.frames.empty()) {
    const RecordedEpisode& r = *session_.episodes[view_.episode].recording;
    s.scenario = &r.scenario;
    s.trajectory = &r.trajectory;
    s.frame_count = r.trajectory.frames.size();
    const std::size_t i = std::min(view_.cursor, s.frame_count - 1);
    s.frame = &r.trajectory.frames[i];
    s.history = {&r.trajectory.frames, i + 1};
    if (i > 0) s.previous = &r.trajectory.frames[i - 1];
    s.global_path = &session_.path_cache.path_for(r.scenario);
    s.label = session_.episodes[view_.episode].label;
    return s;
  }
  if (view_.source == ViewSource::training && training_.has_frame &&
      training_.frame.scenario < training_.worker.scenarios().size()) {
    s.scenario = &training_.worker.scenarios()[training_.frame.scenario];
    s.frame = &training_.frame.frame;
    s.frame_count = static_cast<std::size_t>(std::max(training_.frame.frame.index, 0)) + 1;
    s.history = {&training_.trail, training_.trail.size()};
    s.global_path = &session_.path_cache.path_for(*s.scenario);
    s.label = "training episode " + std::to_string(training_.frame.episode + 1) + " (live)";
    return s;
  }
  s.scenario = &live_->scenario();
  s.trajectory = &live_->trajectory();
  s.frame_count = live_->frame_count();
  const std::size_t i = std::min(view_.cursor, s.frame_count - 1);
  s.frame = &live_->frame(i);
  s.history = {&live_->trajectory().frames, std::min(i + 1, live_->trajectory().frames.size())};
  if (i > 0) s.previous = &live_->frame(i - 1);
  s.preview = i >= live_->trajectory().frames.size();
  s.global_path = &live_->episode().planned_path().points;
  s.label = "live " + live_->scenario().name + " seed " + std::to_string(live_->seed());
  return s;
}

ShownReward Studio::shown_reward(const ShownEpisode& s) {
  ShownReward r;
  if (s.previous != nullptr) r.into = &s.previous->reward;
  if (!s.preview) r.from = &s.frame->reward;
  return r;
}

bool Studio::load_policy_file(const std::string& path) {
  try {
    auto policy = std::make_shared<Policy>(load_policy(path));
    policies_.loaded = policy;
    use_policy(std::shared_ptr<const QLearner>(policy, &policy->learner),
               "policy " + std::filesystem::path(path).filename().string());
    return true;
  } catch (const std::exception& e) {
    notify(e.what());
    return false;
  }
}

void Studio::branch_here() {
  const std::size_t k = view_.cursor;
  if (view_.source == ViewSource::episode && view_.episode < session_.episodes.size()) {
    // A replay: the live episode becomes the recorded one up to the frame shown, then goes
    // on with the parameter source now selected.
    const RecordedEpisode& r = *session_.episodes[view_.episode].recording;
    if (k >= r.trajectory.frames.size()) return;
    archive_live_episode();
    live_ = std::make_unique<LiveSimulation>(r.scenario, r.trajectory.seed, current_source());
    live_->set_source(current_source(), policies_.in_use.name);
    live_->replay_decisions(r.trajectory.frames, k);
    session_.live_archived = false;
    view_ = ViewState{};
    view_.cursor = live_->frame_count() - 1;
    notify("continuing the recording from frame " + std::to_string(k) + " with " + live_->source_name());
    return;
  }
  // The episode as it was stays in the episode list; the live one goes on from here.
  if (view_.source == ViewSource::live && k < static_cast<std::size_t>(live_->episode().decisions())) {
    archive_live_episode();
    live_->branch_at(k);
    session_.live_archived = false;
    view_.follow_head = true;
    notify("continuing from frame " + std::to_string(k) + " with " + live_->source_name());
  } else {
    notify("step back in the live episode first: the frame shown is its head");
  }
}

bool Studio::save_trained_policy(const std::string& path) {
  try {
    if (auto trainer = training_.worker.finished_trainer()) {
      save_policy(policy_from_trainer(*trainer), path);
      training_.unsaved = false;
    } else if (policies_.loaded) {
      save_policy(*policies_.loaded, path);
    } else {
      throw std::runtime_error("no policy to save: train or load one first");
    }
    notify("saved " + path);
    return true;
  } catch (const std::exception& e) {
    notify(e.what());
    return false;
  }
}

}  // namespace sfgm::studio
