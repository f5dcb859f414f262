#pragma once
// The studio's panels, as free functions: what a panel may change is what it takes by
// non-const reference; everything else it only reads.
#include <array>
#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "app/studio/action_table.hpp"
#include "app/studio/core/frame_jump.hpp"
#include "app/studio/core/frame_report.hpp"
#include "app/studio/core/label_placer.hpp"
#include "app/studio/core/live_simulation.hpp"
#include "app/studio/core/replay.hpp"
#include "app/studio/core/settings.hpp"
#include "app/studio/core/step_controller.hpp"
#include "app/studio/core/studio_state.hpp"
#include "app/studio/core/training_worker.hpp"
#include "app/studio/file_dialog.hpp"
#include "app/studio/plot_widget.hpp"
#include "core/draw/scene_draw.hpp"
#include "render/camera.hpp"

struct ImDrawList;
struct ImVec2;

namespace sfgm::studio {

struct QView {
  bool valid = false;
  std::string source;
  int table_count = 0;
  ActionLayout layout = ActionLayout::per_parameter;
  std::array<QRow, kParameterCount> rows{};
  std::array<CountRow, kParameterCount> counts{};  // updates per entry
  std::uint32_t trusted_updates = 0;               // the greedy policy's trust threshold
  std::uint32_t state = 0;
  std::uint32_t visits = 0;
  const std::vector<std::uint32_t>* coverage = nullptr;  // visits of every state
};

// The File / Training menus' file browser (Open, Save as, exports, policies), owned by the
// studio and kept from frame to frame; it reopens in the directory browsed last.
struct PathPrompt {
  enum class Kind { none, open, save_as, export_png, export_gif, export_csv, load_policy, save_policy };
  Kind prompt = Kind::none;
  std::optional<FileDialog> dialog;
  std::filesystem::path directory;  // browsed last (empty: the working directory)
};

// Opens the file browser for `kind` with `initial` typed in; draw_path_prompt shows it and, on
// OK, sets the matching request in `actions` (an absolute path).
void open_path_prompt(PathPrompt& prompt, PathPrompt::Kind kind, const char* initial);
void draw_path_prompt(PathPrompt& prompt, Actions& actions, const std::vector<std::string>& recent);
// What the Simulation panel says of the live episode at the frame shown (`cursor`), which is
// before the head after stepping back: the status and time there, and the head's time.
struct LiveFrameText {
  std::string status;  // "seed 1   running"
  std::string time;    // "t = 2.0 s of 60 s" (+ "   (head 4.0 s)" when stepped back)
};
LiveFrameText live_frame_text(const LiveSimulation& live, std::size_t cursor);
void draw_simulation_panel(StepController& steps, const LiveSimulation& live, const Method& policy, Actions& actions,
                           std::size_t cursor);
void draw_layers_panel(SceneLayers& layers, StudioSettings& settings, const ScenePalette& palette);
void draw_episode_list(const std::vector<SessionEpisode>& episodes, ViewState& view, bool live_running);
void draw_inspector(const Frame& frame, const ShownReward& reward, const MetricsCache& metrics,
                    const std::string& source_label);
void draw_qvalues(const QView& q, const Frame& frame, bool& want_coverage);
// The state codes of Table I and Fig. 3 (p0..p3, b, f, h, s, d) and what each means: the F1
// help's rows (the Inspector shows the same key on hover of its state rows).
std::vector<HelpRow> state_code_help();
// `kept_episodes` draws the kept episodes' list under the progress, before the plots.
void draw_training_panel(TrainingInputs& inputs, const TrainingPlots& plots, TrainingPhase phase,
                         std::int64_t target_episodes, bool has_trained, Actions& actions, PlotsDrawn& drawn,
                         const std::function<void()>& kept_episodes);
// The trainer's kept episodes (newest first, with the memory they hold); the index clicked, or -1.
int draw_kept_training_episodes(const std::vector<std::shared_ptr<const TrainingRecording>>& kept,
                                std::size_t kept_bytes, bool training_active);
// Timeline over `frame_count` frames; `trajectory` (may be null) gives times and events.
// "   track time 212.3 s of [200, 260]" for a scenario with recorded crowds (format 3): the
// window the timeline plays; "" without.
std::string replay_window_text(const Scenario& scenario, double time_s);
// `jump`: the field of the typed frame or time (Ctrl+J focuses it; Enter asks actions.jump_to).
void draw_timeline(ViewState& view, std::size_t frame_count, const Trajectory* trajectory, double time_s,
                   StepController& steps, Actions& actions, FrameJumpField& jump, const std::string& label);
// The F1 help lists `rows` (from the action table, so it always matches the keys).
void draw_help_windows(Actions& actions, const std::vector<HelpRow>& rows, bool edit_mode);

// Every force term's magnitude over frames [0, end) with frame `cursor` marked; returns the
// frames plotted.
int draw_force_panel(const Trajectory* trajectory, std::size_t end, std::size_t cursor, const ScenePalette& palette,
                     PlotsDrawn& drawn);

// Overlays in the viewport (ImGui draw lists, on top of the batched scene).
// One entry of the legend strip: a colour and what it means.
struct LegendEntry {
  std::string name;
  Color color;
};

// What the viewport's overlays show besides the layers (from the settings; an export keeps
// the ones it started with).
struct OverlayOptions {
  bool force_labels = true;
  bool agent_labels = false;  // every agent named, not only the one hovered
  bool legend = true;
  bool force_log = true;
  bool drive_as_velocity = true;
  double force_scale_m_per_N = 0.005;
  std::string drag_name;             // the agent held by drag to perturb ("" none): its label
  std::array<float, 4> banner_px{};  // the outcome banner's box (all 0: none); labels avoid it
  std::vector<LegendEntry> ghosts;   // the side-by-side ghosts, named by their source; the recorded people
  // The ghosts' robots at the frame shown, by source, for their hover labels.
  std::vector<std::pair<std::string, AgentState>> ghost_robots;
};

void draw_scale_bar(ImDrawList* list, const render::Camera& camera);
// The legend's entries for these layers, then `extra` (the ghosts).
std::vector<LegendEntry> legend_entries(const SceneLayers& layers, const ScenePalette& palette,
                                        const std::vector<LegendEntry>& extra = {});
void draw_legend(ImDrawList* list, const render::Camera& camera, const SceneLayers& layers, const ScenePalette& palette,
                 const std::string& arrow_note, const std::vector<LegendEntry>& extra = {});
// Height of the legend strip along the viewport's bottom for these layers (and extra entries).
float legend_strip_height(const SceneLayers& layers, float viewport_width, const std::vector<LegendEntry>& extra = {});
void draw_viewport_status(ImDrawList* list, const render::Camera& camera, const std::string& text);
// Each arrow's name and magnitude at its tip (labels pushed apart so they do not overlap).
// Every label of a frame goes through one `placer`, so labels of different kinds do not overlap.
void draw_force_labels(ImDrawList* list, LabelPlacer& placer, const render::Camera& camera,
                       const std::vector<ForceArrow>& arrows, const ScenePalette& palette);
// Each person's own force arrows (people-forces layer): term and m/s^2 at the tip, where a
// row near the tip is free (a crowd's are not moved far from their arrows).
void draw_people_force_labels(ImDrawList* list, LabelPlacer& placer, const render::Camera& camera,
                              const std::vector<PersonForceArrow>& arrows, const ScenePalette& palette);
// The robot, partner, people (by their scenario names) and the goal: named when the mouse is
// over them, with their numbers; the robot, the partner and the goal named always when
// `always`. Returns the name hovered.
std::string draw_agent_labels(ImDrawList* list, LabelPlacer& placer, const render::Camera& camera,
                              const Scenario& scenario, const Frame& frame, ImVec2 mouse, bool always);
// With "name every agent", the people not hovered, last of the frame's labels: each person in
// the viewport whose name fits within two rows of its spot (a crowd of 400 seen whole has room
// for a few dozen; hover still names anyone).
void draw_crowd_labels(ImDrawList* list, LabelPlacer& placer, const render::Camera& camera, const Scenario& scenario,
                       const Frame& frame, ImVec2 mouse);
// The state zones (s0-s4, d0-d4, p0-p3): the lit ones always named, the others on hover or
// when `always`, each centred on its zone through the frame's `placer` like every other label;
// `shown` gets every name drawn. Returns the zone hovered ("" if none).
// The side-by-side ghost robot under the mouse named by its source; returns "ghost: SOURCE" or "".
std::string draw_ghost_labels(ImDrawList* list, LabelPlacer& placer, const render::Camera& camera,
                              const std::vector<std::pair<std::string, AgentState>>& robots, ImVec2 mouse);
// "dragging NAME" beside where drag to perturb pulls the agent.
void draw_drag_label(ImDrawList* list, LabelPlacer& placer, const render::Camera& camera, const Hand& hand,
                     const std::string& name);
std::string draw_zone_labels(ImDrawList* list, LabelPlacer& placer, const render::Camera& camera,
                             const std::vector<ZoneMark>& marks, ImVec2 mouse, bool always,
                             std::vector<std::string>& shown);
// "SUCCESS: ...", "COLLISION with Anna at 12.3 s", ... ("" while running).
std::string outcome_text(const Trajectory& t, const Scenario& scenario);

}  // namespace sfgm::studio
