// Edit mode: shortcuts, viewport mouse, the studio's scenario requests and the autosave.
#include "app/studio/edit_mode.hpp"

#include <GLFW/glfw3.h>
#include <imgui.h>

#include <cmath>
#include <filesystem>

#include "core/io/scenario_io.hpp"
#include "editor/edit_draw.hpp"
#include "render/grid.hpp"

namespace sfgm::studio {
namespace {

bool is_recording(const std::string& path) {
  return path.size() >= 6 && path.compare(path.size() - 6, 6, ".jsonl") == 0;
}

// Tool hotkeys (docs/EDITOR.md).
struct ToolKey {
  int key;
  editor::Tool tool;
};
constexpr ToolKey kToolKeys[] = {{GLFW_KEY_V, editor::Tool::select},   {GLFW_KEY_B, editor::Tool::rectangle},
                                 {GLFW_KEY_P, editor::Tool::polygon},  {GLFW_KEY_W, editor::Tool::wall},
                                 {GLFW_KEY_C, editor::Tool::circle},   {GLFW_KEY_X, editor::Tool::eraser},
                                 {GLFW_KEY_S, editor::Tool::robot},    {GLFW_KEY_G, editor::Tool::goal},
                                 {GLFW_KEY_A, editor::Tool::partner},  {GLFW_KEY_H, editor::Tool::person},
                                 {GLFW_KEY_D, editor::Tool::bounds}};

}  // namespace

EditMode::EditMode(EditModeConfig config)
    : config_(std::move(config)), autosave_(config_.autosave_file, config_.autosave_period_s) {}

void EditMode::start(const Scenario& scenario, const std::string& path, bool active) {
  session_.open(scenario, path);
  active_ = active;
  if (!config_.autosave) return;
  recovered_ = editor::Autosave::find(config_.autosave_file);
  if (recovered_) open_recovery_ = true;
}

void EditMode::set_active(bool active) {
  if (active == active_) return;
  if (!active) {
    if (session_.busy()) session_.cancel();
    // Simulate what was edited, at once.
    rebuild_ = Rebuild{session_.scenario(), session_.path(), false};
  }
  active_ = active;
}

std::vector<std::string> EditMode::take_notices() {
  std::vector<std::string> out;
  out.swap(notices_);
  return out;
}

std::string EditMode::title() const {
  const std::string name = session_.path().empty() ? std::string("untitled")
                                                   : std::filesystem::path(session_.path()).filename().string();
  return "SFGM Studio - " + name + (session_.dirty() ? " *" : "") + (active_ ? "  [edit]" : "");
}

std::string EditMode::status_text() const {
  const std::string name = session_.path().empty() ? std::string("untitled")
                                                   : std::filesystem::path(session_.path()).filename().string();
  return name + (session_.dirty() ? " *" : "") + "  |  " + editor::tool_name(session_.tool());
}

void EditMode::input(render::Camera& camera, Actions& actions) {
  const ImGuiIO& io = ImGui::GetIO();
  auto pressed = [](int key, bool repeat = false) { return ImGui::IsKeyPressed(key, repeat); };
  if (!io.WantCaptureKeyboard && !io.KeyCtrl && !io.KeyAlt && pressed(GLFW_KEY_E)) set_active(!active_);
  if (!active_) return;

  editor::EditorSession& s = session_;
  if (!io.WantCaptureKeyboard) {
    if (io.KeyCtrl) {
      if (pressed(GLFW_KEY_Z, true)) io.KeyShift ? s.redo() : s.undo();
      if (pressed(GLFW_KEY_Y, true)) s.redo();
      if (pressed(GLFW_KEY_S)) {
        if (io.KeyShift || s.path().empty()) {
          save_as_path_ = s.path().empty() ? "scenario.json" : s.path();
          open_save_as_ = true;
          after_save_as_ = Pending::none;
        } else {
          actions.save_path = std::string();
        }
      }
      if (pressed(GLFW_KEY_N)) ask_unsaved(Pending::new_scenario);
      if (pressed(GLFW_KEY_Q)) actions.quit = true;
      if (pressed(GLFW_KEY_G)) s.snap.enabled = !s.snap.enabled;
    } else {
      for (const ToolKey& k : kToolKeys)
        if (pressed(k.key)) s.set_tool(k.tool);
      if (pressed(GLFW_KEY_ENTER) || pressed(GLFW_KEY_KP_ENTER)) s.finish();
      if (pressed(GLFW_KEY_ESCAPE)) s.cancel();
      if (pressed(GLFW_KEY_DELETE) || pressed(GLFW_KEY_BACKSPACE)) s.erase_selection();
      if (pressed(GLFW_KEY_F)) camera.fit(s.scenario().bounds);
      if (pressed(GLFW_KEY_F1)) actions.show_help = !actions.show_help;
      const double step = (s.snap.enabled ? s.snap.step_m : 0.01) * (io.KeyShift ? 10.0 : 1.0);
      if (pressed(GLFW_KEY_LEFT, true)) s.nudge({-step, 0});
      if (pressed(GLFW_KEY_RIGHT, true)) s.nudge({step, 0});
      if (pressed(GLFW_KEY_UP, true)) s.nudge({0, step});
      if (pressed(GLFW_KEY_DOWN, true)) s.nudge({0, -step});
      const double turn = (io.KeyShift ? 1.0 : 15.0) * kPi / 180.0;
      if (pressed(GLFW_KEY_LEFT_BRACKET, true)) s.rotate_selection(turn);
      if (pressed(GLFW_KEY_RIGHT_BRACKET, true)) s.rotate_selection(-turn);
    }
  }

  // The viewport's left button; wheel and middle/right drag stay the studio's (zoom, pan).
  const render::ScreenRect& vp = camera.viewport();
  const ImVec2 m = io.MousePos;
  cursor_inside_ = m.x >= vp.x && m.x < vp.x + vp.width && m.y >= vp.y && m.y < vp.y + vp.height;
  const Vec2 world = camera.screen_to_world({m.x, m.y});
  cursor_world_ = world;
  const double tolerance_m = 6.0 / camera.pixels_per_m();
  if (!io.WantCaptureMouse && cursor_inside_ && ImGui::IsMouseClicked(ImGuiMouseButton_Left)) {
    s.pointer_down(world, {io.KeyShift, io.KeyCtrl}, tolerance_m);
    if (ImGui::IsMouseDoubleClicked(ImGuiMouseButton_Left)) s.double_click(world);
    pressed_in_viewport_ = true;
  } else if (pressed_in_viewport_ && !ImGui::IsMouseDown(ImGuiMouseButton_Left)) {
    s.pointer_up(world);
    pressed_in_viewport_ = false;
  } else if (pressed_in_viewport_ || (cursor_inside_ && !io.WantCaptureMouse)) {
    s.pointer_move(world);
  }
}

void EditMode::ask_unsaved(Pending then) {
  pending_ = then;
  if (session_.dirty()) {
    open_unsaved_ = true;
    return;
  }
  after_confirm();
}

void EditMode::after_confirm() {
  const Pending p = pending_;
  pending_ = Pending::none;
  switch (p) {
    case Pending::quit:
      quit_confirmed_ = true;
      quit_now_ = true;
      break;
    case Pending::open: open_path(pending_open_); break;
    case Pending::new_scenario: open_templates_ = true; break;
    case Pending::none: break;
  }
}

void EditMode::open_path(const std::string& path) {
  try {
    std::vector<ScenarioIssue> issues;
    Scenario scenario = load_scenario_for_editing(path, issues);
    session_.open(scenario, path);
    rebuild_ = Rebuild{scenario, path, true};
    notice(issues.empty() ? "opened " + path
                          : "opened " + path + " with " + std::to_string(issues.size()) + " problem(s): see Validation");
  } catch (const std::exception& e) {
    notice(e.what());
  }
}

bool EditMode::save_to(const std::string& path) {
  if (session_.busy()) session_.cancel();
  try {
    save_scenario(session_.scenario(), path);  // atomic
    session_.mark_saved(path);
    autosave_.remove();
    const std::size_t problems = session_.validation().issues.size();
    notice(problems == 0 ? "saved " + path
                         : "saved " + path + ", but it has " + std::to_string(problems) +
                               " problem(s): `sfgm validate` will reject it (see Validation)");
    return true;
  } catch (const std::exception& e) {
    notice(std::string("cannot save: ") + e.what());
    return false;
  }
}

std::optional<EditMode::Rebuild> EditMode::actions(Actions& actions, double now_s) {
  if (actions.open_path && !is_recording(*actions.open_path)) {
    pending_open_ = *actions.open_path;
    actions.open_path.reset();
    ask_unsaved(Pending::open);
  }
  if (actions.save_path) {
    const std::string path = actions.save_path->empty() ? session_.path() : *actions.save_path;
    actions.save_path.reset();
    if (path.empty()) {
      save_as_path_ = "scenario.json";
      open_save_as_ = true;
    } else if (save_to(path)) {
      rebuild_ = Rebuild{session_.scenario(), path, false};
    }
  }
  if (quit_now_) {
    actions.quit = true;
    quit_now_ = false;
  }
  if (config_.autosave && autosave_.tick(now_s, session_.dirty(), session_.scenario(), session_.path()))
    notice("autosaved the working copy to " + autosave_.file().string());
  std::optional<Rebuild> out;
  out.swap(rebuild_);
  return out;
}

bool EditMode::quit_allowed() {
  if (!session_.dirty() || quit_confirmed_) return true;
  if (!open_unsaved_ && pending_ == Pending::none) ask_unsaved(Pending::quit);
  return false;
}

void EditMode::clean_exit() {
  if (config_.autosave) autosave_.remove();
}

void EditMode::draw_scene(DebugDraw& draw, const render::Camera& camera, const ScenePalette& palette) const {
  editor::EditView view;
  view.metres_per_pixel = 1.0 / camera.pixels_per_m();
  view.cursor_inside = cursor_inside_ && !ImGui::GetIO().WantCaptureMouse;
  editor::draw_edit_scene(draw, session_, view, palette);
}

}  // namespace sfgm::studio
