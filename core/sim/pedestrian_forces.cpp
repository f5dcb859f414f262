// The wall term of the crowd and the partner (Helbing, Farkas & Vicsek 2000): the static
// obstacles as segments and circles, prepared once, and the repulsion from them. The
// pairwise terms between agents are in social_terms.hpp.
#include <algorithm>
#include <cmath>
#include <variant>

#include "core/sim/obstacle_geometry.hpp"
#include "core/sim/pedestrians.hpp"

namespace sfgm {
namespace {

Vec2 repulsion_from_point(const Vec2& position, const Vec2& surface_point, double distance_m, double radius_m,
                          const PedestrianModel& m) {
  if (distance_m < 1e-9 || distance_m > m.wall_cutoff_m) return {0.0, 0.0};
  const Vec2 n = (position - surface_point) / distance_m;  // n_iW: wall -> person
  return m.wall_strength_mps2 * std::exp((radius_m - distance_m) / m.wall_range_m) * n;
}

}  // namespace

WallGeometry wall_geometry(const Scenario& scenario) {
  WallGeometry g;
  for (std::size_t index = 0; index < scenario.obstacles.size(); ++index) {
    const Obstacle& obstacle = scenario.obstacles[index];
    if (const auto* circle = std::get_if<CircleObstacle>(&obstacle)) {
      g.circles.push_back(*circle);
      g.circle_obstacles.push_back(static_cast<int>(index));
      continue;
    }
    const std::vector<Vec2> outline = obstacle_outline(obstacle);
    const std::size_t n = outline.size();
    const std::size_t first = g.segments.size();
    if (n == 1) g.segments.push_back({outline[0], outline[0], false, false, {0.0, 0.0}, outline[0], outline[0]});
    const bool closed = obstacle_is_closed(obstacle) && n >= 3;
    const std::size_t edges = n < 2 ? 0 : closed ? n : n - 1;
    double twice_area = 0.0;  // > 0: counter-clockwise
    for (std::size_t i = 0; closed && i < n; ++i) {
      const Vec2& p = outline[i];
      const Vec2& q = outline[(i + 1) % n];
      twice_area += p.x() * q.y() - q.x() * p.y();
    }
    for (std::size_t i = 0; i < edges; ++i) {
      WallGeometry::Segment seg{outline[i], outline[(i + 1) % n], i > 0, closed && i + 1 == edges, {0.0, 0.0}};
      seg.low = seg.a.cwiseMin(seg.b);
      seg.high = seg.a.cwiseMax(seg.b);
      if (closed && obstacle_is_solid(obstacle)) {  // a closed wall (a room) pushes from both sides
        const Vec2 along = seg.b - seg.a;
        const Vec2 right(along.y(), -along.x());  // outward of a counter-clockwise outline
        seg.outward = unit_or_zero(twice_area > 0.0 ? right : Vec2(-right));
      }
      g.segments.push_back(seg);
    }
    if (g.segments.size() == first) continue;
    WallGeometry::Outline box{g.segments[first].low, g.segments[first].high, first, g.segments.size(),
                              static_cast<int>(index)};
    for (std::size_t k = first; k < box.end; ++k) {
      box.low = box.low.cwiseMin(g.segments[k].low);
      box.high = box.high.cwiseMax(g.segments[k].high);
    }
    g.outlines.push_back(box);
  }
  // The exact distances round by a few units in the last place of the coordinates.
  double largest_m = 0.0;
  for (const WallGeometry::Segment& seg : g.segments)
    largest_m = std::max({largest_m, seg.a.cwiseAbs().maxCoeff(), seg.b.cwiseAbs().maxCoeff()});
  for (const CircleObstacle& c : g.circles)
    largest_m = std::max(largest_m, c.center.cwiseAbs().maxCoeff() + c.radius_m);
  g.far_margin_m = 1e-6 + 1e-9 * largest_m;
  return g;
}

Vec2 wall_repulsion(const WallGeometry& walls, const Vec2& position, double radius_m, const PedestrianModel& m) {
  // Obstacles whose bounding box is beyond the cut-off (with a margin far above the rounding
  // of the exact distance) are skipped unmeasured: they add nothing below either. Adding a
  // zero would not change `total`, which starts at +0 and so is never -0.
  const double far2 = (m.wall_cutoff_m + walls.far_margin_m) * (m.wall_cutoff_m + walls.far_margin_m);
  auto beyond = [&](const Vec2& low, const Vec2& high) {
    return (low - position).cwiseMax(position - high).cwiseMax(0.0).squaredNorm() > far2;
  };
  Vec2 total(0.0, 0.0);
  for (const WallGeometry::Outline& outline : walls.outlines) {
    if (beyond(outline.low, outline.high)) continue;  // every segment of it is
    for (std::size_t k = outline.begin; k < outline.end; ++k) {
      const WallGeometry::Segment& s = walls.segments[k];
      if (beyond(s.low, s.high)) continue;
      Vec2 closest;
      const double d = distance_to_segment(s.a, s.b, position, &closest);
      if (d > m.wall_cutoff_m) continue;
      if (s.skip_a && closest == s.a) continue;  // the corner pushes once
      if (s.skip_b && closest == s.b) continue;
      if ((position - s.a).dot(s.outward) < 0.0) continue;  // behind a solid's face
      total += repulsion_from_point(position, closest, d, radius_m, m);
    }
  }
  for (const CircleObstacle& c : walls.circles) {
    const Vec2 offset = position - c.center;
    const double far_m = c.radius_m + m.wall_cutoff_m + walls.far_margin_m;
    if (offset.squaredNorm() > far_m * far_m) continue;
    const double r = offset.norm();
    if (r < 1e-9) continue;
    const double d = std::max(0.0, r - c.radius_m);
    total += repulsion_from_point(position, c.center + offset * (c.radius_m / r), d, radius_m, m);
  }
  return total;
}

Vec2 wall_repulsion(const Scenario& scenario, const Vec2& position, double radius_m, const PedestrianModel& m) {
  return wall_repulsion(wall_geometry(scenario), position, radius_m, m);
}

}  // namespace sfgm
