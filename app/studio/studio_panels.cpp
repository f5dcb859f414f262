// The panels around the viewport and the overlays on it (one frame's UI).
#include <GLFW/glfw3.h>
#include <imgui.h>

#include <algorithm>
#include <array>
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

// The docked panels draw no background of their own: render_frame clears the window to their
// colour (a clear costs a software rasteriser nothing per pixel; ImGui's textured, blended
// background quads over half the window cost it several milliseconds a frame).
constexpr ImGuiWindowFlags kPanelFlags = ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize |
                                         ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoSavedSettings |
                                         ImGuiWindowFlags_NoBringToFrontOnFocus | ImGuiWindowFlags_NoBackground;

std::vector<HelpRow> mouse_help() {
  return {{"Wheel", "zoom about the cursor"},
          {"Middle / right drag", "pan"},
          {"Left drag on a person or the partner", "drag to perturb: hold it while the live episode runs"},
          {"Click on the robot, the partner or a person",
           "pin it in the Inspector (its live values); a click on empty floor or Esc unpins"},
          {"Left drag with the ruler on (M)", "measure a distance (m) and its angle; Esc leaves the ruler"},
          {"Esc", "close the open menu, the file browser or this help"}};
}

std::vector<HelpRow> simulate_help() {
  std::vector<HelpRow> rows = mouse_help();
  for (HelpRow& r : state_code_help()) rows.push_back(std::move(r));
  return rows;
}

}  // namespace

void Studio::frame_panels() {
  report_.plots.clear();
  if (settings_.follow_robot && !edit_->active())  // the camera on the robot shown, at its zoom
    camera_.set(shown().frame->robot.position, camera_.pixels_per_m());
  const TrainingPhase phase = training_.worker.phase();
  const std::string was_open = report_.menu_open;
  report_.menu_open = table_.draw_menu_bar(edit_->active(), panels_.escape_closes_menu);
  panels_.escape_closes_menu = false;
  // A menu just closed (Esc, an item, a click elsewhere): ImGui 1.86 keeps keyboard
  // navigation on the menu bar, so the next hover reopens a menu and the click meant to open
  // it closes it again. Dropping the focus ends that state; the next click opens a menu.
  // (Not when the item just opened a file browser: its path field has the keyboard.)
  const bool dialog_opening = dialogs_.path.dialog && dialogs_.path.dialog->just_opened;
  if (!was_open.empty() && report_.menu_open.empty() && !dialog_opening) ImGui::SetWindowFocus(nullptr);
  draw_path_prompt(dialogs_.path, actions_, settings_.recent_files);
  report_.help_rows = actions_.show_help
                          ? table_.help_rows(edit_->active(), edit_->active() ? EditMode::key_help() : simulate_help())
                          : std::vector<HelpRow>{};
  draw_help_windows(actions_, report_.help_rows, edit_->active());
  edit_->draw_modals();
  draw_quit_prompt();
  const ShownEpisode s = shown();
  draw_docked_panels(s, phase);
  draw_viewport_overlays(s);
  if (!edit_->active()) draw_outcome_banner(s);
  draw_export_progress();
}

// The left and right panels and the timeline, docked round the viewport (or the icon strips).
void Studio::draw_docked_panels(const ShownEpisode& s, TrainingPhase phase) {
  const ImGuiIO& io = ImGui::GetIO();
  const render::ScreenRect& vp = camera_.viewport();
  const bool compact = compact_panels();
  if (compact) draw_compact_strips(s, phase);
  if (settings_.show_left_panel && !compact) {
    ImGui::SetNextWindowPos(ImVec2(0, vp.y));
    ImGui::SetNextWindowSize(ImVec2(vp.x, vp.height));
    if (ImGui::Begin("##left", nullptr, kPanelFlags | ImGuiWindowFlags_NoTitleBar)) {
      if (edit_->active())
        edit_->draw_left_panel(camera_);
      else
        edit_->draw_mode_switch();
      if (!edit_->active() && ImGui::CollapsingHeader("Simulation", ImGuiTreeNodeFlags_DefaultOpen))
        draw_simulation_panel(steps_, *live_, policies_.in_use, actions_, live_cursor());
      if (!edit_->active() && ImGui::CollapsingHeader("Layers", ImGuiTreeNodeFlags_DefaultOpen))
        draw_layers_panel(settings_.layers, settings_, scene_.palette);
      if (!edit_->active() && ImGui::CollapsingHeader("Episodes", ImGuiTreeNodeFlags_DefaultOpen))
        draw_episode_list(session_.episodes, view_, !live_->done());
    }
    ImGui::End();
  }
  if (settings_.show_right_panel && !compact) {
    const float x = vp.x + vp.width;
    ImGui::SetNextWindowPos(ImVec2(x, vp.y));
    ImGui::SetNextWindowSize(ImVec2(io.DisplaySize.x - x, vp.height));
    if (ImGui::Begin("##right", nullptr, kPanelFlags | ImGuiWindowFlags_NoTitleBar)) {
      if (edit_->active()) {
        edit_->draw_right_panel();
      } else {
        draw_right_tabs(s, phase);
      }
    }
    ImGui::End();
  }
  if (settings_.show_timeline) {
    ImGui::SetNextWindowPos(ImVec2(0, vp.y + vp.height));
    ImGui::SetNextWindowSize(ImVec2(io.DisplaySize.x, io.DisplaySize.y - vp.y - vp.height));
    if (ImGui::Begin("##timeline", nullptr, kPanelFlags | ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoScrollbar)) {
      if (edit_->active())
        edit_->draw_status_bar(camera_);
      else
        draw_timeline(view_, s.frame_count, s.trajectory, s.frame->time_s, steps_, actions_, tools_.jump,
                      s.label + replay_window_text(*s.scenario, s.frame->time_s));
    }
    ImGui::End();
  }
}

// The viewport's overlays (labels, legend, the edit mode's), the status line and the notice.
void Studio::draw_viewport_overlays(const ShownEpisode& s) {
  const ImGuiIO& io = ImGui::GetIO();
  const render::ScreenRect& vp = camera_.viewport();
  ImDrawList* overlay = ImGui::GetBackgroundDrawList();
  overlay->PushClipRect(ImVec2(vp.x, vp.y), ImVec2(vp.x + vp.width, vp.y + vp.height), true);
  if (edit_->active()) {
    draw_scale_bar(overlay, camera_);
  } else {
    const bool over_viewport = !io.WantCaptureMouse;
    const ImVec2 mouse = over_viewport ? io.MousePos : ImVec2(-1e6f, -1e6f);
    report_.zone_labels.clear();
    begin_viewport_overlay();
    OverlayOptions options = overlay_options();
    options.banner_px = outcome_banner_px(s);
    options.drag_name = drag_.name();
    if (ghosts_in_view())
      for (const GhostRun& g : ghosts_.runs())
        if (ghosts_.shown(g.source.name))
          options.ghost_robots.push_back(
              {g.source.name, g.sim->frame(std::min(view_.cursor, g.sim->frame_count() - 1)).robot});
    draw_scene_overlays(scene_.overlay.get(), camera_, *s.scenario, *s.frame, settings_.layers, scene_view(), mouse,
                        options, &report_.zone_labels, &report_.hovered, &report_.label_boxes);
  }
  const bool watching_training =
      view_.source == ViewSource::training &&
      (training_.phase_seen == TrainingPhase::running || training_.phase_seen == TrainingPhase::paused);
  char status[160];
  std::snprintf(status, sizeof status, "%s  |  frame %d  t %.1f s  |  %s %.1fx  |  %.0f fps", s.scenario->name.c_str(),
                s.frame->index, s.frame->time_s,
                watching_training ? "training"
                : steps_.paused() ? "paused"
                                  : "playing",
                steps_.speed(), static_cast<double>(timing_.fps));
  if (edit_->active()) {
    edit_->draw_overlay(overlay, camera_);
    std::snprintf(status, sizeof status, "EDIT  %s  |  E: back to simulate", edit_->status_text().c_str());
  }
  draw_tool_overlays(overlay, s);
  report_.status_line = status;
  draw_viewport_status(overlay, camera_, timing_.now_s < panels_.notice_until_s ? panels_.notice : report_.status_line);
  overlay->PopClipRect();
}

void Studio::draw_right_tabs(const ShownEpisode& s, TrainingPhase phase) {
  if (ImGui::BeginTabBar("tabs")) {
    auto tab_flags = [this](const char* name) {
      return panels_.select_tab == name ? ImGuiTabItemFlags_SetSelected : ImGuiTabItemFlags_None;
    };
    if (ImGui::BeginTabItem("Inspector", nullptr, tab_flags("inspector"))) {
      if (s.trajectory != nullptr && ImGui::IsWindowAppearing()) metrics_.valid = false;
      const std::size_t end = s.history.end;
      const bool stale = !metrics_.valid || metrics_.source != view_.source || metrics_.episode != view_.episode ||
                         metrics_.end != end;
      // Metrics need a path: at least two recorded frames.
      if (stale && end < 2) metrics_.valid = false;
      if (s.trajectory != nullptr && end >= 2 && stale &&
          (steps_.paused() || timing_.now_s - metrics_.computed_at_s > 0.5)) {
        metrics_.metrics = compute_metrics(trajectory_prefix(*s.trajectory, end));
        metrics_.source = view_.source;
        metrics_.episode = view_.episode;
        metrics_.end = end;
        metrics_.computed_at_s = timing_.now_s;
        metrics_.valid = true;
      }
      if (tools_.pin) draw_pinned_section(s);
      draw_inspector(*s.frame, shown_reward(s), metrics_, s.label);
      ImGui::EndTabItem();
    }
    if (ImGui::BeginTabItem("Q-values", nullptr, tab_flags("q-values"))) {
      draw_qvalues(q_view(), *s.frame, training_.want_coverage);
      ImGui::EndTabItem();
    }
    report_.force_plot_frames = -1;
    if (ImGui::BeginTabItem("Forces", nullptr, tab_flags("forces"))) {
      report_.force_plot_frames =
          draw_force_panel(s.trajectory, s.trajectory != nullptr ? s.trajectory->frames.size() : 0, view_.cursor,
                           scene_.palette, report_.plots);
      ImGui::EndTabItem();
    }
    if (ImGui::BeginTabItem("Compare", nullptr, tab_flags("compare"))) {
      draw_compare_panel();
      ImGui::EndTabItem();
    }
    if (ImGui::BeginTabItem("Training", nullptr, tab_flags("training"))) {
      const auto kept = training_.worker.recordings();
      int picked = -1;
      draw_training_panel(
          training_.inputs, training_.plots, phase, training_.worker.target_episodes(),
          training_.worker.finished_trainer() != nullptr, actions_, report_.plots,
          [&] { picked = draw_kept_training_episodes(kept, training_.worker.recordings_bytes(), training_.active()); });
      if (picked >= 0) play_kept_training_episode(*kept[static_cast<std::size_t>(picked)]);
      ImGui::EndTabItem();
    }
    ImGui::EndTabBar();
    panels_.select_tab.clear();
  }
}

bool Studio::compact_panels() const { return ImGui::GetIO().DisplaySize.x < 1000.0f * panels_.ui_scale; }

float Studio::compact_strip_width() const { return ImGui::GetFrameHeight() * 1.5f + 8.0f; }

void Studio::draw_compact_strips(const ShownEpisode& s, TrainingPhase phase) {
  // Under 1000 px the side panels fold into strips of icons (letters: ImGui's default font
  // has no symbols); a click opens that section over the viewport, another closes it.
  const render::ScreenRect& vp = camera_.viewport();
  const float strip = compact_strip_width();
  const ImVec2 button(strip - 8.0f, ImGui::GetFrameHeight() * 1.5f);
  constexpr ImGuiWindowFlags kStrip = kPanelFlags | ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoScrollbar;
  // Simulate mode: its sections and tabs; edit mode: the editor's two panels.
  using Items = std::vector<std::array<const char*, 2>>;
  static const Items kSimulateLeft = {{"S", "Simulation"}, {"L", "Layers"}, {"E", "Episodes"}};
  static const Items kSimulateRight = {
      {"I", "inspector"}, {"Q", "q-values"}, {"F", "forces"}, {"C", "compare"}, {"T", "training"}};
  static const Items kEditLeft = {{"T", "Tools"}};
  static const Items kEditRight = {{"P", "Properties"}};
  const bool editing = edit_->active();
  const Items& kLeft = editing ? kEditLeft : kSimulateLeft;
  const Items& kRight = editing ? kEditRight : kSimulateRight;
  // A mode switch keeps what was open only where the other mode has it.
  if (panels_.compact_left >= static_cast<int>(kLeft.size())) panels_.compact_left = -1;
  if (panels_.compact_right >= static_cast<int>(kRight.size())) panels_.compact_right = -1;
  auto icons = [&](const char* id, float x, const Items& items, int& open, bool right) {
    ImGui::SetNextWindowPos(ImVec2(x, vp.y));
    ImGui::SetNextWindowSize(ImVec2(strip, vp.height));
    ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(4.0f, 6.0f));
    if (ImGui::Begin(id, nullptr, kStrip)) {
      for (int i = 0; i < static_cast<int>(std::size(items)); ++i) {
        const bool on = open == i;
        if (on) ImGui::PushStyleColor(ImGuiCol_Button, ImGui::GetStyleColorVec4(ImGuiCol_ButtonActive));
        if (ImGui::Button(items[i][0], button)) {
          open = on ? -1 : i;
          if (right && !on && !editing) panels_.select_tab = items[i][1];
        }
        if (on) ImGui::PopStyleColor();
        if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", items[i][1]);
      }
    }
    ImGui::End();
    ImGui::PopStyleVar();
  };
  if (settings_.show_left_panel) icons("##left_icons", 0.0f, kLeft, panels_.compact_left, false);
  if (settings_.show_right_panel) icons("##right_icons", vp.x + vp.width, kRight, panels_.compact_right, true);
  constexpr ImGuiWindowFlags kPop = ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
                                    ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoTitleBar;
  report_.compact_open.clear();
  if (settings_.show_left_panel && panels_.compact_left >= 0) {
    ImGui::SetNextWindowPos(ImVec2(vp.x, vp.y));
    ImGui::SetNextWindowSize(ImVec2(std::min(300.0f * panels_.ui_scale, vp.width * 0.85f), vp.height));
    if (ImGui::Begin("##left_open", nullptr, kPop)) {
      ImGui::TextDisabled("%s", kLeft[panels_.compact_left][1]);
      ImGui::Separator();
      if (editing) edit_->draw_left_panel(camera_);
      if (!editing && panels_.compact_left == 0)
        draw_simulation_panel(steps_, *live_, policies_.in_use, actions_, live_cursor());
      if (!editing && panels_.compact_left == 1) draw_layers_panel(settings_.layers, settings_, scene_.palette);
      if (!editing && panels_.compact_left == 2) draw_episode_list(session_.episodes, view_, !live_->done());
    }
    ImGui::End();
    report_.compact_open = std::string("left:") + kLeft[panels_.compact_left][1];
  }
  if (settings_.show_right_panel && panels_.compact_right >= 0) {
    const float w = std::min(370.0f * panels_.ui_scale, vp.width * 0.85f);
    ImGui::SetNextWindowPos(ImVec2(vp.x + vp.width - w, vp.y));
    ImGui::SetNextWindowSize(ImVec2(w, vp.height));
    if (ImGui::Begin("##right_open", nullptr, kPop)) {
      if (editing)
        edit_->draw_right_panel();
      else
        draw_right_tabs(s, phase);
    }
    ImGui::End();
    report_.compact_open = std::string("right:") + kRight[panels_.compact_right][1];
  }
}

std::array<float, 4> Studio::outcome_banner_px(const ShownEpisode& s) const {
  if (edit_->active() || s.trajectory == nullptr || s.trajectory->status == EpisodeStatus::running ||
      s.frame_count == 0 || view_.cursor + 1 < s.frame_count)
    return {};
  // Its size as ImGui lays it out: the text and its small buttons on one line, in the window's
  // padding; centred at the top, or under the export's progress box while one runs (a box of
  // two frame rows at the right, which it would cover).
  const ImGuiStyle& style = ImGui::GetStyle();
  auto button = [&style](const char* text) { return ImGui::CalcTextSize(text).x + 2.0f * style.FramePadding.x; };
  float w = ImGui::CalcTextSize(outcome_text(*s.trajectory, *s.scenario).c_str()).x + style.ItemSpacing.x +
            button("replay") + 2.0f * style.WindowPadding.x;
  if (s.trajectory->status == EpisodeStatus::collision) w += style.ItemSpacing.x + button("jump to it (C)");
  const float h = ImGui::GetFrameHeight() + 2.0f * style.WindowPadding.y;
  const render::ScreenRect& vp = camera_.viewport();
  const float top = export_
                        ? vp.y + 36.0f + 2.0f * ImGui::GetFrameHeightWithSpacing() + 2.0f * style.WindowPadding.y + 6.0f
                        : vp.y + 44.0f;
  const float x0 = vp.x + vp.width * 0.5f - w * 0.5f;
  return {x0, top, x0 + w, top + h};
}

void Studio::draw_outcome_banner(const ShownEpisode& s) {
  // At the end of a finished episode: what happened, with a jump to the cause.
  report_.outcome.clear();
  const std::array<float, 4> box = outcome_banner_px(s);
  if (box[2] <= box[0]) return;
  report_.outcome = outcome_text(*s.trajectory, *s.scenario);
  ImGui::SetNextWindowPos(ImVec2(box[0], box[1]), ImGuiCond_Always);
  ImGui::SetNextWindowBgAlpha(0.88f);
  const bool good = s.trajectory->status == EpisodeStatus::success;
  ImGui::PushStyleColor(ImGuiCol_WindowBg,
                        good ? ImVec4(0.12f, 0.35f, 0.18f, 0.9f) : ImVec4(0.45f, 0.12f, 0.12f, 0.9f));
  if (ImGui::Begin("##outcome", nullptr,
                   ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_AlwaysAutoResize |
                       ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoFocusOnAppearing |
                       ImGuiWindowFlags_NoNav)) {
    ImGui::TextUnformatted(report_.outcome.c_str());
    if (s.trajectory->status == EpisodeStatus::collision) {
      ImGui::SameLine();
      if (ImGui::SmallButton("jump to it (C)")) actions_.request(Command::jump_collision);
    }
    ImGui::SameLine();
    if (ImGui::SmallButton("replay")) actions_.request(Command::first_frame);
  }
  ImGui::End();
  ImGui::PopStyleColor();
}

}  // namespace sfgm::studio
