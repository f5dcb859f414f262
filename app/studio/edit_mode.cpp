// Edit mode: shortcuts, viewport mouse, the studio's scenario requests and the autosave.
#include "app/studio/edit_mode.hpp"

#include <GLFW/glfw3.h>
#include <imgui.h>

#include <cmath>
#include <filesystem>

#include "core/io/scenario_io.hpp"
#include "editor/edit_draw.hpp"
#include "editor/file_name.hpp"
#include "render/grid.hpp"

namespace sfgm::studio {
namespace {

bool is_recording(const std::string& path) {
  return path.size() >= 6 && path.compare(path.size() - 6, 6, ".jsonl") == 0;
}

// Edit mode's keys (docs/EDITOR.md) as one table: the dispatch and the F1 help read it.
struct EditKeyContext {
  editor::EditorSession& session;
  render::Camera& camera;
  bool shift;
};
struct EditKey {
  int key;
  bool ctrl;
  bool repeat;
  const char* keys;  // as the help shows them
  const char* what;
  void (*run)(EditKeyContext&);
};

double nudge_step(const EditKeyContext& c) {
  return (c.session.snap.enabled ? c.session.snap.step_m : 0.01) * (c.shift ? 10.0 : 1.0);
}
double turn_step(const EditKeyContext& c) { return (c.shift ? 1.0 : 15.0) * kPi / 180.0; }

const EditKey kEditKeys[] = {
    {GLFW_KEY_V, false, false, "V", "select / move",
     [](EditKeyContext& c) { c.session.set_tool(editor::Tool::select); }},
    {GLFW_KEY_B, false, false, "B", "box (rectangle)",
     [](EditKeyContext& c) { c.session.set_tool(editor::Tool::rectangle); }},
    {GLFW_KEY_P, false, false, "P", "polygon", [](EditKeyContext& c) { c.session.set_tool(editor::Tool::polygon); }},
    {GLFW_KEY_W, false, false, "W", "wall", [](EditKeyContext& c) { c.session.set_tool(editor::Tool::wall); }},
    {GLFW_KEY_C, false, false, "C", "circle", [](EditKeyContext& c) { c.session.set_tool(editor::Tool::circle); }},
    {GLFW_KEY_X, false, false, "X", "eraser", [](EditKeyContext& c) { c.session.set_tool(editor::Tool::eraser); }},
    {GLFW_KEY_S, false, false, "S", "robot start", [](EditKeyContext& c) { c.session.set_tool(editor::Tool::robot); }},
    {GLFW_KEY_G, false, false, "G", "goal", [](EditKeyContext& c) { c.session.set_tool(editor::Tool::goal); }},
    {GLFW_KEY_A, false, false, "A", "partner", [](EditKeyContext& c) { c.session.set_tool(editor::Tool::partner); }},
    {GLFW_KEY_H, false, false, "H", "person (click: add route points)",
     [](EditKeyContext& c) { c.session.set_tool(editor::Tool::person); }},
    {GLFW_KEY_D, false, false, "D", "bounds", [](EditKeyContext& c) { c.session.set_tool(editor::Tool::bounds); }},
    {GLFW_KEY_ENTER, false, false, "Enter", "finish the polygon or route",
     [](EditKeyContext& c) { c.session.finish(); }},
    {GLFW_KEY_KP_ENTER, false, false, "", "", [](EditKeyContext& c) { c.session.finish(); }},
    {GLFW_KEY_ESCAPE, false, false, "Esc", "cancel the shape being drawn",
     [](EditKeyContext& c) { c.session.cancel(); }},
    {GLFW_KEY_DELETE, false, false, "Delete / Backspace", "delete the selection",
     [](EditKeyContext& c) { c.session.erase_selection(); }},
    {GLFW_KEY_BACKSPACE, false, false, "", "", [](EditKeyContext& c) { c.session.erase_selection(); }},
    {GLFW_KEY_F, false, false, "F", "fit the scenario",
     [](EditKeyContext& c) { c.camera.fit(c.session.scenario().bounds); }},
    {GLFW_KEY_LEFT, false, true, "Arrows", "nudge the selection one snap step (Shift: x10)",
     [](EditKeyContext& c) {
       c.session.nudge({-nudge_step(c), 0});
     }},
    {GLFW_KEY_RIGHT, false, true, "", "",
     [](EditKeyContext& c) {
       c.session.nudge({nudge_step(c), 0});
     }},
    {GLFW_KEY_UP, false, true, "", "",
     [](EditKeyContext& c) {
       c.session.nudge({0, nudge_step(c)});
     }},
    {GLFW_KEY_DOWN, false, true, "", "",
     [](EditKeyContext& c) {
       c.session.nudge({0, -nudge_step(c)});
     }},
    {GLFW_KEY_LEFT_BRACKET, false, true, "[ / ]", "rotate the selection 15 deg (Shift: 1 deg)",
     [](EditKeyContext& c) { c.session.rotate_selection(turn_step(c)); }},
    {GLFW_KEY_RIGHT_BRACKET, false, true, "", "", [](EditKeyContext& c) { c.session.rotate_selection(-turn_step(c)); }},
    {GLFW_KEY_Z, true, true, "Ctrl+Z", "undo (Ctrl+Shift+Z: redo)",
     [](EditKeyContext& c) { c.shift ? c.session.redo() : c.session.undo(); }},
    {GLFW_KEY_Y, true, true, "Ctrl+Y", "redo", [](EditKeyContext& c) { c.session.redo(); }},
    {GLFW_KEY_G, true, false, "Ctrl+G", "snap to the grid on / off",
     [](EditKeyContext& c) { c.session.snap.enabled = !c.session.snap.enabled; }},
};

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
  const std::string name =
      session_.path().empty() ? std::string("untitled") : std::filesystem::path(session_.path()).filename().string();
  return "SFGM Studio - " + name + (session_.dirty() ? " *" : "") + (active_ ? "  [edit]" : "");
}

std::string EditMode::status_text() const {
  const std::string name =
      session_.path().empty() ? std::string("untitled") : std::filesystem::path(session_.path()).filename().string();
  return name + (session_.dirty() ? " *" : "") + "  |  " + editor::tool_name(session_.tool());
}

std::vector<HelpRow> EditMode::key_help() {
  std::vector<HelpRow> rows;
  for (const EditKey& k : kEditKeys)
    if (k.keys[0] != '\0') rows.push_back({k.keys, k.what});
  rows.push_back({"Ctrl+N", "new scenario from a template"});
  rows.push_back({"Grid", "the metric grid under the drawing (1-2-5 m steps; snap: Ctrl+G)"});
  rows.push_back({"Left drag", "draw with the tool, move with select"});
  rows.push_back({"Wheel / middle or right drag", "zoom / pan"});
  return rows;
}

void EditMode::input(render::Camera& camera, const std::vector<KeyPress>& presses, bool mouse) {
  const ImGuiIO& io = ImGui::GetIO();
  if (!active_) return;

  editor::EditorSession& s = session_;
  for (const KeyPress& p : presses) {
    if (p.alt) continue;
    if (p.ctrl && p.key == GLFW_KEY_N && !p.repeat) {
      ask_unsaved(Pending::new_scenario);
      continue;
    }
    EditKeyContext context{s, camera, p.shift};
    for (const EditKey& k : kEditKeys) {
      if (k.key != p.key || k.ctrl != p.ctrl || (p.repeat && !k.repeat)) continue;
      k.run(context);
      break;
    }
  }

  // The viewport's left button; wheel and middle/right drag stay the studio's (zoom, pan).
  const render::ScreenRect& vp = camera.viewport();
  const ImVec2 m = io.MousePos;
  cursor_inside_ = m.x >= vp.x && m.x < vp.x + vp.width && m.y >= vp.y && m.y < vp.y + vp.height;
  const Vec2 world = camera.screen_to_world({m.x, m.y});
  cursor_world_ = world;
  const double tolerance_m = 6.0 / camera.pixels_per_m();
  // A click that ends the typing in a text field only leaves the field (which then commits
  // its text as an undo step of its own); it draws nothing. io.WantTextInput still holds the
  // last frame's field.
  const bool leaving_text_field = io.WantTextInput;
  if (!mouse && !pressed_in_viewport_) {
    // the ruler measures: the tools see no press
  } else if (mouse && !io.WantCaptureMouse && cursor_inside_ && ImGui::IsMouseClicked(ImGuiMouseButton_Left) &&
             !leaving_text_field) {
    s.pointer_down(world, {io.KeyShift, io.KeyCtrl}, tolerance_m);
    if (!s.refusal().empty()) notice(s.refusal());
    if (ImGui::IsMouseDoubleClicked(ImGuiMouseButton_Left)) s.double_click(world);
    pressed_in_viewport_ = true;
  } else if (pressed_in_viewport_ && !ImGui::IsMouseDown(ImGuiMouseButton_Left)) {
    s.pointer_up(world);
    pressed_in_viewport_ = false;
  } else if (pressed_in_viewport_ || (cursor_inside_ && !io.WantCaptureMouse)) {
    s.pointer_move(world);
  }
  // The bounds changed (the bounds tool, the inspector, undo, a new scenario): the camera
  // refits, so the whole new world is in view.
  const Bounds& b = s.scenario().bounds;
  if (!pressed_in_viewport_ && (b.min != fitted_bounds_.min || b.max != fitted_bounds_.max)) {
    if (seen_bounds_) camera.fit(b);
    fitted_bounds_ = b;
    seen_bounds_ = true;
  }
}

void EditMode::request_save_as() {
  open_save_as(session_.path());
  after_save_as_ = Pending::none;
}

void EditMode::open_save_as(const std::string& path) {
  // In the scenario's directory with its file name typed in; one without a file: its name
  // made a file name ("untitled.json", "T_junction_office.json"), in the working directory.
  const std::filesystem::path p = editor::proposed_scenario_file(session_.scenario(), path);
  save_as_ = make_file_dialog(FileKind::scenario, FileBrowser::Purpose::save, "Save scenario as", p.parent_path(),
                              p.filename().string());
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
    case Pending::open:
      open_path(pending_open_);
      break;
    case Pending::new_scenario:
      open_templates_ = true;
      break;
    case Pending::none:
      break;
  }
}

void EditMode::open_path(const std::string& path) {
  try {
    std::vector<ScenarioIssue> issues;
    Scenario scenario = load_scenario_for_editing(path, issues);
    session_.open(scenario, path);
    rebuild_ = Rebuild{scenario, path, true};
    notice(issues.empty()
               ? "opened " + path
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
      open_save_as("");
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
  // The metric grid of simulate mode under the drawing (1-2-5 steps, every fifth line brighter,
  // the axes brightest), so lengths read off the picture while drawing.
  render::draw_metric_grid(draw, camera, {0.16f, 0.17f, 0.185f, 1.0f}, {0.21f, 0.22f, 0.24f, 1.0f},
                           {0.30f, 0.31f, 0.34f, 1.0f});
  editor::EditView view;
  view.metres_per_pixel = 1.0 / camera.pixels_per_m();
  view.cursor_inside = cursor_inside_ && !ImGui::GetIO().WantCaptureMouse;
  editor::draw_edit_scene(draw, session_, view, palette);
}

}  // namespace sfgm::studio
