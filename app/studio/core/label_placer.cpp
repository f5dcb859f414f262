#include "app/studio/core/label_placer.hpp"

#include <algorithm>
#include <cmath>

namespace sfgm::studio {

namespace {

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

namespace {
constexpr float kCellPx = 64.0f;
constexpr float kMostCells = 64.0f;  // per axis: a larger box is kept apart
}  // namespace

bool ScreenBuckets::cells_of(float x0, float y0, float x1, float y1, CellRange& r) {
  const float fx0 = std::floor(x0 / kCellPx), fy0 = std::floor(y0 / kCellPx);
  const float fx1 = std::floor(x1 / kCellPx), fy1 = std::floor(y1 / kCellPx);
  // Written so that NaN fails: a box not finite, or spanning many cells, is not in cells.
  if (!(fx1 >= fx0 && fy1 >= fy0 && fx1 - fx0 < kMostCells && fy1 - fy0 < kMostCells && std::abs(fx0) < 1e6f &&
        std::abs(fy0) < 1e6f))
    return false;
  r = {static_cast<int>(fx0), static_cast<int>(fy0), static_cast<int>(fx1), static_cast<int>(fy1)};
  return true;
}

void ScreenBuckets::add(int index, float x0, float y0, float x1, float y1) {
  count_ = std::max(count_, index + 1);
  CellRange r;
  if (!cells_of(x0, y0, x1, y1, r)) {
    apart_.push_back(index);
    return;
  }
  for (int cy = r.y0; cy <= r.y1; ++cy)
    for (int cx = r.x0; cx <= r.x1; ++cx) cells_[key(cx, cy)].push_back(index);
}

void LabelPlacer::avoid_disc(float cx, float cy, float radius_px) {
  avoid_box(cx - radius_px, cy - radius_px, cx + radius_px, cy + radius_px);
}

void LabelPlacer::avoid_box(float x0, float y0, float x1, float y1) {
  avoided_cells_.add(static_cast<int>(avoided_.size()), x0, y0, x1, y1);
  avoided_.push_back({x0, y0, x1, y1});
}

void LabelPlacer::avoid_segment(const AvoidSegment& s) {
  // Its box widened by its half width and a pixel: every box it crosses meets that one.
  const float w = s.half_width_px + 1.0f;
  segment_cells_.add(static_cast<int>(segments_.size()), std::min(s.ax, s.bx) - w, std::min(s.ay, s.by) - w,
                     std::max(s.ax, s.bx) + w, std::max(s.ay, s.by) + w);
  segments_.push_back(s);
}

void LabelPlacer::keep_within(float x0, float y0, float x1, float y1) {
  bounded_ = true;
  bounds_ = {x0, y0, x1, y1};
}

bool LabelPlacer::inside(const LabelBox& box) const {
  return !bounded_ || (box.y0 >= bounds_.y0 && box.y1 <= bounds_.y1);
}

bool LabelPlacer::free_of_placed(const LabelBox& box) const {
  return !placed_cells_.any(box.x0, box.y0, box.x1, box.y1,
                            [&](int k) { return box.overlaps(placed_[static_cast<std::size_t>(k)]); });
}

// The same answers as testing every label, area and arrow: only those whose cells meet the
// box's can meet it.
bool LabelPlacer::free(const LabelBox& box) const {
  return free_of_placed(box) && !avoided_cells_.any(box.x0, box.y0, box.x1, box.y1, [&](int k) {
    return box.overlaps(avoided_[static_cast<std::size_t>(k)]);
  }) && !segment_cells_.any(box.x0, box.y0, box.x1, box.y1, [&](int k) {
    return crosses(segments_[static_cast<std::size_t>(k)], box);
  });
}

LabelBox LabelPlacer::clamped(float x, float y, float width, float height, LabelKind kind) const {
  if (bounded_) {  // inside the viewport where it fits: cut at its edge, a label cannot be read
    x = std::clamp(x, bounds_.x0, std::max(bounds_.x0, bounds_.x1 - width));
    y = std::clamp(y, bounds_.y0, std::max(bounds_.y0, bounds_.y1 - height));
  }
  return {x, y, x + width, y + height, kind};
}

// The nearest free row within `near_moves` rows, below first, then above: a label stays by
// what it names.
bool LabelPlacer::find_near(const LabelBox& wanted, int near_moves, LabelBox& box) const {
  const float step = wanted.y1 - wanted.y0 + 1.0f;  // one pixel of gap, so two boxes never share an edge
  auto good = [this](const LabelBox& b) { return inside(b) && free(b); };
  box = wanted;
  if (good(box)) return true;
  for (int move = 1; move <= near_moves; ++move)
    for (const float dy : {move * step, -move * step}) {
      box = shifted(wanted, dy);
      if (good(box)) return true;
    }
  return false;
}

void LabelPlacer::take(const LabelBox& box) {
  placed_cells_.add(static_cast<int>(placed_.size()), box.x0, box.y0, box.x1, box.y1);
  placed_.push_back(box);
}

LabelBox LabelPlacer::place(float x, float y, float width, float height, LabelKind kind, int near_moves) {
  const LabelBox wanted = clamped(x, y, width, height, kind);
  const float step = height + 1.0f;
  auto good = [this](const LabelBox& b) { return inside(b) && free(b); };
  LabelBox box;
  bool found = find_near(wanted, near_moves, box);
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
    while (!free_of_placed(box)) box = shifted(box, step);
  }
  take(box);
  return box;
}

bool LabelPlacer::place_near(float x, float y, float width, float height, LabelKind kind, int near_moves,
                             LabelBox& placed) {
  if (!find_near(clamped(x, y, width, height, kind), near_moves, placed)) return false;
  take(placed);
  return true;
}

}  // namespace sfgm::studio
