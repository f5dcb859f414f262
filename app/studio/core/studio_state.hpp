#pragma once
// The studio's transient state shared by the main loop and the panels: what is shown
// (live episode, a session episode or the training's live episode), the replay cursor,
// the Training panel's inputs and plot data, the policy in use, and the actions panels
// request. Actions are queued and done at the top of the next frame (a safe point).
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/learn/metrics.hpp"
#include "core/learn/parameter_source.hpp"
#include "core/learn/qlearning.hpp"
#include "core/learn/trainer.hpp"

namespace sfgm::studio {

enum class ViewSource { live, episode, training };

struct ViewState {
  ViewSource source = ViewSource::live;
  std::size_t episode = 0;  // index into the session's episode list
  std::size_t cursor = 0;   // frame shown
  bool follow_head = true;  // live: keep showing the newest frame
};

// The greedy policy's success on one tier's validation scenarios, at each validation.
struct ValidationCurve {
  std::string tier;  // "easy" for the scenarios without a tier
  std::vector<float> success;
};

struct TrainingPlots {
  std::vector<float> returns, success_rate, epsilon, steps;
  std::vector<float> validation_success;          // the greedy policy's, every validation_every episodes
  std::vector<ValidationCurve> validation_tiers;  // the same per tier (validation_tiers order)
  std::string validation_on;                      // what it validates on, for the caption
  int validation_every = 25;
  std::vector<EpisodeSummary> summaries;
  int success_window = 50;
  void append(const EpisodeSummary& s);
  void set_validation(const std::vector<ValidationPoint>& points);  // both validation series anew
  void clear();
};

struct TrainingInputs {
  int episodes = 200;
  int seed = 1;
  double epsilon_start = 0.6, epsilon_decay = 0.99, epsilon_min = 0.01;
  int layout = 0;             // ActionLayout index
  bool training_set = false;  // the three training scenarios instead of the open one
  int show_every = 1;
  bool view_live = true;
  // Watching whole episodes: every n-th is played at the chosen speed once trained, and the
  // training waits for it (else: the latest frame of the episode running).
  bool play_whole = false;
  // Validation of the greedy policy every TrainingPlots::validation_every episodes on
  // (ValidateOn, app/studio/core/validation_set.hpp) none, the training scenarios, the tier
  // folders or `validate_folder`, at most `validate_per_tier` scenarios of each tier.
  int validate_on = 1;
  std::string validate_folder;
  int validate_per_tier = 7;
};

// A command of the action table (action_table.hpp) that a panel's button asks for; it runs
// at the next safe point, exactly as its key or menu entry would.
enum class Command {
  play_pause,
  toggle_policy,
  step_forward,
  step_back,
  branch,
  faster,
  slower,
  reset,
  new_seed,
  first_frame,
  last_frame,
  jump_collision,
  jump_heading,
  start_training,
  pause_training,
  resume_training,
  stop_training,
  use_trained_policy,
  use_fixed_parameters
};

struct Actions {
  std::vector<Command> commands;         // from panels' buttons, run in order
  std::optional<std::string> open_path;  // scenario (.json) or recording (.jsonl)
  std::optional<std::string> save_path;  // scenario save / save as
  std::optional<std::string> export_png, export_gif, export_csv;
  std::optional<std::string> write_info;  // --info's JSON now (input scripts: `info PATH`)
  std::optional<std::string> menu_item;   // "Menu/Item": run as a click on it (input scripts: `menu`)
  std::optional<std::string> load_policy, save_policy;
  std::optional<std::string> jump_to;  // the timeline's typed frame or time (Enter)
  bool fit = false, quit = false;
  bool show_help = false, show_about = false;
  void request(Command c) { commands.push_back(c); }
};

struct MetricsCache {
  ViewSource source = ViewSource::live;
  std::size_t episode = 0, end = 0, frames = 0;
  double computed_at_s = -1.0;
  EpisodeMetrics metrics;
  bool valid = false;
};

}  // namespace sfgm::studio
