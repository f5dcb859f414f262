#include "app/studio/input_script_glfw.hpp"

#include <GLFW/glfw3.h>
#include <imgui.h>

#include <cstdlib>
#include <iostream>

namespace sfgm::studio {
namespace {

void key_event(GLFWwindow* window, int key, int action, int mods) {
  // The installed callback (imgui_impl_glfw's, chaining to any user callback).
  GLFWkeyfun callback = glfwSetKeyCallback(window, nullptr);
  glfwSetKeyCallback(window, callback);
  if (callback != nullptr) callback(window, key, 0, action, mods);
}

void char_event(GLFWwindow* window, unsigned codepoint) {
  GLFWcharfun callback = glfwSetCharCallback(window, nullptr);
  glfwSetCharCallback(window, callback);
  if (callback != nullptr) callback(window, codepoint);
}

void key_step(GLFWwindow* window, const ScriptStep& s) {
  using T = ScriptStep::Type;
  const int action = s.type == T::key_down ? GLFW_PRESS : GLFW_RELEASE;
  const int mods = (s.ctrl ? GLFW_MOD_CONTROL : 0) | (s.shift ? GLFW_MOD_SHIFT : 0);
  if (s.type == T::key_down && s.ctrl) key_event(window, GLFW_KEY_LEFT_CONTROL, action, mods);
  if (s.type == T::key_down && s.shift) key_event(window, GLFW_KEY_LEFT_SHIFT, action, mods);
  key_event(window, s.key, action, mods);
  if (s.type == T::key_up && s.shift) key_event(window, GLFW_KEY_LEFT_SHIFT, action, 0);
  if (s.type == T::key_up && s.ctrl) key_event(window, GLFW_KEY_LEFT_CONTROL, action, 0);
}

}  // namespace

void apply_input_script(InputScript& script, GLFWwindow* window, const render::Camera& camera, Actions& actions,
                        const ScriptConditions& now) {
  ScriptMouse& mouse = script.mouse();
  if (const ScriptStep* s = script.advance(now, actions)) {
    using T = ScriptStep::Type;
    switch (s->type) {
      case T::move_world: {
        const Vec2 px = camera.world_to_screen({s->x, s->y});
        mouse.x = static_cast<float>(px.x());
        mouse.y = static_cast<float>(px.y());
        mouse.scripted = true;
        break;
      }
      case T::key_down:
      case T::key_up:
        key_step(window, *s);
        break;
      case T::key_tap:
        for (int i = 0; i < s->frames; ++i) {
          key_event(window, s->key, GLFW_PRESS, 0);
          key_event(window, s->key, GLFW_RELEASE, 0);
        }
        break;
      case T::text:
        for (unsigned char c : s->text) char_event(window, c);
        break;
      case T::close:
        glfwSetWindowShouldClose(window, GLFW_TRUE);
        break;
      case T::crash:
        std::cerr << "sfgm-studio: input script: crash (exit without cleaning up)\n";
        std::_Exit(70);
      default:
        break;  // done by the script itself
    }
  }
  if (mouse.scripted) {
    ImGuiIO& io = ImGui::GetIO();
    io.MousePos = ImVec2(mouse.x, mouse.y);
    io.MouseDown[0] = mouse.down;
  }
}

}  // namespace sfgm::studio
