#include "app/studio/label_placer.hpp"

#include <algorithm>

namespace sfgm::studio {

namespace {

bool free_of(const std::vector<LabelBox>& placed, const LabelBox& box) {
  return std::none_of(placed.begin(), placed.end(), [&box](const LabelBox& other) { return box.overlaps(other); });
}

LabelBox shifted(LabelBox box, float dy) {
  box.y0 += dy;
  box.y1 += dy;
  return box;
}

}  // namespace

const char* label_kind_name(LabelKind kind) {
  switch (kind) {
    case LabelKind::agent:
      return "agent";
    case LabelKind::zone:
      return "zone";
    case LabelKind::force:
      return "force";
    case LabelKind::people_force:
      return "people_force";
  }
  return "?";
}

LabelBox LabelPlacer::place(float x, float y, float width, float height, LabelKind kind, int near_moves) {
  const LabelBox wanted{x, y, x + width, y + height, kind};
  const float step = height + 1.0f;  // one pixel of gap, so two boxes never share an edge
  // The nearest free row, below first, then above: a label stays by what it names.
  LabelBox box = wanted;
  bool found = free_of(placed_, box);
  for (int move = 1; move <= near_moves && !found; ++move) {
    for (const float dy : {move * step, -move * step}) {
      box = shifted(wanted, dy);
      if (free_of(placed_, box)) {
        found = true;
        break;
      }
    }
  }
  // A crowd of labels: below all of them. Each move passes at least one box, so it ends.
  if (!found) {
    box = shifted(wanted, (near_moves + 1) * step);
    while (!free_of(placed_, box)) box = shifted(box, step);
  }
  placed_.push_back(box);
  return box;
}

}  // namespace sfgm::studio
