// Simulation controls, layers with their legend, the session's episode list, the timeline.
#include <imgui.h>

#include <algorithm>
#include <cstdio>

#include "app/studio/panels.hpp"

namespace sfgm::studio {
namespace {

ImVec4 to_imgui(const Color& c, float alpha = -1.0f) { return {c.r, c.g, c.b, alpha < 0 ? c.a : alpha}; }

void swatch(const Color& c) {
  ImGui::ColorButton("##swatch", to_imgui(c, 1.0f), ImGuiColorEditFlags_NoTooltip | ImGuiColorEditFlags_NoDragDrop,
                     ImVec2(ImGui::GetTextLineHeight(), ImGui::GetTextLineHeight()));
  ImGui::SameLine();
}

void layer_row(const char* label, const char* key, bool& on, const Color& color) {
  ImGui::PushID(label);
  swatch(color);
  ImGui::Checkbox(label, &on);
  if (key != nullptr) {
    ImGui::SameLine(ImGui::GetContentRegionAvail().x + ImGui::GetCursorPosX() - ImGui::CalcTextSize(key).x -
                    ImGui::GetStyle().ItemSpacing.x);
    ImGui::TextDisabled("%s", key);
  }
  ImGui::PopID();
}

}  // namespace

LiveFrameText live_frame_text(const LiveSimulation& live, std::size_t cursor) {
  const std::size_t shown = std::min(cursor, live.frame_count() - 1);
  const bool at_head = shown + 1 >= live.frame_count();
  // Before the head the episode had not ended yet, whatever became of it later.
  const char* status = at_head ? status_name(live.status()) : status_name(EpisodeStatus::running);
  char buf[160];
  LiveFrameText out;
  std::snprintf(buf, sizeof buf, "seed %llu   %s", static_cast<unsigned long long>(live.seed()), status);
  out.status = buf;
  std::snprintf(buf, sizeof buf, "t = %.1f s of %.0f s", live.frame(shown).time_s, live.scenario().time_limit_s);
  out.time = buf;
  if (!at_head) {
    std::snprintf(buf, sizeof buf, "   (head %.1f s)", live.episode().world().time_s());
    out.time += buf;
  }
  return out;
}

void draw_simulation_panel(StepController& steps, const LiveSimulation& live, const Method& policy, Actions& actions,
                           std::size_t cursor) {
  const float w = ImGui::GetContentRegionAvail().x;
  const float bw = (w - 3 * ImGui::GetStyle().ItemSpacing.x) / 4.0f;
  if (ImGui::Button(steps.paused() ? "Play" : "Pause", ImVec2(bw, 0))) steps.toggle();
  ImGui::SameLine();
  if (ImGui::Button("Step", ImVec2(bw, 0))) actions.request(Command::step_forward);
  ImGui::SameLine();
  if (ImGui::Button("Back", ImVec2(bw, 0))) actions.request(Command::step_back);
  ImGui::SameLine();
  if (ImGui::Button("Reset", ImVec2(bw, 0))) actions.request(Command::reset);
  float speed = static_cast<float>(steps.speed());
  ImGui::SetNextItemWidth(w - ImGui::CalcTextSize("New seed").x - 3 * ImGui::GetStyle().ItemSpacing.x - 8);
  if (ImGui::SliderFloat("##speed", &speed, static_cast<float>(StepController::kMinSpeed),
                         static_cast<float>(StepController::kMaxSpeed), "speed %.1fx", ImGuiSliderFlags_Logarithmic))
    steps.set_speed(speed);
  ImGui::SameLine();
  if (ImGui::Button("New seed")) actions.request(Command::new_seed);
  const LiveFrameText text = live_frame_text(live, cursor);
  ImGui::TextUnformatted(text.status.c_str());
  ImGui::TextUnformatted(text.time.c_str());
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("the frame shown; stepped back, the head is where the live episode is");
  ImGui::TextDisabled("parameters: %s", policy.name.c_str());
}

void draw_layers_panel(SceneLayers& l, StudioSettings& settings, const ScenePalette& p) {
  double& force_scale_m_per_N = settings.force_scale_m_per_N;
  layer_row("Forces at the robot", "1", l.forces, p.forces[static_cast<std::size_t>(ForceTerm::guide)]);
  if (l.forces) {
    ImGui::Indent();
    for (std::size_t i = 0; i < kForceTermCount; ++i) {
      ImGui::PushID(static_cast<int>(i));
      swatch(p.forces[i]);
      bool on = l.force_terms[i];
      if (ImGui::Checkbox(force_term_name(force_term_at(i)), &on)) l.force_terms[i] = on;
      ImGui::PopID();
      if (i % 2 == 0 && i + 1 < kForceTermCount) ImGui::SameLine(ImGui::GetContentRegionAvail().x * 0.5f + 20.0f);
    }
    int length = settings.force_log ? 0 : 1;
    ImGui::TextUnformatted("length");
    ImGui::SameLine();
    ImGui::RadioButton("log", &length, 0);
    ImGui::SameLine();
    ImGui::RadioButton("linear", &length, 1);
    settings.force_log = length == 0;
    if (!settings.force_log) {
      float scale = static_cast<float>(force_scale_m_per_N * 100.0);
      ImGui::SetNextItemWidth(-1);
      if (ImGui::SliderFloat("##force_scale", &scale, 0.05f, 20.0f, "arrows: %.2f m per 100 N",
                             ImGuiSliderFlags_Logarithmic))
        force_scale_m_per_N = scale / 100.0;
    }
    ImGui::Checkbox("F_g, F_guide as velocity (m/s)", &settings.drive_as_velocity);
    ImGui::Checkbox("labels (name, N)", &settings.force_labels);
    ImGui::Unindent();
  }
  layer_row("People's own forces", "9", l.people_forces, p.people_forces[0]);
  layer_row("LRF rays and hits", "2", l.lrf, p.lrf_hit_obstacle);
  layer_row("Proxemic zones (Hall)", "3", l.proxemics, p.social);
  layer_row("Interaction ellipse", "4", l.interaction_ellipse, p.ellipse);
  layer_row("State zones (Fig. 3)", "5", l.state_zones, p.zone_static_active);
  layer_row("Trails", "6", l.trails, p.robot);
  layer_row("Routes", "7", l.routes, p.person);
  layer_row("Robot (P3DX)", nullptr, l.robot, p.robot);
  layer_row("Partner", nullptr, l.partner, p.partner);
  layer_row("People", nullptr, l.people, p.person);
  layer_row("Obstacles", nullptr, l.obstacles, p.obstacle_fill);
  layer_row("Goal", nullptr, l.goal, p.goal);
  ImGui::Checkbox("Name every agent (else on hover)", &settings.agent_labels);
}

void draw_episode_list(const std::vector<SessionEpisode>& episodes, ViewState& view, bool live_running) {
  if (ImGui::Selectable(live_running ? "live episode (running)" : "live episode", view.source == ViewSource::live)) {
    view.source = ViewSource::live;
    view.follow_head = true;
  }
  for (std::size_t i = episodes.size(); i-- > 0;) {
    ImGui::PushID(static_cast<int>(i));
    const bool selected = view.source == ViewSource::episode && view.episode == i;
    if (ImGui::Selectable(episodes[i].label.c_str(), selected)) {
      view.source = ViewSource::episode;
      view.episode = i;
      view.cursor = 0;
      view.follow_head = false;
    }
    ImGui::PopID();
  }
}

std::string replay_window_text(const Scenario& scenario, double time_s) {
  std::string text;
  char buf[96];
  for (const CrowdTracks& c : scenario.crowd_tracks) {
    std::snprintf(buf, sizeof buf, "   track time %.1f s of [%g, %g]", c.window_start_s + time_s, c.window_start_s,
                  c.window_end_s);
    text += buf;
  }
  return text;
}

namespace {

// The typed jump: a frame number or a time, Enter to go; a refusal in red until the next edit.
void draw_jump_field(FrameJumpField& jump, Actions& actions) {
  if (jump.focus) {
    ImGui::SetKeyboardFocusHere();
    jump.focus = false;
  }
  ImGui::SetNextItemWidth(ImGui::GetFontSize() * 6.5f);
  if (ImGui::InputTextWithHint("##jump", "frame, 12.5s", jump.typed.data(), jump.typed.size(),
                               ImGuiInputTextFlags_EnterReturnsTrue | ImGuiInputTextFlags_AutoSelectAll))
    actions.jump_to = std::string(jump.typed.data());
  if (ImGui::IsItemEdited()) jump.error.clear();
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("Jump to a frame (Ctrl+J): a frame number (123) or a time (12.5s), then Enter");
  if (!jump.error.empty()) {
    ImGui::SameLine();
    ImGui::TextColored(ImVec4(1.0f, 0.45f, 0.4f, 1.0f), "%s", jump.error.c_str());
  }
}

}  // namespace

void draw_timeline(ViewState& view, std::size_t frame_count, const Trajectory* trajectory, double time_s,
                   StepController& steps, Actions& actions, FrameJumpField& jump, const std::string& label) {
  const int last = frame_count > 0 ? static_cast<int>(frame_count) - 1 : 0;
  int cursor = static_cast<int>(view.cursor);
  if (ImGui::Button("|<")) {
    view.cursor = 0;
    view.follow_head = false;
  }
  ImGui::SameLine();
  if (ImGui::Button("<")) actions.request(Command::step_back);
  ImGui::SameLine();
  if (ImGui::Button(steps.paused() ? " Play " : "Pause ")) steps.toggle();
  ImGui::SameLine();
  if (ImGui::Button(">")) actions.request(Command::step_forward);
  ImGui::SameLine();
  if (ImGui::Button(">|")) {
    view.cursor = static_cast<std::size_t>(last);
    view.follow_head = true;
  }
  ImGui::SameLine();
  if (ImGui::Button("Collision")) actions.request(Command::jump_collision);
  ImGui::SameLine();
  if (ImGui::Button("Largest turn")) actions.request(Command::jump_heading);
  ImGui::SameLine();
  draw_jump_field(jump, actions);
  if (jump.error.empty()) {
    ImGui::SameLine();
    ImGui::Text("frame %d / %d   t = %.2f s   %s", cursor, last, time_s, label.c_str());
  }

  ImGui::SetNextItemWidth(-1);
  if (ImGui::SliderInt("##scrub", &cursor, 0, last, "frame %d")) {
    view.cursor = static_cast<std::size_t>(cursor);
    view.follow_head = cursor == last;
    steps.pause();
  }
  // Event ticks under the scrubber: collisions (red).
  if (trajectory != nullptr && last > 0) {
    ImDrawList* list = ImGui::GetWindowDrawList();
    const ImVec2 min = ImGui::GetItemRectMin(), max = ImGui::GetItemRectMax();
    const float grab = ImGui::GetStyle().GrabMinSize;
    for (std::size_t i = 0; i < trajectory->frames.size(); ++i) {
      if (trajectory->frames[i].collisions.empty()) continue;
      const float x = min.x + grab * 0.5f + (max.x - min.x - grab) * static_cast<float>(i) / static_cast<float>(last);
      list->AddLine(ImVec2(x, max.y - 4), ImVec2(x, max.y), IM_COL32(255, 70, 80, 255), 3.0f);
    }
  }
}

}  // namespace sfgm::studio
