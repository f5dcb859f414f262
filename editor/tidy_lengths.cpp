#include "editor/tidy_lengths.hpp"

#include <cmath>
#include <type_traits>
#include <variant>

namespace sfgm::editor {
namespace {

// Lengths to the nanometre, so sums of snapped values save as 7.45, not 7.449999999999999.
// + 0.0: a value that rounds to zero from below is 0, not -0 (shown and saved as "-0.0").
double tidy(double v) { return std::round(v * 1e9) / 1e9 + 0.0; }
void tidy(Vec2& p) { p = Vec2(tidy(p.x()), tidy(p.y())); }
}  // namespace

void tidy_lengths(Scenario& s) {
  tidy(s.bounds.min);
  tidy(s.bounds.max);
  for (Obstacle& o : s.obstacles)
    std::visit(
        [](auto& x) {
          using T = std::decay_t<decltype(x)>;
          if constexpr (std::is_same_v<T, WallObstacle>) {
            for (Vec2& p : x.points) tidy(p);
          } else if constexpr (std::is_same_v<T, PolygonObstacle>) {
            for (Vec2& p : x.vertices) tidy(p);
          } else if constexpr (std::is_same_v<T, BoxObstacle>) {
            tidy(x.center);
            tidy(x.half_extents_m);
          } else {
            tidy(x.center);
            x.radius_m = tidy(x.radius_m);
          }
        },
        o);
  tidy(s.robot_start.position);
  s.robot_start.heading_rad += 0.0;
  tidy(s.goal.position);
  tidy(s.partner.start);
  for (PersonSpec& p : s.people) {
    tidy(p.start);
    for (Vec2& w : p.waypoints) tidy(w);
  }
}

}  // namespace sfgm::editor
