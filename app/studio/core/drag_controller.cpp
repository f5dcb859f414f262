#include "app/studio/core/drag_controller.hpp"

#include <limits>

namespace sfgm::studio {
namespace {

Hand hand_of(const DragPick& pick, const Vec2& target_m) {
  Hand hand;
  hand.agent = pick.agent;
  hand.person = pick.person;
  hand.target_m = target_m;
  return hand;
}

}  // namespace

std::optional<DragPick> pick_drag_agent(const Frame& frame, const Scenario& scenario, const Vec2& mouse_m,
                                        double reach_m) {
  double best = std::numeric_limits<double>::infinity();
  std::optional<DragPick> picked;
  if (const double d = (frame.partner.position - mouse_m).norm(); d < reach_m && d < best) {
    best = d;
    picked = DragPick{Hand::Agent::partner, 0, "partner"};
  }
  for (std::size_t i = 0; i < frame.people.size(); ++i) {
    const double d = (frame.people[i].position - mouse_m).norm();
    if (d >= reach_m || d >= best) continue;
    best = d;
    const std::string name = i < scenario.people.size() && !scenario.people[i].name.empty()
                                 ? scenario.people[i].name
                                 : "person " + std::to_string(i + 1);
    picked = DragPick{Hand::Agent::person, static_cast<int>(i), name};
  }
  return picked;
}

void DragController::frame(const DragMouse& mouse, bool live_head, std::size_t cursor, LiveSimulation& live,
                           StepController& steps) {
  if (held_) {
    if (mouse.down && live_head) {
      live.set_hand(hand_of(held_->pick, mouse.world_m));
      return;
    }
    live.set_hand(std::nullopt);
    if (held_->resume_paused) steps.pause();
    held_.reset();
    return;
  }
  if (pressed_) {
    // Released in place (a click), or the head moved on: no drag.
    if (!mouse.down || !live_head) {
      pressed_.reset();
      return;
    }
    if (mouse.moved_px <= kClickSlopPx) return;
    held_ = Held{*pressed_, steps.paused()};
    pressed_.reset();
    if (held_->resume_paused) steps.play();
    live.set_hand(hand_of(held_->pick, mouse.world_m));
    return;
  }
  if (!mouse.in_viewport || !live_head || !mouse.clicked) return;
  // The agent under the mouse: the nearest within its disc plus a few pixels.
  const double reach_m = 0.35 + 6.0 / mouse.pixels_per_m;
  pressed_ = pick_drag_agent(live.frame(cursor), live.scenario(), mouse.world_m, reach_m);
}

const std::string& DragController::name() const {
  static const std::string kNone;
  return held_ ? held_->pick.name : kNone;
}

}  // namespace sfgm::studio
