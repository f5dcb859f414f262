#pragma once
// Where the viewport's text boxes go: each one is moved by whole rows until it overlaps none
// placed before it. One placer serves every kind of label of a frame (the agents' names, the
// state zones' names, the robot's force terms, the people's own forces), so that labels of different kinds near the
// robot do not cover each other either. What a label must not cover besides other labels (the
// agents' discs, the force arrows, the outcome banner) is registered first with `avoid`, and
// `keep_within` keeps boxes inside the viewport. No ImGui here, so it is unit-tested headless.
#include <cstdint>
#include <unordered_map>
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

// A screen segment a label must not cross (an arrow), `half_width_px` either side of it.
struct AvoidSegment {
  float ax = 0, ay = 0, bx = 0, by = 0, half_width_px = 1;
};

// Which of a list of screen boxes may meet an area: each is kept in the 64 px cells its box
// covers, so a test looks at the few near the area, not at every label of a crowd of 400. A
// box too large or not finite is kept apart and looked at by every test.
class ScreenBuckets {
 public:
  void add(int index, float x0, float y0, float x1, float y1);
  // Whether test(index) holds for a box whose cells meet those of the area (each at least once).
  template <class Test>
  bool any(float x0, float y0, float x1, float y1, Test&& test) const {
    for (int index : apart_)
      if (test(index)) return true;
    CellRange r;
    if (!cells_of(x0, y0, x1, y1, r)) {
      for (int index = 0; index < count_; ++index)
        if (test(index)) return true;
      return false;
    }
    for (int cy = r.y0; cy <= r.y1; ++cy)
      for (int cx = r.x0; cx <= r.x1; ++cx) {
        const auto it = cells_.find(key(cx, cy));
        if (it == cells_.end()) continue;
        for (int index : it->second)
          if (test(index)) return true;
      }
    return false;
  }

 private:
  struct CellRange {
    int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  };
  static bool cells_of(float x0, float y0, float x1, float y1, CellRange& r);
  static std::int64_t key(int cx, int cy) {
    return static_cast<std::int64_t>(cx) * (std::int64_t{1} << 32) + static_cast<std::int64_t>(cy);
  }
  std::unordered_map<std::int64_t, std::vector<int>> cells_;
  std::vector<int> apart_;
  int count_ = 0;
};

class LabelPlacer {
 public:
  // Screen areas no label may cover: an agent's disc (by its bounding square), a box (a banner),
  // a segment (an arrow). Registered before the labels are placed.
  void avoid_disc(float cx, float cy, float radius_px);
  void avoid_box(float x0, float y0, float x1, float y1);
  void avoid_segment(const AvoidSegment& s);
  // Boxes are kept inside this rectangle where they fit (shifted in x; rows outside it are
  // taken only when no row inside is free).
  void keep_within(float x0, float y0, float x1, float y1);

  // Where a box of this size, wanted with its top-left corner at (x, y), is drawn; it is then
  // taken. It keeps its x and moves by whole rows (its height and a pixel): to the nearest free
  // row within `near_moves` rows, below before above, else to the first free row below those.
  // It never overlaps a box placed before it; it covers nothing avoided unless every row does.
  LabelBox place(float x, float y, float width, float height, LabelKind kind = LabelKind::agent, int near_moves = 8);
  // As place(), for a label that is worth showing only beside what it names (a crowd's names
  // with "name every agent"): kept and taken if a free row within `near_moves` rows of the one
  // wanted, inside the bounds, covers nothing; else nothing is placed and it returns false.
  bool place_near(float x, float y, float width, float height, LabelKind kind, int near_moves, LabelBox& placed);
  const std::vector<LabelBox>& placed() const { return placed_; }

 private:
  LabelBox clamped(float x, float y, float width, float height, LabelKind kind) const;
  bool find_near(const LabelBox& wanted, int near_moves, LabelBox& box) const;
  void take(const LabelBox& box);
  bool free(const LabelBox& box) const;
  bool inside(const LabelBox& box) const;
  bool free_of_placed(const LabelBox& box) const;
  std::vector<LabelBox> placed_;
  std::vector<LabelBox> avoided_;
  std::vector<AvoidSegment> segments_;
  ScreenBuckets placed_cells_, avoided_cells_, segment_cells_;
  bool bounded_ = false;
  LabelBox bounds_;
};

}  // namespace sfgm::studio
