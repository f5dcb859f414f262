#pragma once
// Command line of sfgm-studio, including the automation flags used by tests and users.
#include <optional>
#include <string>

namespace sfgm::studio {

struct StudioOptions {
  std::string scenario_path;  // empty: the default scenario
  std::string policy_path;
  std::uint64_t seed = 1;
  bool seed_given = false;
  int window_width = 0, window_height = 0;  // 0: from the settings file
  // Automation.
  std::string screenshot_path;      // --screenshot OUT.png
  int frames = 1;                   // --frames N before the screenshot
  int bench_frames = 0;             // --bench-frames N
  bool bench_profile = false;       // --bench-profile: where the frame goes (glFinish per phase)
  std::string replay_path;          // --replay FILE.jsonl
  std::optional<int> replay_frame;  // --frame K
  std::string layers;               // --layers "all", "none", "+lrf,-forces", ...
  bool play = false;                // --play: start playing
  bool ghosts = false;              // --ghosts: side by side with the other parameter sources
  std::string info_path;            // --info OUT.json: what was shown (frame, camera, colours)
  int train_episodes = 0;           // --train-episodes N: start training from the UI first
  std::string validate_on;          // --validate-on none|training|tiers|FOLDER: the Training tab's choice
  int validate_per_tier = 7;        // --validate-per-tier K
  bool no_settings = false;         // --no-settings: neither read nor write the settings file
  // Edit mode (docs/EDITOR.md).
  bool edit = false;                // --edit: start in edit mode
  std::string input_script_path;    // --input-script FILE: replay mouse and key events
  double autosave_period_s = 60.0;  // --autosave-period S
  bool autosave_given = false;      // with --no-settings, autosave only when asked for
  std::string tab;                  // --tab inspector|q-values|training: the right panel's tab
  // --frame-dt S: the studio clock's step per frame (0: wall time; frame_clock.hpp).
  std::optional<double> frame_dt_s;
  double script_wait_limit_s = 200.0;  // wall seconds an input script's wait_* step may wait
};

// Scripted and screenshot runs advance the studio's clock by this much per frame unless
// --frame-dt says otherwise: a frame at 60 Hz.
constexpr double kScriptedFrameStepS = 1.0 / 60.0;

// The studio clock's step per frame for these options: --frame-dt if given, else the fixed
// kScriptedFrameStepS for an --input-script or --screenshot run (not a benchmark, which measures
// play at wall time), else 0 (the wall clock, interactively).
double frame_step_s(const StudioOptions& options);

// Parses argv; returns the exit code when the program should stop (help, bad arguments).
std::optional<int> parse_options(int argc, char** argv, StudioOptions& options);

std::string default_scenario_path();

}  // namespace sfgm::studio
