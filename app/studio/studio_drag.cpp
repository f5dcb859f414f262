// Drag to perturb: in the live episode, a left drag on a person or the partner holds it with
// a hand (core/sim/episode.hpp, like the Box2D testbed's mouse joint) while the episode runs;
// the robot senses and reacts to where it is pulled, and every frame records it as usual.
// A drag on a paused episode plays it while the button is held.
#include <imgui.h>

#include <algorithm>
#include <limits>

#include "app/studio/studio_app.hpp"

namespace sfgm::studio {

void Studio::frame_drag(bool mouse_in_viewport) {
  const ImGuiIO& io = ImGui::GetIO();
  const Vec2 mouse = camera_.screen_to_world({io.MousePos.x, io.MousePos.y});
  const bool live_head = !edit_->active() && view_.source == ViewSource::live && !live_->done() &&
                         view_.cursor + 1 == live_->frame_count();
  if (drag_) {
    if (ImGui::IsMouseDown(ImGuiMouseButton_Left) && live_head) {
      Hand hand;
      hand.agent = drag_->agent;
      hand.person = drag_->person;
      hand.target_m = mouse;
      live_->set_hand(hand);
      return;
    }
    live_->set_hand(std::nullopt);
    if (drag_->resume_paused) steps_.pause();
    drag_.reset();
    return;
  }
  if (!mouse_in_viewport || !live_head || !ImGui::IsMouseClicked(ImGuiMouseButton_Left)) return;
  // The agent under the mouse: the nearest within its disc plus a few pixels.
  const Frame& f = live_->frame(view_.cursor);
  const double reach_m = 0.35 + 6.0 / camera_.pixels_per_m();
  double best = std::numeric_limits<double>::infinity();
  std::optional<Drag> picked;
  const Scenario& scenario = live_->scenario();
  if (const double d = (f.partner.position - mouse).norm(); d < reach_m && d < best) {
    best = d;
    picked = Drag{Hand::Agent::partner, 0, "partner", false};
  }
  for (std::size_t i = 0; i < f.people.size(); ++i) {
    const double d = (f.people[i].position - mouse).norm();
    if (d >= reach_m || d >= best) continue;
    best = d;
    const std::string name = i < scenario.people.size() && !scenario.people[i].name.empty()
                                 ? scenario.people[i].name
                                 : "person " + std::to_string(i + 1);
    picked = Drag{Hand::Agent::person, static_cast<int>(i), name, false};
  }
  if (!picked) return;
  picked->resume_paused = steps_.paused();
  if (picked->resume_paused) steps_.play();
  drag_ = picked;
  Hand hand;
  hand.agent = drag_->agent;
  hand.person = drag_->person;
  hand.target_m = mouse;
  live_->set_hand(hand);
}

}  // namespace sfgm::studio
