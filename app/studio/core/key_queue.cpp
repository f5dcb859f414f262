#include "app/studio/core/key_queue.hpp"

#include <algorithm>

namespace sfgm::studio {

std::vector<KeyPress> KeyQueue::take() {
  std::vector<KeyPress> out;
  out.swap(presses_);
  return out;
}

bool FrameKeys::pressed(int key, bool ctrl, bool repeat) const {
  return std::any_of(presses.begin(), presses.end(), [&](const KeyPress& p) {
    return p.key == key && p.ctrl == ctrl && !p.alt && (repeat || !p.repeat);
  });
}

bool FrameKeys::pressed_shift(int key, bool ctrl, bool shift, bool repeat) const {
  return std::any_of(presses.begin(), presses.end(), [&](const KeyPress& p) {
    return p.key == key && p.ctrl == ctrl && p.shift == shift && !p.alt && (repeat || !p.repeat);
  });
}

}  // namespace sfgm::studio
