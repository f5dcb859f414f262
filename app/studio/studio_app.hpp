#pragma once
// The studio's main loop, as a recipe (studio_app.cpp):
//   begin frame (events, timing, UI new frame) -> input (keys and mouse to actions) ->
//   actions (queued at a safe point) -> advance (play, step, replay) -> training (pull the
//   worker's results) -> panels -> scene -> automation (screenshot, bench) -> swap.
// The commands are one table (studio_actions.cpp) that the keys, the menus and the F1 help
// read; the automation flags are their own unit (automation.hpp).
#include <array>
#include <chrono>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/studio/action_table.hpp"
#include "app/studio/automation.hpp"
#include "app/studio/core/frame_clock.hpp"
#include "app/studio/core/ghost_runs.hpp"
#include "app/studio/core/global_path_cache.hpp"
#include "app/studio/core/input_script.hpp"
#include "app/studio/core/key_queue.hpp"
#include "app/studio/core/live_simulation.hpp"
#include "app/studio/core/replay.hpp"
#include "app/studio/core/settings.hpp"
#include "app/studio/core/step_controller.hpp"
#include "app/studio/core/studio_state.hpp"
#include "app/studio/core/training_worker.hpp"
#include "app/studio/edit_mode.hpp"
#include "app/studio/export_job.hpp"
#include "app/studio/panels.hpp"
#include "app/studio/studio_options.hpp"
#include "core/draw/scene_draw.hpp"
#include "editor/autosave_slot.hpp"
#include "render/batch_renderer.hpp"
#include "render/camera.hpp"
#include "render/offscreen_target.hpp"

struct GLFWwindow;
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
  struct Window;  // GLFW + ImGui context, RAII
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
  // A training on the worker thread and what the studio shows of it.
  struct TrainingView {
    TrainingWorker worker;
    TrainingInputs inputs;
    TrainingPlots plots;
    LiveTrainingFrame frame;
    bool has_frame = false;
    std::vector<Frame> trail;
    QSnapshot q;
    bool want_coverage = false;
    bool unsaved = false;                        // a training ran and its policy has not been saved since
    bool recordings_listed = false;              // its recorded episodes are in the episode list
    int run = 0;                                 // trainings started in this session (names their episodes)
    std::map<std::int64_t, std::size_t> listed;  // training episode -> its place in episodes_
    // Watching whole episodes: the one handed over last, where it is listed, and whether
    // the worker was told it was played.
    std::uint64_t playing_serial = 0;
    std::size_t playing_episode = 0;
    bool playing_acked = true;
    // The worker's phase as this frame saw it, read once at the top of frame_training: the
    // listing, the status line, --info and --screenshot's wait all go by this one reading.
    TrainingPhase phase_seen = TrainingPhase::idle;
    bool active() const;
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
  // --bench-profile: adds the time since the last phase ended to `phase` (after glFinish for
  // a GPU phase); nothing otherwise.
  void phase_done(BenchPhase phase, bool gpu);
  std::chrono::steady_clock::time_point phase_start_;
  void render_frame();      // clear, batched scene, UI
  bool frame_automation();  // screenshot / exports before the swap; true: stop
  void end_frame();         // swap, settings
  void frame_edit_mode();   // title, notices and the live simulation rebuilt from edits
  // Drag to perturb (studio_drag.cpp): a left drag on a person or the partner of the live
  // episode holds it with a hand while the episode runs.
  void frame_drag(bool mouse_in_viewport);
  // Side by side (studio_ghosts.cpp).
  void toggle_ghosts();
  std::vector<GhostSource> ghost_sources();  // every source but the live one's
  void refresh_ghosts();                     // after the live source changed
  void draw_compare_panel();
  // The live episode's frame shown (the head unless the live view stepped back), and the frames
  // Compare counts: up to that frame when stepped back (for the ghosts too), else all.
  std::size_t live_cursor() const;
  std::size_t compare_end() const;
  nlohmann::json ghosts_info() const;
  nlohmann::json compare_info() const;
  std::vector<std::pair<std::string, std::string>> best_;  // Compare: each row's best source (--info)

  // The action table (studio_actions.cpp).
  void build_actions();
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
  struct ReplayExport;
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
  std::unique_ptr<ImDrawList> viewport_overlay_;
  std::vector<unsigned char> viewport_overlay_key_;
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
  nlohmann::json info() const;  // what is shown, for --info
  void layout_viewport();
  void fit_camera(const Bounds& bounds);  // the scenario in the viewport, clear of status and legend
  void notify(const std::string& message);
  void save_settings_if_changed(bool force);
  // Closing the window or Quit: false while unsaved edits or a training's unsaved policy
  // wait for the user's answer (Save / Discard / Cancel).
  bool quit_allowed();
  void draw_quit_prompt();

  StudioOptions options_;
  Automation automation_;
  FrameClock clock_;  // the studio's time: wall time, or a fixed step per frame for scripted runs
  StudioSettings settings_;
  KeyQueue keys_;  // before window_: the window's key callback points at it
  std::unique_ptr<Window> window_;
  GLFWwindow* glfw_ = nullptr;  // owned by window_
  std::unique_ptr<render::BatchRenderer> renderer_;
  render::Camera camera_;
  ScenePalette palette_;
  ActionTable table_;
  StepController steps_;  // play, pause and the speed (the settings copy it when saved)
  // The live episode, the session's episodes and what is shown of them.
  std::unique_ptr<LiveSimulation> live_;
  std::string scenario_path_;  // empty: not from a scenario file (a recording's, a new one)
  std::string replay_name_;    // the recording opened last
  bool live_archived_ = false;
  bool auto_restart_ = false;
  std::vector<SessionEpisode> episodes_;
  ViewState view_;
  MetricsCache metrics_;
  Actions actions_;
  PathPrompt prompt_;
  // What a replay export draws, frozen when it starts (the episode, the camera, the layers),
  // so the video is the same whatever the user does meanwhile.
  struct ReplayExport {
    std::unique_ptr<ExportJob> job;
    std::unique_ptr<render::OffscreenTarget> target;
    Scenario scenario;
    Trajectory trajectory;
    std::vector<Vec2> global_path;
    bool has_global_path = false;
    render::Camera camera;
    SceneLayers layers;
    SceneView view;
    OverlayOptions overlays;
    std::vector<GhostCopy> ghosts;  // the side-by-side ghosts shown when it started
    std::size_t stride = 1;
    float fb_scale = 1.0f;
  };
  std::optional<ReplayExport> export_;
  struct Drag {
    Hand::Agent agent = Hand::Agent::person;
    int person = 0;
    std::string name;
    bool resume_paused = false;  // the episode was paused: pause it again on release
  };
  std::optional<Drag> drag_;
  GhostRuns ghosts_;
  PlotsDrawn plots_drawn_;
  int compact_left_ = -1, compact_right_ = -1;  // the section opened from an icon strip (-1: none)
  std::string compact_open_;  // "left:Layers", "right:forces" (also in --info)                   // the plots drawn
                              // this frame, by title (also in --info)
  std::array<float, 4> export_cancel_px_{};  // the Cancel button's rectangle (for --info)
  Policies policies_;
  TrainingView training_;
  // Frame timing and notices.
  std::string notice_;
  double notice_until_s_ = 0.0;
  double now_s_ = 0.0;  // clock_'s time at this frame's start
  float ui_scale_ = 1.0f;
  float fps_ = 0.0f;
  int frame_ = 0;
  bool vsync_ = false;
  std::chrono::steady_clock::time_point start_time_, frame_start_, last_frame_start_;
  std::string saved_settings_text_;
  double settings_checked_s_ = 0.0;
  std::string select_tab_;  // from --tab, applied once
  render::RenderStats scene_stats_;
  // Edit mode (docs/EDITOR.md) and the --input-script replay.
  // Declared before edit_ so the lock outlives the edit mode that writes the file.
  std::unique_ptr<editor::AutosaveSlot> autosave_slot_;
  std::unique_ptr<EditMode> edit_;
  std::optional<InputScript> input_script_;
  std::string window_title_;
  std::vector<HelpRow> help_rows_shown_;
  int force_plot_frames_ = -1;  // frames in the force panel's plots (-1: not shown; --info)
  std::string status_line_;     // the viewport's status line (also in --info)
  std::string open_menu_;       // the menu open this frame (also in --info)
  bool escape_closes_menu_ = false;
  std::string hovered_;                   // the agent or zone under the mouse (also in --info)
  std::vector<std::string> zone_labels_;  // the state zones named in the viewport (also in --info)
  std::vector<LabelBox> label_boxes_;     // where the viewport's labels went (--info)
  std::string outcome_;                   // the outcome banner shown (also in --info)
  mutable GlobalPathCache path_cache_;    // recordings' and training's global paths
  // The unsaved-training prompt: asked on quitting or on starting a new training over it.
  enum class UnsavedAsk { none, quit, new_training };
  UnsavedAsk ask_unsaved_ = UnsavedAsk::none;
  bool training_quit_confirmed_ = false;
  std::array<char, 512> quit_policy_path_{};
};

}  // namespace sfgm::studio
