// The studio's commands as one table (action_table.hpp): the keys, the menu bar and the F1
// help are generated from it. Each entry: name, shortcut, keys, menu, enabled-when, run.
#include <GLFW/glfw3.h>
#include <imgui.h>

#include <algorithm>

#include "app/studio/studio_app.hpp"
#include "core/base/source_dir.hpp"
#include "core/io/policy_io.hpp"

namespace sfgm::studio {
namespace {

StudioAction act(std::string name, std::string shortcut, std::vector<KeyChord> keys, Menu menu, Modes modes,
                 bool repeat, bool separator_before, std::function<bool()> enabled, std::function<bool()> checked,
                 std::function<void()> run) {
  StudioAction a;
  a.name = std::move(name);
  a.shortcut = std::move(shortcut);
  a.keys = std::move(keys);
  a.menu = menu;
  a.modes = modes;
  a.repeat = repeat;
  a.separator_before = separator_before;
  a.enabled = std::move(enabled);
  a.checked = std::move(checked);
  a.run = std::move(run);
  return a;
}

}  // namespace

void Studio::build_actions() {
  using K = KeyChord;
  const auto simulating = [this] { return !edit_->active(); };
  const auto in_live = [this] { return !edit_->active() && view_.source != ViewSource::training; };
  const auto training_on = [this] { return training_.active(); };
  const auto training_off = [this] { return !training_.active(); };
  auto cmd = [this](Command c) { return [this, c] { run_command(c); }; };
  auto toggle = [](bool& flag) { return [&flag] { flag = !flag; }; };
  auto is_on = [](const bool& flag) { return [&flag] { return flag; }; };
  ActionTable& t = table_;
  using P = PathPrompt::Kind;

  // File
  t.add(act("Open...", "Ctrl+O", {K{GLFW_KEY_O, true}}, Menu::file, Modes::both, false, false, nullptr, nullptr,
            [this] { open_path_prompt(dialogs_.path, P::open, ""); }));
  {
    StudioAction recent = act(
        "Open recent", "", {}, Menu::file, Modes::both, false, false,
        [this] { return !settings_.recent_files.empty(); }, nullptr, nullptr);
    recent.submenu = [this] {
      for (const std::string& path : settings_.recent_files)
        if (ImGui::MenuItem(path.c_str())) actions_.open_path = path;
    };
    t.add(std::move(recent));
  }
  t.add(act("Save", "Ctrl+S", {K{GLFW_KEY_S, true}}, Menu::file, Modes::both, false, false, nullptr, nullptr,
            [this] { actions_.save_path = std::string(); }));
  t.add(act("Save as...", "Ctrl+Shift+S", {K{GLFW_KEY_S, true, true}}, Menu::file, Modes::both, false, false, nullptr,
            nullptr, [this] {
              if (edit_->active())
                edit_->request_save_as();
              else
                open_path_prompt(dialogs_.path, P::save_as, "scenario.json");
            }));
  t.add(act("Export screenshot (PNG)...", "", {}, Menu::file, Modes::both, false, true, nullptr, nullptr,
            [this] { open_path_prompt(dialogs_.path, P::export_png, "sfgm-studio.png"); }));
  t.add(act("Screenshot to sfgm-studio.png", "F12", {K{GLFW_KEY_F12}}, Menu::none, Modes::both, false, false, nullptr,
            nullptr, [this] { actions_.export_png = std::string("sfgm-studio.png"); }));
  t.add(act("Export replay (GIF, MP4)...", "", {}, Menu::file, Modes::simulate, false, false, simulating, nullptr,
            [this] { open_path_prompt(dialogs_.path, P::export_gif, "replay.gif"); }));
  t.add(act("Export trajectory (CSV, .jsonl)...", "", {}, Menu::file, Modes::simulate, false, false, simulating,
            nullptr, [this] { open_path_prompt(dialogs_.path, P::export_csv, "trajectory.csv"); }));
  t.add(act("Quit", "Ctrl+Q", {K{GLFW_KEY_Q, true}}, Menu::file, Modes::both, false, true, nullptr, nullptr,
            [this] { actions_.quit = true; }));

  // View
  t.add(act(
      "Edit the scenario", "E", {K{GLFW_KEY_E}}, Menu::view, Modes::both, false, false, nullptr,
      [this] { return edit_->active(); }, [this] { edit_->set_active(!edit_->active()); }));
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
    t.add(act(k.name, shortcut, keys, Menu::view, Modes::simulate, false, first, nullptr, is_on(*k.on), toggle(*k.on)));
    first = false;
  }
  t.add(act("All layers on", "0", {K{GLFW_KEY_0}}, Menu::view, Modes::simulate, false, false, nullptr, nullptr,
            [&l] { l.set_all(true); }));
  t.add(act("Legend", "L", {K{GLFW_KEY_L}}, Menu::view, Modes::simulate, false, true, nullptr,
            is_on(settings_.show_legend), toggle(settings_.show_legend)));
  t.add(act("Left panel", "Ctrl+1", {K{GLFW_KEY_1, true}}, Menu::view, Modes::both, false, false, nullptr,
            is_on(settings_.show_left_panel), toggle(settings_.show_left_panel)));
  t.add(act("Right panel", "Ctrl+2", {K{GLFW_KEY_2, true}}, Menu::view, Modes::both, false, false, nullptr,
            is_on(settings_.show_right_panel), toggle(settings_.show_right_panel)));
  t.add(act("Timeline", "Ctrl+3", {K{GLFW_KEY_3, true}}, Menu::view, Modes::both, false, false, nullptr,
            is_on(settings_.show_timeline), toggle(settings_.show_timeline)));
  t.add(act("Fit to scenario", "F", {K{GLFW_KEY_F}}, Menu::view, Modes::simulate, false, false, nullptr, nullptr,
            [this] { actions_.fit = true; }));
  t.add(act("Camera follows the robot", "V", {K{GLFW_KEY_V}}, Menu::view, Modes::simulate, false, false, nullptr,
            is_on(settings_.follow_robot), toggle(settings_.follow_robot)));
  t.add(act("Reset layers to their defaults", "", {}, Menu::view, Modes::simulate, false, false, nullptr, nullptr,
            [this] {
              settings_.layers = SceneLayers{};
              notify("layers reset to their defaults");
            }));
  t.add(act("Vertical sync", "", {}, Menu::view, Modes::simulate, false, false, nullptr, is_on(settings_.vsync),
            toggle(settings_.vsync)));

  // Simulation
  t.add(act(
      "Play / pause", "Space", {K{GLFW_KEY_SPACE}}, Menu::simulation, Modes::simulate, false, false, simulating,
      [this] { return !steps_.paused(); }, cmd(Command::play_pause)));
  t.add(act("Step one decision", "Right", {K{GLFW_KEY_RIGHT}}, Menu::simulation, Modes::simulate, true, false, in_live,
            nullptr, cmd(Command::step_forward)));
  t.add(act("Step back one frame", "Left", {K{GLFW_KEY_LEFT}}, Menu::simulation, Modes::simulate, true, false, in_live,
            nullptr, cmd(Command::step_back)));
  t.add(act("Continue from this frame", "B", {K{GLFW_KEY_B}}, Menu::simulation, Modes::simulate, false, false, in_live,
            nullptr, cmd(Command::branch)));
  t.add(act("Faster (x2)", "+", {K{GLFW_KEY_EQUAL}, K{GLFW_KEY_KP_ADD}}, Menu::simulation, Modes::simulate, true, false,
            simulating, nullptr, cmd(Command::faster)));
  t.add(act("Slower (x0.5)", "-", {K{GLFW_KEY_MINUS}, K{GLFW_KEY_KP_SUBTRACT}}, Menu::simulation, Modes::simulate, true,
            false, simulating, nullptr, cmd(Command::slower)));
  t.add(act("Reset the episode", "R", {K{GLFW_KEY_R}}, Menu::simulation, Modes::simulate, false, true, simulating,
            nullptr, cmd(Command::reset)));
  t.add(act("New seed", "N", {K{GLFW_KEY_N}}, Menu::simulation, Modes::simulate, false, false, simulating, nullptr,
            cmd(Command::new_seed)));
  t.add(act("First frame", "Home", {K{GLFW_KEY_HOME}}, Menu::simulation, Modes::simulate, false, true, in_live, nullptr,
            cmd(Command::first_frame)));
  t.add(act("Last frame", "End", {K{GLFW_KEY_END}}, Menu::simulation, Modes::simulate, false, false, in_live, nullptr,
            cmd(Command::last_frame)));
  t.add(act("Previous episode", "[", {K{GLFW_KEY_LEFT_BRACKET}}, Menu::simulation, Modes::simulate, false, true,
            nullptr, nullptr, [this] { show_episode(-1); }));
  t.add(act("Next episode", "]", {K{GLFW_KEY_RIGHT_BRACKET}}, Menu::simulation, Modes::simulate, false, false, nullptr,
            nullptr, [this] { show_episode(+1); }));
  t.add(act("Jump to the first collision", "C", {K{GLFW_KEY_C}}, Menu::simulation, Modes::simulate, false, false,
            in_live, nullptr, cmd(Command::jump_collision)));
  t.add(act("Jump to the largest heading change", "H", {K{GLFW_KEY_H}}, Menu::simulation, Modes::simulate, false, false,
            in_live, nullptr, cmd(Command::jump_heading)));

  t.add(act(
      "Side by side: the other parameter sources as ghosts", "G", {K{GLFW_KEY_G}}, Menu::simulation, Modes::simulate,
      false, true, nullptr, [this] { return ghosts_.active(); }, [this] { toggle_ghosts(); }));

  t.add(act("Switch between the policy and the fixed parameters", "P", {K{GLFW_KEY_P}}, Menu::simulation,
            Modes::simulate, false, false, simulating, nullptr, cmd(Command::toggle_policy)));

  // Training
  t.add(act("Start", "", {}, Menu::training, Modes::simulate, false, false, training_off, nullptr,
            cmd(Command::start_training)));
  t.add(act(
      "Pause", "", {}, Menu::training, Modes::simulate, false, false,
      [this] { return training_.worker.phase() == TrainingPhase::running; }, nullptr, cmd(Command::pause_training)));
  t.add(act(
      "Resume", "", {}, Menu::training, Modes::simulate, false, false,
      [this] { return training_.worker.phase() == TrainingPhase::paused; }, nullptr, cmd(Command::resume_training)));
  t.add(act("Stop", "", {}, Menu::training, Modes::simulate, false, false, training_on, nullptr,
            cmd(Command::stop_training)));
  t.add(act("Load policy...", "", {}, Menu::training, Modes::simulate, false, true, nullptr, nullptr, [this] {
    // The shipped policy's directory, wherever the studio was started from.
    const std::string shipped = (sfgm::data_dir() / "assets" / "ql-sfgm.policy").string();
    open_path_prompt(dialogs_.path, P::load_policy, shipped.c_str());
  }));
  t.add(act("Save policy...", "", {}, Menu::training, Modes::simulate, false, false, nullptr, nullptr,
            [this] { open_path_prompt(dialogs_.path, P::save_policy, "studio.policy"); }));
  t.add(act("Drive with the trained policy", "", {}, Menu::training, Modes::simulate, false, false, nullptr, nullptr,
            cmd(Command::use_trained_policy)));
  t.add(act("Drive with the fixed parameters", "", {}, Menu::training, Modes::simulate, false, false, nullptr, nullptr,
            cmd(Command::use_fixed_parameters)));

  // Help
  t.add(act("Keyboard shortcuts", "F1", {K{GLFW_KEY_F1}}, Menu::help, Modes::both, false, false, nullptr,
            is_on(actions_.show_help), toggle(actions_.show_help)));
  t.add(act("About", "", {}, Menu::help, Modes::both, false, false, nullptr, nullptr,
            [this] { actions_.show_about = true; }));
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
