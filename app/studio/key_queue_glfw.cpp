#include "app/studio/key_queue_glfw.hpp"

#include <GLFW/glfw3.h>

#include "app/studio/core/key_codes.hpp"

namespace sfgm::studio {
namespace {

// The studio core names GLFW's key codes without including GLFW: they must stay the same.
static_assert(key::space == GLFW_KEY_SPACE && key::minus == GLFW_KEY_MINUS && key::digit0 == GLFW_KEY_0 &&
              key::equal == GLFW_KEY_EQUAL && key::a == GLFW_KEY_A && key::left_bracket == GLFW_KEY_LEFT_BRACKET &&
              key::right_bracket == GLFW_KEY_RIGHT_BRACKET && key::escape == GLFW_KEY_ESCAPE &&
              key::enter == GLFW_KEY_ENTER && key::tab == GLFW_KEY_TAB && key::backspace == GLFW_KEY_BACKSPACE &&
              key::del == GLFW_KEY_DELETE && key::right == GLFW_KEY_RIGHT && key::left == GLFW_KEY_LEFT &&
              key::down == GLFW_KEY_DOWN && key::up == GLFW_KEY_UP && key::home == GLFW_KEY_HOME &&
              key::end == GLFW_KEY_END && key::f1 == GLFW_KEY_F1 && key::f12 == GLFW_KEY_F12 &&
              key::left_shift == GLFW_KEY_LEFT_SHIFT && key::left_control == GLFW_KEY_LEFT_CONTROL);

void on_key(GLFWwindow* window, int key, int /*scancode*/, int action, int mods) {
  if (action == GLFW_RELEASE) return;
  auto* queue = static_cast<KeyQueue*>(glfwGetWindowUserPointer(window));
  if (queue == nullptr) return;
  KeyPress p;
  p.key = key;
  p.ctrl = (mods & GLFW_MOD_CONTROL) != 0;
  p.shift = (mods & GLFW_MOD_SHIFT) != 0;
  p.alt = (mods & GLFW_MOD_ALT) != 0;
  p.repeat = action == GLFW_REPEAT;
  queue->push(p);
}

}  // namespace

void install_key_queue(GLFWwindow* window, KeyQueue& queue) {
  glfwSetWindowUserPointer(window, &queue);
  glfwSetKeyCallback(window, &on_key);
}

}  // namespace sfgm::studio
