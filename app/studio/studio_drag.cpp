// Drag to perturb (core/drag_controller.hpp), fed with ImGui's mouse.
#include <imgui.h>

#include <cmath>

#include "app/studio/studio_app.hpp"

namespace sfgm::studio {

void Studio::frame_drag(bool mouse_in_viewport) {
  const ImGuiIO& io = ImGui::GetIO();
  DragMouse mouse;
  mouse.world_m = camera_.screen_to_world({io.MousePos.x, io.MousePos.y});
  mouse.down = ImGui::IsMouseDown(ImGuiMouseButton_Left);
  mouse.clicked = ImGui::IsMouseClicked(ImGuiMouseButton_Left);
  mouse.in_viewport = mouse_in_viewport;
  mouse.pixels_per_m = camera_.pixels_per_m();
  mouse.moved_px = std::sqrt(static_cast<double>(io.MouseDragMaxDistanceSqr[ImGuiMouseButton_Left]));
  const bool live_head = !edit_->active() && view_.source == ViewSource::live && !live_->done() &&
                         view_.cursor + 1 == live_->frame_count();
  drag_.frame(mouse, live_head, view_.cursor, *live_, steps_);
}

}  // namespace sfgm::studio
