#pragma once
// The GLFW and ImGui side of --input-script (core/input_script.hpp): performs the step due this
// frame as real input would come, through the callbacks imgui_impl_glfw installed.
#include "app/studio/core/input_script.hpp"
#include "render/camera.hpp"

struct GLFWwindow;

namespace sfgm::studio {

// Before ImGui::NewFrame, after the backend's NewFrame.
void apply_input_script(InputScript& script, GLFWwindow* window, const render::Camera& camera, Actions& actions,
                        const ScriptConditions& now);

}  // namespace sfgm::studio
