#pragma once
// Every key press since the last frame, in order. ImGui 1.86 keeps only whether a key is down
// when the frame starts, so a tap whose press and release both land between two frames is
// lost to ImGui::IsKeyPressed (five instant taps gave three steps). The queue is filled by a
// GLFW key callback installed before ImGui's backend, which chains to it (key_queue_glfw.hpp).
// Key codes are GLFW's (key_codes.hpp names the ones the studio's scripts use).
#include <vector>

namespace sfgm::studio {

struct KeyPress {
  int key = 0;
  bool ctrl = false, shift = false, alt = false;
  bool repeat = false;  // an auto-repeat of a held key
};

class KeyQueue {
 public:
  void push(const KeyPress& press) { presses_.push_back(press); }
  // The presses since the last call (the queue is emptied).
  std::vector<KeyPress> take();

 private:
  std::vector<KeyPress> presses_;
};

// The presses of one frame that the application (not a focused text field) receives.
struct FrameKeys {
  std::vector<KeyPress> presses;
  // Was `key` pressed this frame with exactly this Ctrl state (Shift: if `shift` is given)?
  bool pressed(int key, bool ctrl = false, bool repeat = false) const;
  bool pressed_shift(int key, bool ctrl, bool shift, bool repeat = false) const;
};

}  // namespace sfgm::studio
