#pragma once
// The studio's main loop, as a recipe: input -> queued actions -> step -> camera -> UI
// new frame -> panels -> batched scene flush -> UI render -> (capture) -> swap -> poll.
#include <chrono>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/studio/edit_mode.hpp"
#include "editor/autosave_slot.hpp"
#include "app/studio/input_script.hpp"
#include "app/studio/live_simulation.hpp"
#include "app/studio/panels.hpp"
#include "app/studio/replay.hpp"
#include "app/studio/settings.hpp"
#include "app/studio/step_controller.hpp"
#include "app/studio/studio_options.hpp"
#include "app/studio/studio_state.hpp"
#include "app/studio/training_worker.hpp"
#include "core/draw/scene_draw.hpp"
#include "render/batch_renderer.hpp"
#include "render/camera.hpp"

struct GLFWwindow;

namespace sfgm { struct Policy; }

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
    const Trajectory* trajectory = nullptr;  // null for the training's live view
    std::size_t frame_count = 0;
    SceneHistory history;
    std::string label;
  };

  bool open_file(const std::string& path);
  void open_scenario(Scenario scenario, const std::string& path);
  void apply_layer_spec(const std::string& spec);
  void use_policy(std::shared_ptr<const QLearner> learner, const std::string& name);

  void frame_input();        // keys and viewport mouse
  void frame_actions();      // queued actions, at a safe point
  void frame_advance(double wall_dt_s);
  void frame_training();     // pull the worker's summaries and live frame
  void frame_panels();
  void frame_scene();        // the batched scene into the viewport
  ShownEpisode shown() const;
  QView q_view();
  void archive_live_episode();
  void start_training();
  void export_gif(const std::string& path);
  void write_info(const std::string& path) const;
  void layout_viewport();
  void notify(const std::string& message);

  StudioOptions options_;
  StudioSettings settings_;
  std::unique_ptr<Window> window_;
  GLFWwindow* glfw_ = nullptr;  // owned by window_
  std::unique_ptr<render::BatchRenderer> renderer_;
  render::Camera camera_;
  ScenePalette palette_;
  StepController steps_;
  std::unique_ptr<LiveSimulation> live_;
  std::string scenario_path_;
  bool live_archived_ = false;
  bool auto_restart_ = false;
  std::vector<SessionEpisode> episodes_;
  ViewState view_;
  Actions actions_;
  PathPrompt prompt_;
  MetricsCache metrics_;
  PolicyInUse policy_;
  std::shared_ptr<const Policy> loaded_policy_;
  std::vector<std::uint32_t> policy_coverage_;
  TrainingWorker training_;
  TrainingInputs training_inputs_;
  TrainingPlots plots_;
  LiveTrainingFrame training_frame_;
  bool has_training_frame_ = false;
  std::vector<Frame> training_trail_;
  QSnapshot q_snapshot_;
  bool want_coverage_ = false;
  std::string notice_;
  double notice_until_s_ = 0.0;
  double now_s_ = 0.0;
  float ui_scale_ = 1.0f;
  float fps_ = 0.0f;
  std::string select_tab_;  // from --tab, applied once
  render::RenderStats scene_stats_;
  std::chrono::steady_clock::time_point start_time_;
  // Edit mode (docs/EDITOR.md) and the --input-script replay.
  // Declared before edit_ so the lock outlives the edit mode that writes the file.
  std::unique_ptr<editor::AutosaveSlot> autosave_slot_;
  std::unique_ptr<EditMode> edit_;
  std::optional<InputScript> input_script_;
  std::string window_title_;
  void frame_edit_mode();  // title, notices and the live simulation rebuilt from edits
};

}  // namespace sfgm::studio
