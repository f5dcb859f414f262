#pragma once
// The studio's edit mode (docs/EDITOR.md): the ImGui side of the scenario editor. It turns
// keys and viewport mouse into calls on editor::EditorSession, draws the toolbar, the
// properties, scenario and validation panels and the modals (unsaved changes, recovery
// after a crash, new from a template, save as), takes over the studio's scenario open /
// save / quit requests and keeps the autosave. The editing logic itself is in editor/.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "app/studio/action_table.hpp"
#include "app/studio/core/key_queue.hpp"
#include "app/studio/core/studio_state.hpp"
#include "app/studio/file_dialog.hpp"
#include "core/draw/debug_draw.hpp"
#include "core/draw/scene_draw.hpp"
#include "editor/autosave.hpp"
#include "editor/editor_session.hpp"
#include "editor/templates.hpp"
#include "render/camera.hpp"

struct ImDrawList;
struct ImVec2;

namespace sfgm::studio {

struct EditModeConfig {
  std::filesystem::path autosave_file;
  double autosave_period_s = 60.0;
  bool autosave = true;  // write the working copy and offer it back after a crash
};

class EditMode {
 public:
  explicit EditMode(EditModeConfig config);

  // The scenario the studio opened at start; offers the autosave back when one is left.
  void start(const Scenario& scenario, const std::string& path, bool active);
  bool active() const { return active_; }
  void set_active(bool active);
  editor::EditorSession& session() { return session_; }
  const editor::EditorSession& session() const { return session_; }

  // Every frame, after ImGui::NewFrame: the edit shortcuts among this frame's key presses
  // (those no text field took) and the viewport's left mouse.
  // `mouse`: the viewport's left button is the editor's (false while the ruler has it).
  void input(render::Camera& camera, const std::vector<KeyPress>& presses, bool mouse = true);
  // The keys of edit mode, as the F1 help lists them (the same table dispatches them).
  static std::vector<HelpRow> key_help();
  // Edit mode's own Save as (a scenario without a path, or Ctrl+Shift+S).
  void request_save_as();
  // Takes over the studio's scenario requests (open a .json, save, save as, quit) at the
  // safe point; returns the scenario the live simulation is to be rebuilt from, if any.
  struct Rebuild {
    Scenario scenario;
    std::string path;
    bool fit = true;
  };
  std::optional<Rebuild> actions(Actions& actions, double now_s);
  // False while there are unsaved changes the user has not confirmed to drop (it asks).
  bool quit_allowed();
  void clean_exit();  // removes the autosave

  // Panels.
  void draw_mode_switch();  // both modes: Simulate | Edit
  void draw_left_panel(const render::Camera& camera);
  void draw_right_panel();
  void draw_status_bar(const render::Camera& camera) const;
  void draw_modals();
  void draw_overlay(ImDrawList* list, const render::Camera& camera) const;
  void draw_scene(DebugDraw& draw, const render::Camera& camera, const ScenePalette& palette) const;

  std::string title() const;        // "SFGM Studio - name.json *"
  std::string status_text() const;  // "name.json * | Polygon"
  std::vector<std::string> take_notices();
  // What the editor holds, for --info (edit_info.cpp): the scenario's name, description and
  // people, the validation's problems, the undo state.
  nlohmann::json info() const;

 private:
  void draw_recovery_modal(ImVec2 center);
  void draw_unsaved_modal(ImVec2 center);
  void draw_templates_modal(ImVec2 center);
  enum class Pending { none, quit, open, new_scenario };
  void open_path(const std::string& path);
  bool save_to(const std::string& path);
  void ask_unsaved(Pending then);
  void after_confirm();
  void notice(std::string text) { notices_.push_back(std::move(text)); }

  EditModeConfig config_;
  editor::EditorSession session_;
  editor::Autosave autosave_;
  bool active_ = false;
  std::optional<Rebuild> rebuild_;
  std::vector<std::string> notices_;
  bool pressed_in_viewport_ = false;
  Bounds fitted_bounds_;  // the bounds the camera last fitted (refit when they change)
  bool seen_bounds_ = false;
  bool cursor_inside_ = false;
  Vec2 cursor_world_{0, 0};
  // Modals.
  Pending pending_ = Pending::none;
  std::string pending_open_;
  editor::Template pending_template_ = editor::Template::blank;
  bool quit_confirmed_ = false, quit_now_ = false;
  bool open_unsaved_ = false, open_recovery_ = false, open_templates_ = false;
  std::optional<editor::Recovered> recovered_;
  std::optional<FileDialog> save_as_;  // the file browser of Save as, while open
  void open_save_as(const std::string& path);
  Pending after_save_as_ = Pending::none;
  int frames_drawn_ = 0;
  int snap_choice_ = 1;  // 0.1 m
};

}  // namespace sfgm::studio
