#pragma once
// The studio's window: GLFW's window and OpenGL 3.3 context, ImGui's context and backends, and
// the key queue its key callback fills (installed before ImGui's, which chains to it). RAII.
#include "app/studio/core/key_queue.hpp"

struct GLFWwindow;

namespace sfgm::studio {

struct StudioWindow {
  KeyQueue keys;  // before the window: its key callback points at it
  GLFWwindow* handle = nullptr;
  bool imgui_glfw = false, imgui_gl = false;

  StudioWindow(int width, int height, bool visible);
  ~StudioWindow();
  StudioWindow(const StudioWindow&) = delete;
  StudioWindow& operator=(const StudioWindow&) = delete;
};

}  // namespace sfgm::studio
