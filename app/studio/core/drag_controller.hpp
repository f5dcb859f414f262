#pragma once
// Drag to perturb: in the live episode, a left drag on a person or the partner holds it with
// a hand (core/sim/episode.hpp, like the Box2D testbed's mouse joint) while the episode runs;
// the robot senses and reacts to where it is pulled, and every frame records it as usual.
// A drag on a paused episode plays it while the button is held. The hold starts once the mouse
// has moved more than kClickSlopPx from the press: a press and release in place is a click
// (it pins the agent in the Inspector, agent_pin.hpp) and leaves the episode as it was. The
// mouse comes in as world coordinates and button states (studio_drag.cpp reads them from ImGui).
#include <optional>
#include <string>

#include "app/studio/core/agent_pin.hpp"
#include "app/studio/core/live_simulation.hpp"
#include "app/studio/core/step_controller.hpp"

namespace sfgm::studio {

// The mouse as the viewport sees it this frame.
struct DragMouse {
  Vec2 world_m = Vec2::Zero();
  bool down = false;         // the left button is held
  bool clicked = false;      // and was pressed this frame
  bool in_viewport = false;  // over the scene, not a panel
  double pixels_per_m = 1.0;
  double moved_px = 0.0;  // the farthest the mouse went from the press (screen pixels)
};

// The agent a press at `mouse_m` takes: the nearest whose centre is within `reach_m`.
struct DragPick {
  Hand::Agent agent = Hand::Agent::person;
  int person = 0;
  std::string name;  // "partner", the person's scenario name, or "person N"
};
std::optional<DragPick> pick_drag_agent(const Frame& frame, const Scenario& scenario, const Vec2& mouse_m,
                                        double reach_m);

class DragController {
 public:
  // Once per frame. `live_head`: the live episode's newest frame is shown and it runs on.
  void frame(const DragMouse& mouse, bool live_head, std::size_t cursor, LiveSimulation& live, StepController& steps);
  bool active() const { return held_.has_value(); }
  // The agent held ("" when none).
  const std::string& name() const;

 private:
  struct Held {
    DragPick pick;
    bool resume_paused = false;  // the episode was paused: pause it again on release
  };
  std::optional<Held> held_;
  std::optional<DragPick> pressed_;  // pressed on an agent, not moved beyond the click's slop yet
};

}  // namespace sfgm::studio
