#pragma once
// Click an agent to pin it in the Inspector: a click (pressed and released without moving
// more than kClickSlopPx, so never the start of a drag to perturb) on the robot, the partner
// or a person pins it; the Inspector then shows its live values at every frame shown, while
// playing, stepping or replaying. A click on empty floor, Esc or the Unpin button lets go.
// No GL here: the studio feeds the mouse, the panel and --info read pinned_values().
#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/base/scenario.hpp"
#include "core/sim/trajectory.hpp"

namespace sfgm::studio {

// A press that moves at most this far (screen pixels) before its release is a click.
inline constexpr double kClickSlopPx = 4.0;

// Tells a click from a drag, frame by frame: armed by a press over the viewport, fired by its
// release if the mouse never moved farther than kClickSlopPx from where it was pressed.
class ViewportClick {
 public:
  // `moved_px`: the farthest the mouse went from the press so far. True on the click's frame.
  bool frame(bool pressed, bool released, bool in_viewport, double moved_px);

 private:
  bool armed_ = false;
};

struct AgentPin {
  enum class Kind { robot, partner, person };
  Kind kind = Kind::robot;
  int person = 0;  // Kind::person: the index in Frame::people
};

// The agent whose disc (plus `reach_m`) holds `at_m`, the nearest; none on empty floor.
std::optional<AgentPin> pick_pin_agent(const Frame& frame, const Vec2& at_m, double reach_m);

// One force acting on the pinned agent, as the panel lists it.
struct PinnedForce {
  std::string name;
  Vec2 value{0, 0};
  std::string unit;  // "N" (the robot's SFGM terms) or "m/s^2" (a person's model, per unit mass)
};

// The pinned agent's values at one frame.
struct PinnedValues {
  bool present = false;  // the frame has that agent (a person index beyond it: not)
  std::string name;      // "robot", "partner", the person's scenario name or "person N"
  AgentState state;
  std::optional<std::int64_t> track_id;  // a replayed person's id in its track file
  std::vector<PinnedForce> forces;
  std::string forces_note;  // why none are listed, when none are
};
PinnedValues pinned_values(const Frame& frame, const Scenario& scenario, const AgentPin& pin);

// --info's /pinned: kind, name, frame_index, position_m, velocity_mps, speed_mps, heading_deg,
// track_id (null unless replayed), forces {name: [x, y]}; present false when the frame lacks it.
nlohmann::json pinned_json(const PinnedValues& v, const Frame& frame, const AgentPin& pin);

}  // namespace sfgm::studio
