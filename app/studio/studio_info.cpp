// --info: the frame report (core/frame_report.hpp) of what the studio shows, from the notes the
// frame took while drawing and the state shown.
#include <imgui.h>

#include "app/studio/studio_app.hpp"

namespace sfgm::studio {

void Studio::fill_report_view(FrameReport& r, const ShownEpisode& s) const {
  r.scenario = s.scenario;
  r.frame = s.frame;
  r.global_path = s.global_path;
  r.to_screen = [this](const Vec2& world) { return camera_.world_to_screen(world); };
  const render::ScreenRect& vp = camera_.viewport();
  r.camera_center = camera_.center();
  r.pixels_per_m = camera_.pixels_per_m();
  r.viewport = {vp.x, vp.y, vp.width, vp.height};
  r.display = {ImGui::GetIO().DisplaySize.x, ImGui::GetIO().DisplaySize.y};
  r.layers = settings_.layers;
  r.view = scene_view();
  r.palette = scene_.palette;
  if (settings_.show_legend && !edit_->active()) {
    const std::vector<LegendEntry> ghost_entries = overlay_options().ghosts;
    r.legend_px =
        std::array<float, 4>{vp.x, vp.y + vp.height - legend_strip_height(settings_.layers, vp.width, ghost_entries),
                             vp.x + vp.width, vp.y + vp.height};
    for (const LegendEntry& e : legend_entries(settings_.layers, scene_.palette, ghost_entries))
      r.legend.push_back(e.name);
  }
  if (!r.outcome.empty()) r.outcome_px = outcome_banner_px(s);
  r.reward = shown_reward(s);
  r.preview = s.preview;
  if (!edit_->active()) r.timeline_label = s.label + replay_window_text(*s.scenario, s.frame->time_s);
}

void Studio::fill_report_state(FrameReport& r, const ShownEpisode& s) const {
  r.source = view_.source == ViewSource::live ? "live" : view_.source == ViewSource::episode ? "episode" : "training";
  r.cursor = view_.cursor;
  r.episode = view_.episode;
  r.frame_count = s.frame_count;
  r.live_scenario = live_->scenario().name;
  r.live_seed = live_->seed();
  r.editor_scenario = edit_->session().scenario().name;
  r.editor = edit_->info();
  r.edit_mode = edit_->active();
  r.paused = steps_.paused();
  r.speed = steps_.speed();
  for (const SessionEpisode& e : session_.episodes) r.episode_labels.push_back(e.label);
  r.file_dialog = dialogs_.path.dialog ? file_dialog_info(*dialogs_.path.dialog) : nlohmann::json(nullptr);
  r.export_job = nullptr;
  if (export_) {
    const ExportProgress p = export_->job->progress();
    r.export_job = {{"output", export_->job->plan().output.string()},
                    {"submitted", p.submitted},
                    {"encoded", p.encoded},
                    {"total", p.total}};
  }
  r.ghosts = ghosts_json(ghosts_, view_.cursor);
  r.ghost_trial = nullptr;
  if (ghost_episode_) {
    const SessionEpisode& e = session_.episodes[*ghost_episode_];
    r.ghost_trial = {{"episode", *ghost_episode_},
                     {"label", e.label},
                     {"scenario", e.recording->scenario.name},
                     {"seed", e.recording->trajectory.seed},
                     {"frames", e.recording->trajectory.frames.size()},
                     {"in_view", ghosts_in_view()}};
  }
  r.compare_frames =
      compare_end() == static_cast<std::size_t>(-1) ? nlohmann::json("all") : nlohmann::json(compare_end());
  const LiveFrameText live_text = live_frame_text(*live_, live_cursor());
  r.simulation_panel = {{"status", live_text.status}, {"time", live_text.time}};
  r.compact_panels = compact_panels();
  r.drag = drag_.name();
  r.pinned = tools_.pin ? pinned_json(pinned_values(*s.frame, *s.scenario, *tools_.pin), *s.frame, *tools_.pin)
                        : nlohmann::json(nullptr);
  r.ruler = ruler_json(tools_.ruler);
  r.jump = {{"typed", std::string(tools_.jump.typed.data())}, {"error", tools_.jump.error}};
  r.perturbed_steps = live_->perturbed_steps();
  r.notice = timing_.now_s < panels_.notice_until_s ? panels_.notice : std::string();
  r.follow_robot = settings_.follow_robot;
  r.loop_playback = settings_.loop_playback;
  r.pause_on_collision = settings_.pause_on_collision;
  r.unsaved_prompt = dialogs_.unsaved == UnsavedAsk::quit           ? "quit"
                     : dialogs_.unsaved == UnsavedAsk::new_training ? "new_training"
                                                                    : "";
}

void Studio::fill_report_training(FrameReport& r) const {
  r.training = &training_.plots;
  r.training_phase = training_phase_name(training_.phase_seen);
  r.training_run = training_.run;
  r.driving = policies_.in_use.name;
  r.q_source = training_.active() ? std::string("training in progress") : shown_learner().second;
  r.training_kept = training_.worker.recordings().size();
  r.training_kept_bytes = training_.worker.recordings_bytes();
  if (!training_.playing_acked) r.training_playing = session_.episodes[training_.playing_episode].label;
}

nlohmann::json Studio::info() const {
  const ShownEpisode s = shown();
  FrameReport r = report_;  // what this frame drew, and what it shows
  fill_report_view(r, s);
  fill_report_state(r, s);
  fill_report_training(r);
  return to_json(r);
}

}  // namespace sfgm::studio
