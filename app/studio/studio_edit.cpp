// The studio's side of edit mode: the window title with its dirty marker, edit mode's
// notices, and the live simulation rebuilt from the edited scenario (switching to simulate,
// opening, a new scenario, a restored autosave).
#include <GLFW/glfw3.h>

#include "app/studio/studio_app.hpp"

namespace sfgm::studio {

void Studio::frame_edit_mode() {
  if (auto rebuild = edit_->actions(actions_, timing_.now_s)) {
    const bool keep_camera = !rebuild->fit;
    try {
      open_scenario(std::move(rebuild->scenario), rebuild->path);
      if (!rebuild->path.empty()) settings_.add_recent(rebuild->path);
    } catch (const std::exception& e) {
      notify(std::string("cannot simulate the edited scenario: ") + e.what());
    }
    if (keep_camera) actions_.fit = false;
  }
  for (const std::string& text : edit_->take_notices()) notify(text);
  if (edit_->active()) steps_.pause();
  std::string title = edit_->title();
  if (!edit_->active() && view_.source == ViewSource::episode && view_.episode < session_.episodes.size())
    title = "SFGM Studio - replay " + session_.episodes[view_.episode].label;
  if (title != report_.title) {
    glfwSetWindowTitle(window_->handle, title.c_str());
    report_.title = title;
  }
}

}  // namespace sfgm::studio
