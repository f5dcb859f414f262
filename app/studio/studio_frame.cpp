// One frame of the studio, the recipe's first steps: input (keys through the action table,
// the viewport's mouse), the queued actions at a safe point, and the advance (play, step,
// replay). Panels: studio_panels.cpp; scene: studio_scene.cpp; training: studio_training.cpp.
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
#include "core/io/scenario_save_as.hpp"
#include "core/io/trajectory_io.hpp"
#include "editor/file_name.hpp"
#include "render/framebuffer_capture.hpp"
#include "render/grid.hpp"

namespace sfgm::studio {
void Studio::notify(const std::string& message) {
  panels_.notice = message;
  panels_.notice_until_s = timing_.now_s + 5.0;
  std::cerr << "sfgm-studio: " << message << "\n";
}

void Studio::frame_input() {
  const ImGuiIO& io = ImGui::GetIO();
  // Every press since the last frame (short taps included), unless a text field has focus.
  std::vector<KeyPress> presses = window_->keys.take();
  if (!report_.menu_open.empty()) {
    // Esc closes the open menu (and does nothing else): taken from the queue, so a short tap counts.
    const auto esc =
        std::find_if(presses.begin(), presses.end(), [](const KeyPress& p) { return p.key == GLFW_KEY_ESCAPE; });
    if (esc != presses.end()) {
      panels_.escape_closes_menu = true;
      presses.erase(esc);
    }
  }
  if (report_.menu_open.empty() && !dialogs_.path.dialog && actions_.show_help) {
    // Esc closes the F1 help (the file browser closes itself on Esc: its field has the keys).
    const auto esc =
        std::find_if(presses.begin(), presses.end(), [](const KeyPress& p) { return p.key == GLFW_KEY_ESCAPE; });
    if (esc != presses.end()) {
      actions_.show_help = false;
      presses.erase(esc);
    }
  }
  if (io.WantCaptureKeyboard || io.WantTextInput) presses.clear();
  // The editor's keys first in edit mode (they reuse letters); the table then runs the
  // studio's actions whose keys work in the current mode.
  const bool editing = edit_->active();
  table_.dispatch(presses, editing);
  // The ruler, while on, has the viewport's left button (no drag, pin or editor tool).
  const bool measuring = tools_.ruler.active();
  if (editing && edit_->active())
    edit_->input(camera_, presses, !measuring);
  else if (edit_->active())
    edit_->input(camera_, {}, !measuring);
  // The viewport gets only what ImGui does not want.
  const render::ScreenRect& vp = camera_.viewport();
  const ImVec2 m = io.MousePos;
  const bool inside = m.x >= vp.x && m.x < vp.x + vp.width && m.y >= vp.y && m.y < vp.y + vp.height;
  if (!io.WantCaptureMouse && inside) {
    if (io.MouseWheel != 0.0f) camera_.zoom_at({m.x, m.y}, std::pow(1.15, static_cast<double>(io.MouseWheel)));
  }
  if (!io.WantCaptureMouse &&
      (ImGui::IsMouseDragging(ImGuiMouseButton_Middle, 0.0f) || ImGui::IsMouseDragging(ImGuiMouseButton_Right, 0.0f)))
    camera_.pan_pixels(io.MouseDelta.x, io.MouseDelta.y);
  frame_tools(!io.WantCaptureMouse && inside);
  frame_drag(!io.WantCaptureMouse && inside && !tools_.ruler.active());
}

void Studio::frame_actions() {
  Actions& a = actions_;
  frame_edit_mode();  // edit mode takes scenario open/save first (studio_edit.cpp)
  std::vector<Command> commands;
  commands.swap(a.commands);
  for (Command c : commands) run_command(c);
  if (a.menu_item) {
    // An input script's `menu MENU ITEM`: what a click on that item does, when it is enabled.
    if (const StudioAction* action = table_.find_menu_item(*a.menu_item)) {
      if (action->available()) action->run();
    } else {
      std::cerr << "sfgm-studio: input script: no menu item '" << *a.menu_item << "'\n";
    }
    a.menu_item.reset();
  }
  if (a.quit) {
    if (quit_allowed()) glfwSetWindowShouldClose(window_->handle, GLFW_TRUE);
    a.quit = false;
  }
  if (a.fit) {
    fit_camera(shown().scenario->bounds);
    a.fit = false;
  }
  // Requests that carry a path: each with what it does.
  auto take = [](std::optional<std::string>& request, auto&& run) {
    if (!request) return;
    const std::string path = *request;
    request.reset();
    run(path);
  };
  take(a.open_path, [this](const std::string& path) { open_file(path); });
  take(a.save_path, [this](const std::string& requested) {
    const std::string path = requested.empty() ? session_.scenario_path : requested;
    if (path.empty()) {
      open_path_prompt(dialogs_.path, PathPrompt::Kind::save_as,
                       editor::proposed_scenario_file(live_->scenario(), "").c_str());
      return;
    }
    try {
      // Into another folder, the track files the scenario replays are copied beside it.
      const auto copies = save_scenario_as(live_->scenario(), path, scenario_folder(session_.scenario_path));
      session_.scenario_path = path;
      settings_.add_recent(path);
      notify("saved " + path + copied_note(copies));
    } catch (const std::exception& e) {
      notify(e.what());
    }
  });
  take(a.export_csv, [this](const std::string& path) {
    const ShownEpisode s = shown();
    try {
      if (s.trajectory == nullptr) throw std::runtime_error("the training's live view has no trajectory");
      // A .jsonl name writes the recording itself (docs/RECORDING.md), which File > Open
      // replays: drags (the hand), people's forces and all.
      if (path.size() >= 6 && path.compare(path.size() - 6, 6, ".jsonl") == 0)
        write_trajectory(*s.trajectory, *s.scenario, path);
      else
        write_trajectory_csv(*s.trajectory, path);
      notify("saved " + path);
    } catch (const std::exception& e) {
      notify(e.what());
    }
  });
  take(a.export_gif, [this](const std::string& path) { export_gif(path); });
  take(a.jump_to, [this](const std::string& typed) { jump_to(typed); });
  take(a.load_policy, [this](const std::string& path) {
    if (load_policy_file(path)) notify("loaded " + path);
  });
  take(a.save_policy, [this](const std::string& path) { save_trained_policy(path); });
}

bool Studio::stop_at_collision() {
  // Pause on collision: playing stops at the first frame it reaches that records one.
  if (!settings_.pause_on_collision || shown().frame->collisions.empty()) return false;
  steps_.pause();
  view_.follow_head = false;
  notify("paused on a collision at frame " + std::to_string(view_.cursor));
  return true;
}

void Studio::frame_advance(double dt_s) {
  const double period = view_.source == ViewSource::episode && view_.episode < session_.episodes.size()
                            ? session_.episodes[view_.episode].recording->trajectory.decision_period_s
                            : live_->episode().config().decision_period_s;
  const int due = steps_.decisions_due(dt_s, period > 0 ? period : 0.1);
  if (view_.source == ViewSource::training) return;
  for (int k = 0; k < due; ++k) {
    const std::size_t head = shown().frame_count - 1;
    if (view_.cursor < head) {
      ++view_.cursor;  // replaying what is recorded
      if (stop_at_collision()) break;
      continue;
    }
    const bool ended = view_.source == ViewSource::episode || live_->done();
    if (ended && settings_.loop_playback && head > 0) {  // loop playback: again from the first frame
      view_.cursor = 0;
      view_.follow_head = false;
      continue;
    }
    if (view_.source == ViewSource::episode) {
      steps_.pause();
      break;
    }
    if (live_->done()) {
      archive_live_episode();
      if (!session_.auto_restart) {
        steps_.pause();
        break;
      }
      live_->reset(live_->seed() + 1);
      session_.live_archived = false;
      view_.cursor = 0;
      continue;
    }
    live_->step();
    view_.cursor = live_->frame_count() - 1;
    if (live_->done()) archive_live_episode();
    if (stop_at_collision()) break;
  }
  if (view_.source == ViewSource::live && view_.follow_head && !steps_.paused())
    view_.cursor = live_->frame_count() - 1;
  follow_ghosts();  // side by side: the ghosts keep up with the live episode (or run a kept one's trial)
}

}  // namespace sfgm::studio
