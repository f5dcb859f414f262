#pragma once
// Who backs out of a passage too narrow for two: the guide does. The global path is sampled
// once per episode, each sample's free width measured across the path; the stretches
// narrower than the passing width are the narrow passages. Arriving at one while somebody
// inside it walks towards it, the robot waits at the wide spot before its entrance until
// nobody comes the other way (docs/MODEL.md, "Giving way before a narrow passage": a rule the
// paper does not have). It does not back out of a passage it is already in.
#include <cstddef>
#include <memory>
#include <vector>

#include "core/sim/agents.hpp"
#include "core/sim/path_planner.hpp"
#include "core/sim/sight_lines.hpp"

namespace sfgm {

// How long the robot gives way before one passage at most (s).
constexpr double kGiveWayPatience_s = 10.0;

struct NarrowStretch {
  double from_m = 0.0, to_m = 0.0;  // arc length along the path
};

// What depends only on the path and the map: the path's samples, their free widths and the
// narrow stretches. Measured once per path (PlanCache shares it between the episodes of one
// scenario); an episode's progress and waits are its own (NarrowPassages).
struct NarrowPassageLayout {
  std::vector<Vec2> samples, tangents;
  std::vector<double> arc_m, width_m;
  std::vector<NarrowStretch> stretches;
};
// pass_width_m <= 0: no passage is narrow (the rule is off).
NarrowPassageLayout measure_narrow_passages(const Path& path, const SightLines& sight, double pass_width_m);

class NarrowPassages {
 public:
  NarrowPassages() : NarrowPassages(std::make_shared<const NarrowPassageLayout>()) {}
  // The path's own layout, measured here.
  NarrowPassages(const Path& path, const SightLines& sight, double pass_width_m);
  // A layout measured before (shared, never changed).
  explicit NarrowPassages(std::shared_ptr<const NarrowPassageLayout> layout);

  const std::vector<NarrowStretch>& stretches() const { return layout_->stretches; }
  // The narrow stretch whose entrance is within hold distance ahead of the robot at `robot`
  // (null when there is none, or the robot is inside one). Tracks the robot's progress along
  // the path: call it once per decision.
  const NarrowStretch* entrance_ahead(const Vec2& robot);
  // The robot gave way before `stretch` for another dt_s. After kGiveWayPatience_s at one passage it
  // stops giving way there and goes in (a stream of people would hold it for ever).
  void note_wait(const NarrowStretch& stretch, double dt_s);
  // Whether the robot (at its progress of the last entrance_ahead()) is inside a narrow
  // stretch or within the clear-out distance past one's exit: no place to stand and wait in.
  bool in_or_at_exit() const;
  // From the robot's progress of the last entrance_ahead(), over the next `ahead_m` of path:
  // the narrowest free width across it (capped at twice the pass width; +inf without
  // samples), and the largest change of the path's direction from its direction here (rad).
  double width_ahead_m(double ahead_m) const;
  double turn_ahead_rad(double ahead_m) const;
  // Whether `person` is inside `stretch` (or about to enter it from its far end) and walks
  // against the path, or stands there wanting to (`wants`: the unit direction to his goal,
  // zero when unknown): the robot at its entrance waits for him.
  bool comes_the_other_way(const NarrowStretch& stretch, const AgentState& person, const Vec2& wants) const;
  // Where the robot waits while it gives way before `stretch`: beside the path at the wide
  // spot (the robot's own place on the path, or further back from the entrance if there is
  // room), on the right (the keep-right convention) or, with no room there, on the left.
  Vec2 waiting_point(const NarrowStretch& stretch, const SightLines& sight) const;

 private:
  std::size_t nearest_sample(const Vec2& p, std::size_t from, std::size_t to) const;
  std::size_t end_of_look(double ahead_m) const;  // one past the last sample within ahead_m

  std::shared_ptr<const NarrowPassageLayout> layout_;
  std::vector<double> waited_s_;  // per stretch
  std::size_t progress_ = 0;
};

}  // namespace sfgm
