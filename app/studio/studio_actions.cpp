// The studio's commands as one table (action_table.hpp): the keys, the menu bar and the F1
// help are generated from it. Each entry names what it sets of a StudioAction (name,
// shortcut, keys, menu, modes, enabled-when, checked-when, run); the rest keeps its default.
#include <GLFW/glfw3.h>
#include <imgui.h>

#include <algorithm>

#include "app/studio/studio_app.hpp"
#include "core/base/source_dir.hpp"
#include "core/io/policy_io.hpp"
#include "editor/file_name.hpp"

namespace sfgm::studio {
namespace {

using K = KeyChord;
using P = PathPrompt::Kind;

std::function<void()> toggle(bool& flag) {
  return [&flag] { flag = !flag; };
}
std::function<bool()> is_on(const bool& flag) {
  return [&flag] { return flag; };
}

}  // namespace

std::function<void()> Studio::command(Command c) {
  return [this, c] { run_command(c); };
}

bool Studio::simulating() const { return !edit_->active(); }

bool Studio::in_live() const { return !edit_->active() && view_.source != ViewSource::training; }

void Studio::build_actions() {
  add_file_actions();
  add_view_actions();
  add_layer_actions();
  add_panel_actions();
  add_simulation_actions();
  add_episode_actions();
  add_tool_actions();
  add_training_actions();
  add_help_actions();
}

void Studio::add_file_actions() {
  ActionTable& t = table_;
  t.add(StudioAction{.name = "Open...",
                     .shortcut = "Ctrl+O",
                     .keys = {K{GLFW_KEY_O, true}},
                     .menu = Menu::file,
                     .modes = Modes::both,
                     .run = [this] { open_path_prompt(dialogs_.path, P::open, ""); }});
  t.add(StudioAction{.name = "Open recent",
                     .menu = Menu::file,
                     .modes = Modes::both,
                     .enabled = [this] { return !settings_.recent_files.empty(); },
                     .submenu =
                         [this] {
                           for (const std::string& path : settings_.recent_files)
                             if (ImGui::MenuItem(path.c_str())) actions_.open_path = path;
                         }});
  t.add(StudioAction{.name = "Save",
                     .shortcut = "Ctrl+S",
                     .keys = {K{GLFW_KEY_S, true}},
                     .menu = Menu::file,
                     .modes = Modes::both,
                     .run = [this] { actions_.save_path = std::string(); }});
  t.add(StudioAction{.name = "Save as...",
                     .shortcut = "Ctrl+Shift+S",
                     .keys = {K{GLFW_KEY_S, true, true}},
                     .menu = Menu::file,
                     .modes = Modes::both,
                     .run = [this] {
                       if (edit_->active())
                         edit_->request_save_as();
                       else
                         open_path_prompt(
                             dialogs_.path, P::save_as,
                             editor::proposed_scenario_file(live_->scenario(), session_.scenario_path).c_str());
                     }});
  t.add(StudioAction{.name = "Export screenshot (PNG)...",
                     .menu = Menu::file,
                     .modes = Modes::both,
                     .separator_before = true,
                     .run = [this] { open_path_prompt(dialogs_.path, P::export_png, "sfgm-studio.png"); }});
  t.add(StudioAction{.name = "Screenshot to sfgm-studio.png",
                     .shortcut = "F12",
                     .keys = {K{GLFW_KEY_F12}},
                     .menu = Menu::none,
                     .modes = Modes::both,
                     .run = [this] { actions_.export_png = std::string("sfgm-studio.png"); }});
  t.add(StudioAction{.name = "Export replay (GIF, MP4)...",
                     .menu = Menu::file,
                     .modes = Modes::simulate,
                     .enabled = [this] { return simulating(); },
                     .run = [this] { open_path_prompt(dialogs_.path, P::export_gif, "replay.gif"); }});
  t.add(StudioAction{.name = "Export trajectory (CSV, .jsonl)...",
                     .menu = Menu::file,
                     .modes = Modes::simulate,
                     .enabled = [this] { return simulating(); },
                     .run = [this] { open_path_prompt(dialogs_.path, P::export_csv, "trajectory.csv"); }});
  t.add(StudioAction{.name = "Quit",
                     .shortcut = "Ctrl+Q",
                     .keys = {K{GLFW_KEY_Q, true}},
                     .menu = Menu::file,
                     .modes = Modes::both,
                     .separator_before = true,
                     .run = [this] { actions_.quit = true; }});
}

void Studio::add_view_actions() {
  ActionTable& t = table_;
  t.add(StudioAction{.name = "Edit the scenario",
                     .shortcut = "E",
                     .keys = {K{GLFW_KEY_E}},
                     .menu = Menu::view,
                     .modes = Modes::both,
                     .checked = [this] { return edit_->active(); },
                     .run = [this] { edit_->set_active(!edit_->active()); }});
}

// The layers' toggles: the keys 1-9 for the ones drawn over the scene, menu entries for all.
void Studio::add_layer_actions() {
  ActionTable& t = table_;
  SceneLayers& l = settings_.layers;
  struct LayerKey {
    const char* name;
    bool* on;
    int key;
  };
  const LayerKey layers[] = {{"Force vectors", &l.forces, GLFW_KEY_1},
                             {"LRF rays and hits", &l.lrf, GLFW_KEY_2},
                             {"Proxemic zones (Hall)", &l.proxemics, GLFW_KEY_3},
                             {"Interaction ellipse", &l.interaction_ellipse, GLFW_KEY_4},
                             {"State zones (Fig. 3)", &l.state_zones, GLFW_KEY_5},
                             {"Trails", &l.trails, GLFW_KEY_6},
                             {"Routes", &l.routes, GLFW_KEY_7},
                             {"Global path and e0's aim", &l.path, GLFW_KEY_8},
                             {"People's own forces", &l.people_forces, GLFW_KEY_9},
                             {"People", &l.people, 0},
                             {"Partner", &l.partner, 0},
                             {"Obstacles", &l.obstacles, 0},
                             {"Goal", &l.goal, 0}};
  bool first = true;
  for (const LayerKey& k : layers) {
    std::vector<KeyChord> keys;
    std::string shortcut;
    if (k.key != 0) {
      keys.push_back(K{k.key});
      shortcut = std::string(1, static_cast<char>('1' + (k.key - GLFW_KEY_1)));
    }
    t.add(StudioAction{.name = k.name,
                       .shortcut = shortcut,
                       .keys = keys,
                       .menu = Menu::view,
                       .modes = Modes::simulate,
                       .separator_before = first,
                       .checked = is_on(*k.on),
                       .run = toggle(*k.on)});
    first = false;
  }
  t.add(StudioAction{.name = "All layers on",
                     .shortcut = "0",
                     .keys = {K{GLFW_KEY_0}},
                     .menu = Menu::view,
                     .modes = Modes::simulate,
                     .run = [&l] { l.set_all(true); }});
}

void Studio::add_panel_actions() {
  ActionTable& t = table_;
  t.add(StudioAction{.name = "Legend",
                     .shortcut = "L",
                     .keys = {K{GLFW_KEY_L}},
                     .menu = Menu::view,
                     .modes = Modes::simulate,
                     .separator_before = true,
                     .checked = is_on(settings_.show_legend),
                     .run = toggle(settings_.show_legend)});
  t.add(StudioAction{.name = "Left panel",
                     .shortcut = "Ctrl+1",
                     .keys = {K{GLFW_KEY_1, true}},
                     .menu = Menu::view,
                     .modes = Modes::both,
                     .checked = is_on(settings_.show_left_panel),
                     .run = toggle(settings_.show_left_panel)});
  t.add(StudioAction{.name = "Right panel",
                     .shortcut = "Ctrl+2",
                     .keys = {K{GLFW_KEY_2, true}},
                     .menu = Menu::view,
                     .modes = Modes::both,
                     .checked = is_on(settings_.show_right_panel),
                     .run = toggle(settings_.show_right_panel)});
  t.add(StudioAction{.name = "Timeline",
                     .shortcut = "Ctrl+3",
                     .keys = {K{GLFW_KEY_3, true}},
                     .menu = Menu::view,
                     .modes = Modes::both,
                     .checked = is_on(settings_.show_timeline),
                     .run = toggle(settings_.show_timeline)});
  t.add(StudioAction{.name = "Fit to scenario",
                     .shortcut = "F",
                     .keys = {K{GLFW_KEY_F}},
                     .menu = Menu::view,
                     .modes = Modes::simulate,
                     .run = [this] { actions_.fit = true; }});
  t.add(StudioAction{.name = "Camera follows the robot",
                     .shortcut = "V",
                     .keys = {K{GLFW_KEY_V}},
                     .menu = Menu::view,
                     .modes = Modes::simulate,
                     .checked = is_on(settings_.follow_robot),
                     .run = toggle(settings_.follow_robot)});
  t.add(StudioAction{
      .name = "Reset layers to their defaults", .menu = Menu::view, .modes = Modes::simulate, .run = [this] {
        settings_.layers = SceneLayers{};
        notify("layers reset to their defaults");
      }});
  t.add(StudioAction{.name = "Vertical sync",
                     .menu = Menu::view,
                     .modes = Modes::simulate,
                     .checked = is_on(settings_.vsync),
                     .run = toggle(settings_.vsync)});
}

void Studio::add_simulation_actions() {
  ActionTable& t = table_;
  t.add(StudioAction{.name = "Play / pause",
                     .shortcut = "Space",
                     .keys = {K{GLFW_KEY_SPACE}},
                     .menu = Menu::simulation,
                     .modes = Modes::simulate,
                     .enabled = [this] { return simulating(); },
                     .checked = [this] { return !steps_.paused(); },
                     .run = command(Command::play_pause)});
  t.add(StudioAction{.name = "Step one decision",
                     .shortcut = "Right",
                     .keys = {K{GLFW_KEY_RIGHT}},
                     .menu = Menu::simulation,
                     .modes = Modes::simulate,
                     .repeat = true,
                     .enabled = [this] { return in_live(); },
                     .run = command(Command::step_forward)});
  t.add(StudioAction{.name = "Step back one frame",
                     .shortcut = "Left",
                     .keys = {K{GLFW_KEY_LEFT}},
                     .menu = Menu::simulation,
                     .modes = Modes::simulate,
                     .repeat = true,
                     .enabled = [this] { return in_live(); },
                     .run = command(Command::step_back)});
  t.add(StudioAction{.name = "Continue from this frame",
                     .shortcut = "B",
                     .keys = {K{GLFW_KEY_B}},
                     .menu = Menu::simulation,
                     .modes = Modes::simulate,
                     .enabled = [this] { return in_live(); },
                     .run = command(Command::branch)});
  t.add(StudioAction{.name = "Faster (x2)",
                     .shortcut = "+",
                     .keys = {K{GLFW_KEY_EQUAL}, K{GLFW_KEY_KP_ADD}},
                     .menu = Menu::simulation,
                     .modes = Modes::simulate,
                     .repeat = true,
                     .enabled = [this] { return simulating(); },
                     .run = command(Command::faster)});
  t.add(StudioAction{.name = "Slower (x0.5)",
                     .shortcut = "-",
                     .keys = {K{GLFW_KEY_MINUS}, K{GLFW_KEY_KP_SUBTRACT}},
                     .menu = Menu::simulation,
                     .modes = Modes::simulate,
                     .repeat = true,
                     .enabled = [this] { return simulating(); },
                     .run = command(Command::slower)});
  t.add(StudioAction{.name = "Reset the episode",
                     .shortcut = "R",
                     .keys = {K{GLFW_KEY_R}},
                     .menu = Menu::simulation,
                     .modes = Modes::simulate,
                     .separator_before = true,
                     .enabled = [this] { return simulating(); },
                     .run = command(Command::reset)});
  t.add(StudioAction{.name = "New seed",
                     .shortcut = "N",
                     .keys = {K{GLFW_KEY_N}},
                     .menu = Menu::simulation,
                     .modes = Modes::simulate,
                     .enabled = [this] { return simulating(); },
                     .run = command(Command::new_seed)});
}

// The Simulation menu's second part: moving through the episode and the episodes, comparing.
void Studio::add_episode_actions() {
  ActionTable& t = table_;
  t.add(StudioAction{.name = "First frame",
                     .shortcut = "Home",
                     .keys = {K{GLFW_KEY_HOME}},
                     .menu = Menu::simulation,
                     .modes = Modes::simulate,
                     .separator_before = true,
                     .enabled = [this] { return in_live(); },
                     .run = command(Command::first_frame)});
  t.add(StudioAction{.name = "Last frame",
                     .shortcut = "End",
                     .keys = {K{GLFW_KEY_END}},
                     .menu = Menu::simulation,
                     .modes = Modes::simulate,
                     .enabled = [this] { return in_live(); },
                     .run = command(Command::last_frame)});
  t.add(StudioAction{.name = "Previous episode",
                     .shortcut = "[",
                     .keys = {K{GLFW_KEY_LEFT_BRACKET}},
                     .menu = Menu::simulation,
                     .modes = Modes::simulate,
                     .separator_before = true,
                     .run = [this] { show_episode(-1); }});
  t.add(StudioAction{.name = "Next episode",
                     .shortcut = "]",
                     .keys = {K{GLFW_KEY_RIGHT_BRACKET}},
                     .menu = Menu::simulation,
                     .modes = Modes::simulate,
                     .run = [this] { show_episode(+1); }});
  t.add(StudioAction{.name = "Jump to the first collision",
                     .shortcut = "C",
                     .keys = {K{GLFW_KEY_C}},
                     .menu = Menu::simulation,
                     .modes = Modes::simulate,
                     .enabled = [this] { return in_live(); },
                     .run = command(Command::jump_collision)});
  t.add(StudioAction{.name = "Loop playback",
                     .shortcut = "O",
                     .keys = {K{GLFW_KEY_O}},
                     .menu = Menu::simulation,
                     .modes = Modes::simulate,
                     .checked = is_on(settings_.loop_playback),
                     .run = toggle(settings_.loop_playback)});
  t.add(StudioAction{.name = "Pause on collision",
                     .shortcut = "Shift+C",
                     .keys = {K{GLFW_KEY_C, false, true}},
                     .menu = Menu::simulation,
                     .modes = Modes::simulate,
                     .checked = is_on(settings_.pause_on_collision),
                     .run = toggle(settings_.pause_on_collision)});
  t.add(StudioAction{.name = "Jump to the largest heading change",
                     .shortcut = "H",
                     .keys = {K{GLFW_KEY_H}},
                     .menu = Menu::simulation,
                     .modes = Modes::simulate,
                     .enabled = [this] { return in_live(); },
                     .run = command(Command::jump_heading)});

  t.add(StudioAction{.name = "Side by side: the other parameter sources as ghosts",
                     .shortcut = "G",
                     .keys = {K{GLFW_KEY_G}},
                     .menu = Menu::simulation,
                     .modes = Modes::simulate,
                     .separator_before = true,
                     .checked = [this] { return ghosts_.active(); },
                     .run = [this] { toggle_ghosts(); }});

  t.add(StudioAction{.name = "Switch between the policy and the fixed parameters",
                     .shortcut = "P",
                     .keys = {K{GLFW_KEY_P}},
                     .menu = Menu::simulation,
                     .modes = Modes::simulate,
                     .enabled = [this] { return simulating(); },
                     .run = command(Command::toggle_policy)});
}

void Studio::add_training_actions() {
  ActionTable& t = table_;
  t.add(StudioAction{.name = "Start",
                     .menu = Menu::training,
                     .modes = Modes::simulate,
                     .enabled = [this] { return !training_.active(); },
                     .run = command(Command::start_training)});
  t.add(StudioAction{.name = "Pause",
                     .menu = Menu::training,
                     .modes = Modes::simulate,
                     .enabled = [this] { return training_.worker.phase() == TrainingPhase::running; },
                     .run = command(Command::pause_training)});
  t.add(StudioAction{.name = "Resume",
                     .menu = Menu::training,
                     .modes = Modes::simulate,
                     .enabled = [this] { return training_.worker.phase() == TrainingPhase::paused; },
                     .run = command(Command::resume_training)});
  t.add(StudioAction{.name = "Stop",
                     .menu = Menu::training,
                     .modes = Modes::simulate,
                     .enabled = [this] { return training_.active(); },
                     .run = command(Command::stop_training)});
  t.add(StudioAction{.name = "Load policy...",
                     .menu = Menu::training,
                     .modes = Modes::simulate,
                     .separator_before = true,
                     .run = [this] {
                       // The shipped policy's directory, wherever the studio was started from.
                       const std::string shipped = (sfgm::data_dir() / "assets" / "ql-sfgm.policy").string();
                       open_path_prompt(dialogs_.path, P::load_policy, shipped.c_str());
                     }});
  t.add(StudioAction{.name = "Save policy...", .menu = Menu::training, .modes = Modes::simulate, .run = [this] {
                       open_path_prompt(dialogs_.path, P::save_policy, "studio.policy");
                     }});
  t.add(StudioAction{.name = "Drive with the trained policy",
                     .menu = Menu::training,
                     .modes = Modes::simulate,
                     .run = command(Command::use_trained_policy)});
  t.add(StudioAction{.name = "Drive with the fixed parameters",
                     .menu = Menu::training,
                     .modes = Modes::simulate,
                     .run = command(Command::use_fixed_parameters)});
}

void Studio::add_help_actions() {
  ActionTable& t = table_;
  t.add(StudioAction{.name = "Keyboard shortcuts",
                     .shortcut = "F1",
                     .keys = {K{GLFW_KEY_F1}},
                     .menu = Menu::help,
                     .modes = Modes::both,
                     .checked = is_on(actions_.show_help),
                     .run = toggle(actions_.show_help)});
  t.add(StudioAction{
      .name = "About", .menu = Menu::help, .modes = Modes::both, .run = [this] { actions_.show_about = true; }});
}

void Studio::run_command(Command c) {
  switch (c) {
    case Command::play_pause:
      steps_.toggle();
      break;
    case Command::step_forward:
      steps_.request_single_step();
      break;
    case Command::step_back:
      steps_.pause();
      if (view_.source != ViewSource::training && view_.cursor > 0) {
        view_.cursor = std::min(view_.cursor, shown().frame_count - 1) - 1;
        view_.follow_head = false;
      }
      break;
    case Command::branch:
      branch_here();
      break;
    case Command::faster:
      steps_.faster();
      break;
    case Command::slower:
      steps_.slower();
      break;
    case Command::reset:
    case Command::new_seed:
      archive_live_episode();
      live_->reset(c == Command::new_seed ? live_->seed() + 1 : live_->seed());
      session_.live_archived = false;
      view_ = ViewState{};
      break;
    case Command::first_frame:
      view_.cursor = 0;
      view_.follow_head = false;
      break;
    case Command::last_frame:
      view_.cursor = shown().frame_count - 1;
      view_.follow_head = true;
      break;
    case Command::jump_collision:
    case Command::jump_heading: {
      const ShownEpisode s = shown();
      if (s.trajectory == nullptr) break;
      const bool collision = c == Command::jump_collision;
      const auto target =
          collision ? first_collision_frame(*s.trajectory) : largest_heading_change_frame(*s.trajectory);
      if (target) {
        view_.cursor = *target;
        view_.follow_head = false;
        steps_.pause();
      } else {
        notify(collision ? "no collision in this episode" : "no heading change yet");
      }
      break;
    }
    case Command::toggle_policy:
      // The live episode goes on with the other one: the fixed mid levels, or else the
      // policy trained here (when there is one) or the one loaded (the shipped one by default).
      if (policies_.in_use.learner) {
        use_policy(nullptr, "fixed (mid levels)");
      } else if (auto trainer = training_.worker.finished_trainer()) {
        use_policy(std::shared_ptr<const QLearner>(trainer, &trainer->learner()), "trained in the studio");
      } else if (policies_.loaded) {
        use_policy(std::shared_ptr<const QLearner>(policies_.loaded, &policies_.loaded->learner), "loaded policy");
      } else {
        load_policy_file((sfgm::data_dir() / "assets" / "ql-sfgm.policy").string());
      }
      notify("driving with " + policies_.in_use.name);
      break;
    case Command::start_training:
      request_training_start();
      break;
    case Command::pause_training:
      training_.worker.pause();
      // The episode it waits for, shown playing, pauses with it (else it played on while the
      // training was paused).
      if (!training_.playing_acked && view_.source == ViewSource::episode && view_.episode == training_.playing_episode)
        steps_.pause();
      break;
    case Command::resume_training:
      training_.worker.resume();
      break;
    case Command::stop_training:
      training_.worker.stop();
      break;
    case Command::use_trained_policy:
      if (auto trainer = training_.worker.finished_trainer())
        use_policy(std::shared_ptr<const QLearner>(trainer, &trainer->learner()), "trained in the studio");
      else if (policies_.loaded)
        use_policy(std::shared_ptr<const QLearner>(policies_.loaded, &policies_.loaded->learner), "loaded policy");
      else
        notify("no trained policy yet");
      break;
    case Command::use_fixed_parameters:
      use_policy(nullptr, "fixed (mid levels)");
      break;
  }
}

void Studio::show_episode(int step) {
  // Walks the episode list (the live episode sits before the first), as the left panel's
  // list does by clicking; a replay starts at its first frame, paused.
  if (session_.episodes.empty()) return;
  const bool in_list = view_.source == ViewSource::episode && view_.episode < session_.episodes.size();
  if (step < 0 && in_list && view_.episode == 0) {
    view_ = ViewState{};
    view_.cursor = live_->frame_count() - 1;
    return;
  }
  std::size_t next = 0;
  if (in_list)
    next = step < 0 ? view_.episode - 1 : std::min(view_.episode + 1, session_.episodes.size() - 1);
  else if (step < 0)
    return;
  view_.source = ViewSource::episode;
  view_.episode = next;
  view_.cursor = 0;
  view_.follow_head = false;
  steps_.pause();
}

}  // namespace sfgm::studio
