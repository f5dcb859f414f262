#pragma once
// Where the viewport's text boxes go: each one is moved by whole rows until it overlaps none
// placed before it. One placer serves every kind of label of a frame (the agents' names, the
// state zones' names, the robot's force terms, the people's own forces), so that labels of different kinds near the
// robot do not cover each other either. No ImGui here, so it is unit-tested headless.
#include <vector>

namespace sfgm::studio {

// What a label names (for --info and the tests; placement treats every kind alike).
enum class LabelKind { agent, zone, force, people_force };
const char* label_kind_name(LabelKind kind);

struct LabelBox {
  float x0 = 0, y0 = 0, x1 = 0, y1 = 0;  // screen pixels, y down
  LabelKind kind = LabelKind::agent;
  bool overlaps(const LabelBox& o) const { return x0 < o.x1 && o.x0 < x1 && y0 < o.y1 && o.y0 < y1; }
};

class LabelPlacer {
 public:
  // Where a box of this size, wanted with its top-left corner at (x, y), is drawn; it is then
  // taken. It keeps its x and moves by whole rows (its height and a pixel): to the nearest free
  // row within `near_moves` rows, below before above, else to the first free row below those.
  // It never overlaps a box placed before it.
  LabelBox place(float x, float y, float width, float height, LabelKind kind = LabelKind::agent, int near_moves = 8);
  const std::vector<LabelBox>& placed() const { return placed_; }

 private:
  std::vector<LabelBox> placed_;
};

}  // namespace sfgm::studio
