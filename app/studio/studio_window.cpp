#include "app/studio/studio_window.hpp"

#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include <iostream>
#include <stdexcept>

#include "app/studio/key_queue_glfw.hpp"

namespace sfgm::studio {

StudioWindow::StudioWindow(int width, int height, bool visible) {
  glfwSetErrorCallback([](int code, const char* text) { std::cerr << "GLFW error " << code << ": " << text << "\n"; });
  if (!glfwInit()) throw std::runtime_error("cannot initialise GLFW (is DISPLAY set? try xvfb-run)");
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  glfwWindowHint(GLFW_VISIBLE, visible ? GLFW_TRUE : GLFW_FALSE);
  glfwWindowHint(GLFW_SCALE_TO_MONITOR, GLFW_TRUE);
  handle = glfwCreateWindow(width, height, "SFGM Studio", nullptr, nullptr);
  if (handle == nullptr) {
    glfwTerminate();
    throw std::runtime_error("cannot create a window with an OpenGL 3.3 core context");
  }
  glfwMakeContextCurrent(handle);
  install_key_queue(handle, keys);  // before ImGui's backend, which chains its key callback to it
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;  // panel state lives in our settings file
  imgui_glfw = ImGui_ImplGlfw_InitForOpenGL(handle, true);
  imgui_gl = ImGui_ImplOpenGL3_Init("#version 330 core");
}

StudioWindow::~StudioWindow() {
  if (imgui_gl) ImGui_ImplOpenGL3_Shutdown();
  if (imgui_glfw) ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
  glfwDestroyWindow(handle);
  glfwTerminate();
}

}  // namespace sfgm::studio
