// Segment geometry for the scenario checks (segment_geometry.hpp).
#include "core/io/segment_geometry.hpp"

#include <algorithm>
#include <cmath>

#include "core/sim/obstacle_geometry.hpp"

namespace sfgm::scenario_detail {

double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

bool segments_intersect(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  const double d1 = cross(b - a, c - a), d2 = cross(b - a, d - a);
  const double d3 = cross(d - c, a - c), d4 = cross(d - c, b - c);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0))) return true;
  const auto on_segment = [](const Vec2& p, const Vec2& q, const Vec2& r) {  // r on pq, given collinear
    return std::min(p.x(), q.x()) <= r.x() && r.x() <= std::max(p.x(), q.x()) && std::min(p.y(), q.y()) <= r.y() &&
           r.y() <= std::max(p.y(), q.y());
  };
  return (d1 == 0 && on_segment(a, b, c)) || (d2 == 0 && on_segment(a, b, d)) || (d3 == 0 && on_segment(c, d, a)) ||
         (d4 == 0 && on_segment(c, d, b));
}

double segment_segment_distance(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  if (segments_intersect(a, b, c, d)) return 0.0;
  return std::min({distance_to_segment(c, d, a), distance_to_segment(c, d, b), distance_to_segment(a, b, c),
                   distance_to_segment(a, b, d)});
}

// Distance from the segment ab to the obstacle's surface (0 if it touches or enters it).
double segment_obstacle_distance(const Obstacle& o, const Vec2& a, const Vec2& b) {
  if (const auto* circle = std::get_if<CircleObstacle>(&o))
    return std::max(0.0, distance_to_segment(a, b, circle->center) - circle->radius_m);
  if (point_inside_obstacle(o, a) || point_inside_obstacle(o, b)) return 0.0;
  const std::vector<Vec2> outline = obstacle_outline(o);
  const std::size_t n = outline.size();
  if (n == 0) return INFINITY;
  if (n == 1) return distance_to_segment(a, b, outline[0]);
  double best = INFINITY;
  const std::size_t edges = obstacle_is_closed(o) ? n : n - 1;
  for (std::size_t i = 0; i < edges; ++i)
    best = std::min(best, segment_segment_distance(a, b, outline[i], outline[(i + 1) % n]));
  return best;
}

double signed_area(const std::vector<Vec2>& v) {
  double twice = 0.0;
  for (std::size_t i = 0; i < v.size(); ++i) twice += cross(v[i], v[(i + 1) % v.size()]);
  return 0.5 * twice;
}

}  // namespace sfgm::scenario_detail
