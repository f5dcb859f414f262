#pragma once
// --input-script FILE: replays timed mouse and key events through the same path as real
// input, for tests and demos. This part reads the script and says, frame by frame, which step
// is due (input_script_glfw.hpp performs it: keys and characters go through the GLFW callbacks
// that imgui_impl_glfw installed; the mouse position and buttons are set on ImGuiIO between the
// backend's NewFrame and ImGui::NewFrame, as ImGui 1.86 reads them from GLFW there). One
// step per frame. Lines (world coordinates in metres, converted with the camera):
//   move X Y | down | up | click X Y | dblclick X Y | drag X1 Y1 X2 Y2
//   move_px X Y                       screen pixels
//   key NAME [ctrl] [shift]           NAME: A..Z, 0..9, ENTER, ESCAPE, DELETE, LEFT, ...
//                                     (pressed on one frame, released on the next)
//   tap NAME [N]                      N presses and releases all within one frame (a fast typist)
//   text STRING                       typed characters (the rest of the line)
//   wait N | sleep SECONDS | screenshot PATH | quit | crash (exit at once, no clean-up)
//   info PATH                         what is shown, as --info writes it, at this frame
//   export PATH                       the replay export of File (GIF, or MP4 for .mp4)
//   wait_export                       until no export is running
//   wait_training_frame               until the viewport shows a frame of the training in progress
//   wait_training_playing             until the viewport plays a trained episode the training waits for
//   wait_training_end                 until the training has ended and its kept episodes are listed
//   menu MENU ITEM                    the menu item, as a click on it does (when it is enabled)
//   close                             the window manager's close button (glfwSetWindowShouldClose)
//   click_px X Y | dblclick_px X Y    move to screen pixels and click (twice)
// `sleep` counts the studio's clock (frame_clock.hpp), which a scripted run advances by a fixed
// step per frame (1/60 s unless --frame-dt says otherwise): `sleep 2` is 120 frames, and what
// plays at 1x meanwhile is 2 s of simulation on any machine.
// The wait_* steps wait for what they name, not for a time: a training or an export runs on
// threads of its own and takes longer on a busy machine, and a count of frames or seconds that
// assumes its speed fails there. One that waits longer than its wall-time limit
// (--script-wait-limit) throws, naming the script's line: what it waits for is not coming, and
// saying so beats a test killed by its timeout with nothing to read.
#include <chrono>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "app/studio/core/studio_state.hpp"

namespace sfgm::studio {

// What the wait_* steps wait for, as the studio stands at the start of the frame.
// `clock_s` is what `sleep` counts.
struct ScriptConditions {
  double clock_s = 0.0;               // the studio's clock (FrameClock::now_s)
  bool exporting = false;             // a replay export is running
  bool training_frame_shown = false;  // the viewport shows a frame of a training that runs (or is paused)
  bool training_playing = false;      // the viewport plays a trained episode that the training waits for
  bool training_ended = false;        // a training ran, ended, and its kept episodes are in the list
};

// One step of a script; a line may give several (`click`: move, down, up).
struct ScriptStep {
  enum class Type {
    move_world,
    move_px,
    down,
    up,
    key_down,
    key_up,
    key_tap,
    text,
    wait,
    sleep,
    screenshot,
    info,
    export_replay,
    wait_export,
    wait_training_frame,
    wait_training_playing,
    wait_training_end,
    menu_item,
    quit,
    close,
    crash
  };
  Type type = Type::wait;
  double x = 0, y = 0;
  int key = 0;  // GLFW's code (key_codes.hpp)
  bool ctrl = false, shift = false;
  int frames = 0;
  std::string text;  // typed text, a path, a menu item; a wait_* step's own name
  int line = 0;      // in the script file, for messages
};

// The mouse as the script has set it (screen pixels); `scripted`: the script moves it.
struct ScriptMouse {
  float x = 0, y = 0;
  bool down = false;
  bool scripted = false;
};

class InputScript {
 public:
  // Throws std::runtime_error naming the file and line. `wait_limit_s`: wall seconds a wait_*
  // step may wait.
  static InputScript load(const std::filesystem::path& file, double wait_limit_s = 200.0);
  // Once per frame: the step due this frame, or null (waiting, sleeping, held, finished).
  // The steps that ask the studio for something (export, menu, info, screenshot, quit) are done
  // here on `actions`, the mouse's buttons and pixel moves on mouse(); the caller performs the
  // returned step's own input (world moves, keys, text, close, crash).
  const ScriptStep* advance(const ScriptConditions& now, Actions& actions);
  ScriptMouse& mouse() { return mouse_; }
  const std::vector<ScriptStep>& steps() const { return steps_; }
  bool finished() const { return next_ >= steps_.size(); }

 private:
  void parse_line(const std::string& line, int number);
  bool holds(const ScriptConditions& now) const;                   // the next step waits for something not there yet
  void check_wait_limit();                                         // throws once the waiting step has waited too long
  void take(const ScriptStep& s, double now_s, Actions& actions);  // what the script itself does

  std::vector<ScriptStep> steps_;
  std::string file_;
  double wait_limit_s_ = 200.0;
  std::optional<std::chrono::steady_clock::time_point> waiting_since_;  // of the wait_* step that holds
  std::size_t next_ = 0;
  int waiting_ = 0;
  double sleep_until_s_ = 0.0;
  ScriptMouse mouse_;
};

}  // namespace sfgm::studio
