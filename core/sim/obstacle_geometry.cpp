#include "core/sim/obstacle_geometry.hpp"

#include <algorithm>
#include <limits>

namespace sfgm {
namespace {

template <class... Ts>
struct Overloaded : Ts... {
  using Ts::operator()...;
};
template <class... Ts>
Overloaded(Ts...) -> Overloaded<Ts...>;

double distance_to_polyline(const std::vector<Vec2>& points, bool closed, const Vec2& p, Vec2* closest) {
  double best = std::numeric_limits<double>::infinity();
  const std::size_t n = points.size();
  if (n == 1) {
    if (closest) *closest = points[0];
    return (p - points[0]).norm();
  }
  const std::size_t edges = closed ? n : n - 1;
  for (std::size_t i = 0; i < edges; ++i) {
    Vec2 c;
    const double d = distance_to_segment(points[i], points[(i + 1) % n], p, &c);
    if (d < best) {
      best = d;
      if (closest) *closest = c;
    }
  }
  return best;
}

}  // namespace

double distance_to_segment(const Vec2& a, const Vec2& b, const Vec2& p, Vec2* closest) {
  const Vec2 ab = b - a;
  const double length2 = ab.squaredNorm();
  const double t = length2 > 0.0 ? std::clamp((p - a).dot(ab) / length2, 0.0, 1.0) : 0.0;
  const Vec2 c = a + t * ab;
  if (closest) *closest = c;
  return (p - c).norm();
}

bool point_in_polygon(const std::vector<Vec2>& v, const Vec2& p) {
  bool inside = false;
  for (std::size_t i = 0, j = v.size() - 1; i < v.size(); j = i++) {
    const bool crosses = (v[i].y() > p.y()) != (v[j].y() > p.y());
    if (crosses) {
      const double x = v[j].x() + (p.y() - v[j].y()) * (v[i].x() - v[j].x()) / (v[i].y() - v[j].y());
      if (p.x() < x) inside = !inside;
    }
  }
  return inside;
}

std::vector<Vec2> box_corners(const BoxObstacle& box) {
  const Vec2 h = box.half_extents_m;
  std::vector<Vec2> corners = {{-h.x(), -h.y()}, {h.x(), -h.y()}, {h.x(), h.y()}, {-h.x(), h.y()}};
  for (Vec2& c : corners) c = box.center + rotate(c, box.angle_rad);
  return corners;
}

std::vector<Vec2> obstacle_outline(const Obstacle& obstacle, int circle_segments) {
  return std::visit(
      Overloaded{[](const WallObstacle& w) { return w.points; }, [](const BoxObstacle& b) { return box_corners(b); },
                 [](const PolygonObstacle& p) { return p.vertices; },
                 [circle_segments](const CircleObstacle& c) {
                   std::vector<Vec2> out;
                   for (int i = 0; i < circle_segments; ++i)
                     out.push_back(c.center + c.radius_m * unit_from_angle(2.0 * kPi * i / circle_segments));
                   return out;
                 }},
      obstacle);
}

bool obstacle_is_closed(const Obstacle& obstacle) {
  if (const auto* wall = std::get_if<WallObstacle>(&obstacle)) return wall->closed;
  return true;
}

bool obstacle_is_solid(const Obstacle& obstacle) { return !std::holds_alternative<WallObstacle>(obstacle); }

bool point_inside_obstacle(const Obstacle& obstacle, const Vec2& p) {
  if (const auto* c = std::get_if<CircleObstacle>(&obstacle)) return (p - c->center).norm() < c->radius_m;
  if (!obstacle_is_solid(obstacle)) return false;
  const std::vector<Vec2> outline = obstacle_outline(obstacle);
  return outline.size() >= 3 && point_in_polygon(outline, p);
}

double distance_to_obstacle(const Obstacle& obstacle, const Vec2& p, Vec2* closest) {
  if (const auto* c = std::get_if<CircleObstacle>(&obstacle)) {
    const Vec2 offset = p - c->center;
    const double r = offset.norm();
    if (closest)
      *closest = r > 0.0 ? Vec2(c->center + offset * (c->radius_m / r)) : Vec2(c->center + Vec2(c->radius_m, 0));
    return std::max(0.0, r - c->radius_m);
  }
  const std::vector<Vec2> outline = obstacle_outline(obstacle);
  if (outline.empty()) return std::numeric_limits<double>::infinity();
  const double d = distance_to_polyline(outline, obstacle_is_closed(obstacle), p, closest);
  return point_inside_obstacle(obstacle, p) ? 0.0 : d;
}

namespace {

double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

}  // namespace

double segment_crossing(const Vec2& p, const Vec2& p2, const Vec2& q, const Vec2& q2) {
  const Vec2 r = p2 - p, s = q2 - q;
  const double denom = cross(r, s);
  if (std::abs(denom) < 1e-12) return kNoCrossing;  // parallel: a grazing sight line is clear
  const double t = cross(q - p, s) / denom, u = cross(q - p, r) / denom;
  return (t >= 0.0 && t <= 1.0 && u >= 0.0 && u <= 1.0) ? t : kNoCrossing;
}

bool line_of_sight(const std::vector<Obstacle>& obstacles, const Vec2& a, const Vec2& b) {
  for (const Obstacle& o : obstacles) {
    if (obstacle_is_solid(o) && (point_inside_obstacle(o, a) || point_inside_obstacle(o, b))) return false;
    const std::vector<Vec2> outline = obstacle_outline(o);
    const std::size_t n = outline.size();
    const std::size_t edges = obstacle_is_closed(o) ? n : n - 1;
    for (std::size_t k = 0; n >= 2 && k < edges; ++k)
      if (segment_crossing(a, b, outline[k], outline[(k + 1) % n]) <= 1.0) return false;
  }
  return true;
}

}  // namespace sfgm
