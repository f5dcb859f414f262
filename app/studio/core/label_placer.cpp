#include "app/studio/core/label_placer.hpp"

#include <algorithm>
#include <cmath>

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

// Whether segment s, widened by its half width, enters the box (Liang-Barsky clipping of the
// segment against the box grown by the half width).
bool crosses(const AvoidSegment& s, const LabelBox& box) {
  const float w = s.half_width_px;
  const float x0 = box.x0 - w, y0 = box.y0 - w, x1 = box.x1 + w, y1 = box.y1 + w;
  const float dx = s.bx - s.ax, dy = s.by - s.ay;
  float t0 = 0.0f, t1 = 1.0f;
  auto clip = [&t0, &t1](float p, float q) {
    if (p == 0.0f) return q >= 0.0f;
    const float t = q / p;
    if (p < 0.0f) {
      if (t > t1) return false;
      t0 = std::max(t0, t);
    } else {
      if (t < t0) return false;
      t1 = std::min(t1, t);
    }
    return true;
  };
  return clip(-dx, s.ax - x0) && clip(dx, x1 - s.ax) && clip(-dy, s.ay - y0) && clip(dy, y1 - s.ay) && t0 < t1;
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

void LabelPlacer::avoid_disc(float cx, float cy, float radius_px) {
  avoided_.push_back({cx - radius_px, cy - radius_px, cx + radius_px, cy + radius_px});
}

void LabelPlacer::avoid_box(float x0, float y0, float x1, float y1) { avoided_.push_back({x0, y0, x1, y1}); }

void LabelPlacer::keep_within(float x0, float y0, float x1, float y1) {
  bounded_ = true;
  bounds_ = {x0, y0, x1, y1};
}

bool LabelPlacer::inside(const LabelBox& box) const {
  return !bounded_ || (box.y0 >= bounds_.y0 && box.y1 <= bounds_.y1);
}

bool LabelPlacer::free(const LabelBox& box) const {
  return free_of(placed_, box) && free_of(avoided_, box) &&
         std::none_of(segments_.begin(), segments_.end(), [&box](const AvoidSegment& s) { return crosses(s, box); });
}

LabelBox LabelPlacer::place(float x, float y, float width, float height, LabelKind kind, int near_moves) {
  if (bounded_) {  // inside the viewport where it fits: cut at its edge, a label cannot be read
    x = std::clamp(x, bounds_.x0, std::max(bounds_.x0, bounds_.x1 - width));
    y = std::clamp(y, bounds_.y0, std::max(bounds_.y0, bounds_.y1 - height));
  }
  const LabelBox wanted{x, y, x + width, y + height, kind};
  const float step = height + 1.0f;  // one pixel of gap, so two boxes never share an edge
  auto good = [this](const LabelBox& b) { return inside(b) && free(b); };
  // The nearest free row, below first, then above: a label stays by what it names.
  LabelBox box = wanted;
  bool found = good(box);
  for (int move = 1; move <= near_moves && !found; ++move) {
    for (const float dy : {move * step, -move * step}) {
      box = shifted(wanted, dy);
      if (good(box)) {
        found = true;
        break;
      }
    }
  }
  // A crowd: the nearest row inside the bounds that covers nothing, below then above, else the
  // first row below that covers no label (only other labels are a hard limit: each move passes
  // at least one of them, so it ends).
  if (!found && bounded_) {
    const int rows = static_cast<int>((bounds_.y1 - bounds_.y0) / step) + 1;
    for (int move = near_moves + 1; move <= rows && !found; ++move)
      for (const float dy : {move * step, -move * step}) {
        box = shifted(wanted, dy);
        if (good(box)) {
          found = true;
          break;
        }
      }
  }
  if (!found) {
    box = shifted(wanted, (near_moves + 1) * step);
    while (!free_of(placed_, box)) box = shifted(box, step);
  }
  placed_.push_back(box);
  return box;
}

}  // namespace sfgm::studio
