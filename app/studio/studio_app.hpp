#pragma once
// The studio's main loop, as a recipe (studio_app.cpp):
//   begin frame (events, timing, UI new frame) -> input (keys and mouse to actions) ->
//   actions (queued at a safe point) -> advance (play, step, replay) -> training (pull the
//   worker's results) -> panels -> scene -> automation (screenshot, bench) -> swap.
// The commands are one table (studio_actions.cpp) that the keys, the menus and the F1 help
// read; the automation flags are their own unit (automation.hpp).
#include <array>
#include <chrono>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/studio/action_table.hpp"
#include "app/studio/automation.hpp"
#include "app/studio/core/drag_controller.hpp"
#include "app/studio/core/frame_report.hpp"
#include "app/studio/core/frame_timing.hpp"
#include "app/studio/core/ghost_runs.hpp"
#include "app/studio/core/global_path_cache.hpp"
#include "app/studio/core/input_script.hpp"
#include "app/studio/core/key_queue.hpp"
#include "app/studio/core/live_simulation.hpp"
#include "app/studio/core/replay.hpp"
#include "app/studio/core/settings.hpp"
#include "app/studio/core/step_controller.hpp"
#include "app/studio/core/studio_state.hpp"
#include "app/studio/core/training_view.hpp"
#include "app/studio/core/training_worker.hpp"
#include "app/studio/edit_mode.hpp"
#include "app/studio/export_job.hpp"
#include "app/studio/panels.hpp"
#include "app/studio/replay_export.hpp"
#include "app/studio/studio_options.hpp"
#include "app/studio/studio_parts.hpp"
#include "app/studio/studio_window.hpp"
#include "core/draw/scene_draw.hpp"
#include "render/batch_renderer.hpp"
#include "render/camera.hpp"

struct ImDrawList;

namespace sfgm {
struct Policy;
}

namespace sfgm::studio {

class Studio {
 public:
  explicit Studio(StudioOptions options);
  ~Studio();
  Studio(const Studio&) = delete;
  Studio& operator=(const Studio&) = delete;
  int run();

 private:
  struct ShownEpisode {
    const Scenario* scenario = nullptr;
    const Frame* frame = nullptr;
    const Frame* previous = nullptr;         // the frame before, if any (its step led here)
    const Trajectory* trajectory = nullptr;  // null for the training's live view
    bool preview = false;                    // the live head: the present, not yet stepped from
    std::size_t frame_count = 0;
    SceneHistory history;
    const std::vector<Vec2>* global_path = nullptr;  // the path e0 follows
    std::string label;
  };
  // The policies the studio knows: the one driving the robot, the last loaded file.
  struct Policies {
    Method in_use = fixed_levels_method(mid_levels(), "fixed (mid levels)");  // who decides the live episode
    std::shared_ptr<const Policy> loaded;
    std::vector<std::uint32_t> coverage;  // visits per state of the policy shown
  };

  // Frame recipe (studio_app.cpp, studio_frame.cpp).
  bool should_close();   // the window's close button or Quit, once nothing is left unsaved
  double begin_frame();  // events, timing, UI new frame; returns clock_'s time since the last
  void frame_input();    // keys (through the action table) and viewport mouse
  void frame_actions();  // queued actions, at a safe point
  void frame_advance(double dt_s);
  bool stop_at_collision();  // pause on collision (settings): true when it paused at the frame shown
  void frame_training();     // pull the worker's summaries and live frame
  void frame_panels();
  void draw_docked_panels(const ShownEpisode& s, TrainingPhase phase);
  void draw_viewport_overlays(const ShownEpisode& s);
  // --bench-profile: adds the time since the last phase ended to `phase` (after glFinish for
  // a GPU phase); nothing otherwise.
  void phase_done(BenchPhase phase, bool gpu);
  void render_frame();      // clear, batched scene, UI
  bool frame_automation();  // screenshot / exports before the swap; true: stop
  void end_frame();         // swap, settings
  void frame_edit_mode();   // title, notices and the live simulation rebuilt from edits
  // Drag to perturb (studio_drag.cpp): a left drag on a person or the partner of the live
  // episode holds it with a hand while the episode runs.
  void frame_drag(bool mouse_in_viewport);
  // The viewer's tools (studio_tools.cpp): a click pins an agent, the ruler measures, a typed
  // frame or time is jumped to; their overlays (the pinned agent's ring, the measure).
  void frame_tools(bool mouse_in_viewport);
  void draw_tool_overlays(ImDrawList* list, const ShownEpisode& s) const;
  void jump_to(const std::string& typed);
  void add_tool_actions();
  bool draw_pinned_section(const ShownEpisode& s);  // the Inspector's pinned agent; false: unpinned
  // Side by side (studio_ghosts.cpp).
  void toggle_ghosts();
  std::shared_ptr<const Policy> ghost_policy();  // the loaded policy, else the shipped one (or none)
  std::vector<GhostSource> ghost_sources();      // every source but the live one's
  void refresh_ghosts();                         // after the live source changed
  // A kept training episode shown: its place in the session's episodes; the ghosts of its
  // trial (the mid levels and the tuned fixed set; `note` says why there is no tuned one);
  // started on it; kept with the view each frame (the live episode's ghosts or a kept one's).
  std::optional<std::size_t> shown_training_episode() const;
  std::vector<GhostSource> training_ghost_sources(std::string& note);
  void start_training_ghosts(std::size_t episode);
  void follow_ghosts();
  void follow_ghost_trial();
  bool ghosts_in_view() const;  // the ghosts run the trial shown, so they are drawn
  void draw_compare_panel();
  void draw_compare_intro();  // side by side off: what it does and its Start button
  // Above the table: what the first column plays (the live source, or a kept training episode).
  void draw_compare_first_column_note(const std::string& first, bool kept_episode) const;
  // The live episode's frame shown (the head unless the live view stepped back), and the frames
  // Compare counts: up to that frame when stepped back (for the ghosts too), else all.
  std::size_t live_cursor() const;
  std::size_t compare_end() const;

  // The action table (studio_actions.cpp), built a menu at a time in the menus' order.
  void build_actions();
  void add_file_actions();
  void add_view_actions();
  void add_layer_actions();
  void add_panel_actions();
  void add_simulation_actions();
  void add_episode_actions();
  void add_training_actions();
  void add_help_actions();
  std::function<void()> command(Command c);  // an action that runs `c`
  bool simulating() const;                   // not in edit mode
  bool in_live() const;                      // simulating, and not showing the training
  void run_command(Command c);

  bool open_file(const std::string& path);
  void open_scenario(Scenario scenario, const std::string& path);
  void apply_layer_spec(const std::string& spec);
  void use_policy(std::shared_ptr<const QLearner> learner, const std::string& name);
  bool load_policy_file(const std::string& path);  // the one policy loader
  bool save_trained_policy(const std::string& path);
  void show_episode(int step);  // [ and ]: the previous or next episode of the list
  void branch_here();           // B: the live episode goes on from the frame shown (live or replay)
  std::shared_ptr<ParameterSource> current_source() const;
  ShownEpisode shown() const;
  static ShownReward shown_reward(const ShownEpisode& s);
  QView q_view();
  // The Q-tables shown when no training runs, and what they are.
  std::pair<std::shared_ptr<const QLearner>, std::string> shown_learner() const;
  void archive_live_episode();
  void start_training();
  void request_training_start();  // Start: asks first when a finished training is unsaved
  // A kept training episode in the Episodes list (once: listed again it is the same entry).
  std::size_t list_training_episode(const TrainingRecording& r, std::size_t scenario_hint);
  void watch_whole_training_episodes();                         // play_whole: play the handed-over one, then let go
  void play_kept_training_episode(const TrainingRecording& r);  // training paused, 1x
  // Replay export (studio_export.cpp): started from the shown episode, its frames rendered a
  // few per UI frame into an offscreen target and encoded on the export's worker thread.
  void export_gif(const std::string& path);
  void export_render_frames();
  void draw_export_progress();
  void draw_export_overlays(const ReplayExport& e, const Frame& frame, const SceneView& view);
  // The scene into the renderer's batch (flushed by the caller): grid, layers, ghosts.
  void build_scene(const render::Camera& camera, const Scenario& scenario, const Frame& frame, SceneHistory history,
                   const SceneLayers& layers, const SceneView& view, const GhostRuns* ghosts = nullptr,
                   const std::vector<GhostCopy>* ghost_copies = nullptr);
  // The viewport's ImGui overlays (scale bar, legend, force, people-force, agent and zone
  // labels) for `frame` as seen by `camera`, into `list` (the window's, or an export's).
  void draw_scene_overlays(ImDrawList* list, const render::Camera& camera, const Scenario& scenario, const Frame& frame,
                           const SceneLayers& layers, const SceneView& view, ImVec2 mouse,
                           const OverlayOptions& options, std::vector<std::string>* zone_labels, std::string* hovered,
                           std::vector<LabelBox>* label_boxes = nullptr) const;
  OverlayOptions overlay_options() const;  // from the settings
  // The viewport's overlays are drawn into a list of their own, rendered into the scene's
  // cache with it (so unchanged labels cost nothing either); the status line stays in ImGui's.
  void begin_viewport_overlay();
  const std::vector<unsigned char>& viewport_overlay_key();
  void render_draw_list(ImDrawList& list, ImVec2 display_size, float framebuffer_scale) const;
  SceneView scene_view() const;  // the layers' drawing options from the settings
  void draw_outcome_banner(const ShownEpisode& s);
  // Where the outcome banner goes this frame (all 0: none), so the labels make way for it.
  std::array<float, 4> outcome_banner_px(const ShownEpisode& s) const;
  void draw_right_tabs(const ShownEpisode& s, TrainingPhase phase);
  // Under 1000 px wide (simulate mode) the side panels fold into strips of icons.
  bool compact_panels() const;
  float compact_strip_width() const;
  void draw_compact_strips(const ShownEpisode& s, TrainingPhase phase);
  void draw_viewport_scene(const Scenario& scenario, const Frame& frame, SceneHistory history,
                           const std::vector<Vec2>* global_path);
  nlohmann::json info() const;  // what is shown, for --info (studio_info.cpp)
  void fill_report_view(FrameReport& r, const ShownEpisode& s) const;
  void fill_report_state(FrameReport& r, const ShownEpisode& s) const;
  void fill_report_training(FrameReport& r) const;
  void layout_viewport();
  void fit_camera(const Bounds& bounds);  // the scenario in the viewport, clear of status and legend
  void notify(const std::string& message);
  void save_settings_if_changed(bool force);
  // Closing the window or Quit: false while unsaved edits or a training's unsaved policy
  // wait for the user's answer (Save / Discard / Cancel).
  bool quit_allowed();
  void draw_quit_prompt();

  StudioOptions options_;
  Automation automation_;  // also holds the --input-script replay
  FrameTiming timing_;
  StudioSettings settings_;
  SettingsSaved settings_saved_;  // what the settings file holds, and when it was compared last
  std::unique_ptr<StudioWindow> window_;
  ViewportDrawing scene_;
  render::Camera camera_;
  ActionTable table_;
  StepController steps_;  // play, pause and the speed (the settings copy it when saved)
  // The live episode, the session's episodes and what is shown of them.
  std::unique_ptr<LiveSimulation> live_;
  StudioSession session_;
  ViewState view_;
  MetricsCache metrics_;
  Actions actions_;
  Dialogs dialogs_;
  std::optional<ReplayExport> export_;
  DragController drag_;
  ViewerTools tools_;  // the pinned agent, the ruler, the frame jump
  GhostRuns ghosts_;
  std::optional<std::size_t> ghost_episode_;  // the kept training episode whose trial they run; none: the live one
  Policies policies_;
  TrainingView training_;
  PanelState panels_;
  std::unique_ptr<EditMode> edit_;  // edit mode (docs/EDITOR.md)
  FrameReport report_;              // what this frame drew, for --info
};

}  // namespace sfgm::studio
