#pragma once
// --info's frame report: what one frame showed, as JSON, for the GUI tests and scripts (frame,
// camera, layers, probes where a layer's colour must be, labels, menus, the status line). The
// frame notes what it drew in the report as it draws it (labels, menus, plots, the status
// line); the studio sets the rest from the state shown when a report is written
// (Studio::fill_report), and to_json turns the struct into the document.
#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "app/studio/core/label_placer.hpp"
#include "app/studio/core/plot_axes.hpp"
#include "app/studio/core/studio_state.hpp"
#include "core/base/scenario.hpp"
#include "core/draw/scene_draw.hpp"
#include "core/sim/trajectory.hpp"

namespace sfgm::studio {

// A line of the F1 help (an action's keys and name, a mouse gesture, an editor key).
struct HelpRow {
  std::string keys, what;
};

// What each plot drew (its labels), by title.
using PlotsDrawn = std::map<std::string, PlotDrawn>;

// The reward terms of the step into the frame shown and of the step from it (null: none).
struct ShownReward {
  const RewardTerms* into = nullptr;
  const RewardTerms* from = nullptr;
};

struct FrameReport {
  // Noted while the frame is drawn.
  std::string hovered;                      // the agent or zone under the mouse
  std::string timeline_label;               // the timeline's text (a recorded crowd's window)
  std::string menu_open;                    // the menu open this frame
  std::string status_line;                  // the viewport's status line
  std::string outcome;                      // the outcome banner shown
  std::string compact_open;                 // "left:Layers", "right:forces": a section opened from an icon strip
  std::string title;                        // the window's title
  std::vector<std::string> zone_labels;     // the state zones named in the viewport
  std::vector<LabelBox> label_boxes;        // where the viewport's labels went
  PlotsDrawn plots;                         // the plots drawn, by title
  std::vector<HelpRow> help_rows;           // the F1 help's rows
  int force_plot_frames = -1;               // frames in the force panel's plots (-1: not shown)
  std::array<float, 4> export_cancel_px{};  // the replay export's Cancel button
  std::array<float, 4> export_box_px{};     // the replay export's progress box
  std::vector<std::pair<std::string, std::string>> compare_best;  // Compare: each row's best source
  // Compare's column headers as laid out: the source's name, its whole text's width, its
  // cell's width and the height it took (pixels), so a test sees whether a name was cut.
  struct HeaderDrawn {
    std::string name;
    float text_w = 0, cell_w = 0, height = 0, line_h = 0;
  };
  std::vector<HeaderDrawn> compare_headers;

  // Set when a report is written: the frame shown and where it is on the screen.
  const Scenario* scenario = nullptr;
  const Frame* frame = nullptr;
  const std::vector<Vec2>* global_path = nullptr;  // the path e0 follows (null: none)
  std::function<Vec2(const Vec2&)> to_screen;      // world metres to screen pixels
  Vec2 camera_center = Vec2::Zero();
  double pixels_per_m = 1.0;
  std::array<float, 4> viewport{};  // x, y, width, height
  std::array<float, 2> display{};
  SceneLayers layers;
  SceneView view;
  ScenePalette palette;
  std::optional<std::array<float, 4>> legend_px;   // the legend strip, when shown
  std::vector<std::string> legend;                 // its entries by name
  std::optional<std::array<float, 4>> outcome_px;  // the outcome banner's box, when shown
  ShownReward reward;
  bool preview = false;  // the live head: the present, not yet stepped from

  // Set when a report is written: what the studio is doing.
  std::string source;  // live, episode, training
  std::size_t cursor = 0, episode = 0, frame_count = 0;
  const TrainingPlots* training = nullptr;
  std::string live_scenario, editor_scenario;
  nlohmann::json editor;  // what the editor holds (EditMode::info)
  std::uint64_t live_seed = 0;
  bool edit_mode = false, paused = true;
  double speed = 1.0;
  std::vector<std::string> episode_labels;
  nlohmann::json file_dialog;                       // the file browser (null: closed)
  nlohmann::json export_job;                        // the replay export running (null: none)
  nlohmann::json ghosts = nlohmann::json::array();  // the side-by-side ghosts
  nlohmann::json ghost_trial;                       // the kept training episode they run the trial of (null: live)
  nlohmann::json compare_frames;                    // the frames Compare counts ("all", or up to the frame shown)
  nlohmann::json simulation_panel;                  // what the Simulation panel says of the live frame shown
  bool compact_panels = false;
  std::string drag;       // the agent held by drag to perturb
  nlohmann::json pinned;  // the agent pinned in the Inspector (agent_pin.hpp's pinned_json; null: none)
  nlohmann::json ruler;   // the ruler (ruler_json; null: off)
  nlohmann::json jump;    // the timeline's jump field: typed, error
  std::size_t perturbed_steps = 0;
  std::string notice;
  std::string training_phase;
  int training_run = 0;
  std::string driving;  // who decides the live episode
  bool follow_robot = false;
  bool loop_playback = false, pause_on_collision = false;
  std::string q_source;
  std::string unsaved_prompt;  // "quit", "new_training" or ""
  std::size_t training_kept = 0, training_kept_bytes = 0;
  std::optional<std::string> training_playing;  // the kept episode the training waits for
};

nlohmann::json to_json(const FrameReport& r);

// Where the tests look for the global path's colour: along its longest segment, halfway if
// no label (of `boxes`, 10 px around) covers it there, else the nearest of a few points along
// it that none covers.
Vec2 global_path_probe(const std::vector<Vec2>& path, const std::vector<LabelBox>& boxes,
                       const std::function<Vec2(const Vec2&)>& to_screen);

}  // namespace sfgm::studio
