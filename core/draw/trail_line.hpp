#pragma once
// A trail as few segments as keep it within a tolerance (half a pixel) of every point it
// passes. Points are fed in order; first they are thinned to at least `min_step_m` apart (a
// few pixels, so the count stays flat however long the episode), then consecutive ones are
// merged into one segment while every point since its start stays within `tolerance_m` of it
// (a cone of directions from the start, narrowed by each point: O(1) a point). A walker going
// straight is one segment, not one per few pixels; at the overview of a crowd of 400, whose
// trails were most of the scene's triangles, that is the difference.
#include "core/base/vec2.hpp"

namespace sfgm {

struct TrailSegment {
  Vec2 from{0, 0}, to{0, 0};
};

class TrailLine {
 public:
  TrailLine(double min_step_m, double tolerance_m) : min_step_m_(min_step_m), tolerance_m_(tolerance_m) {}
  // The next point; `last` keeps it whatever the thinning (the trail ends at the agent). True
  // when it closed a segment, written to `done`.
  bool add(const Vec2& p, bool last, TrailSegment& done);
  // The segment still open (from the last vertex to the last point kept), if any.
  bool finish(TrailSegment& done) const;

 private:
  void open(const Vec2& d);
  bool fits(const Vec2& d, double norm) const;
  void narrow(const Vec2& d, double norm);

  double min_step_m_, tolerance_m_;
  bool started_ = false, open_ = false;
  Vec2 kept_{0, 0};           // the last point kept by the thinning
  Vec2 anchor_{0, 0};         // where the open segment starts (a vertex drawn)
  Vec2 end_{0, 0};            // where it ends so far
  Vec2 lo_{0, 0}, hi_{0, 0};  // the cone of directions from the anchor that fit every point since
  double reach_m_ = 0.0;      // the farthest of them from the anchor
};

}  // namespace sfgm
