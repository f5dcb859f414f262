#pragma once
// The ruler (M, View menu): while it is on, a left drag in the viewport measures from where it
// was pressed to where the mouse is, in metres and as an angle (counter-clockwise from the
// world's +x axis, the scenario's own frame); the last measure stays drawn until the next
// press. It takes the left button from drag to perturb, pinning and the editor's tools while
// on; Esc (or M again) leaves it. Works in simulate and edit mode. No GL here.
#include <nlohmann/json.hpp>
#include <optional>

#include "core/base/vec2.hpp"

namespace sfgm::studio {

struct Measure {
  Vec2 from{0, 0}, to{0, 0};
  double length_m() const { return (to - from).norm(); }
  double angle_deg() const;  // of to - from, in (-180, 180]
};

class Ruler {
 public:
  bool active() const { return active_; }
  void set_active(bool on);
  // Once per frame with the mouse in world metres: a press over the viewport starts a measure,
  // holding the button stretches it, the release keeps it.
  void frame(const Vec2& mouse_m, bool pressed, bool down, bool in_viewport);
  const std::optional<Measure>& measure() const { return measure_; }
  bool dragging() const { return dragging_; }

 private:
  bool active_ = false;
  bool dragging_ = false;
  std::optional<Measure> measure_;
};

// --info's /ruler: null when off, else {active, dragging, and the measure: from_m, to_m,
// length_m, angle_deg (null before the first)}.
nlohmann::json ruler_json(const Ruler& ruler);

}  // namespace sfgm::studio
