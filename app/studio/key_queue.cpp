#include "app/studio/key_queue.hpp"

#include <GLFW/glfw3.h>

#include <algorithm>

namespace sfgm::studio {

void KeyQueue::install(GLFWwindow* window) {
  glfwSetWindowUserPointer(window, this);
  glfwSetKeyCallback(window, &KeyQueue::on_key);
}

void KeyQueue::on_key(GLFWwindow* window, int key, int /*scancode*/, int action, int mods) {
  if (action == GLFW_RELEASE) return;
  auto* queue = static_cast<KeyQueue*>(glfwGetWindowUserPointer(window));
  if (queue == nullptr) return;
  KeyPress p;
  p.key = key;
  p.ctrl = (mods & GLFW_MOD_CONTROL) != 0;
  p.shift = (mods & GLFW_MOD_SHIFT) != 0;
  p.alt = (mods & GLFW_MOD_ALT) != 0;
  p.repeat = action == GLFW_REPEAT;
  queue->presses_.push_back(p);
}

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
