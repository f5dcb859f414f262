#pragma once
// The GLFW side of the key queue (core/key_queue.hpp): a key callback that fills it.
#include "app/studio/core/key_queue.hpp"

struct GLFWwindow;

namespace sfgm::studio {

// Installs the callback on `window` (call before ImGui_ImplGlfw_InitForOpenGL, which then
// chains to it) and keeps `queue` as the window's user pointer.
void install_key_queue(GLFWwindow* window, KeyQueue& queue);

}  // namespace sfgm::studio
