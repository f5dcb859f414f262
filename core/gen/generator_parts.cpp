// Walls, bounds and placement of starts and people for the generated families.
#include "core/gen/generator_parts.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/sim/obstacle_geometry.hpp"

namespace sfgm::generation {

// A corridor of width w along the line, closed at both ends: one closed wall outline.
WallObstacle corridor_walls(const CentreLine& line, double width_m) {
  WallObstacle wall;
  wall.closed = true;
  const double h = width_m / 2.0;
  for (std::size_t i = 0; i < line.points.size(); ++i) wall.points.push_back(cm(line.offset_vertex(i, h)));
  for (std::size_t i = line.points.size(); i-- > 0;) wall.points.push_back(cm(line.offset_vertex(i, -h)));
  return wall;
}

WallObstacle rectangle_walls(const Vec2& min, const Vec2& max) {
  return WallObstacle{{cm(min), cm(Vec2(max.x(), min.y())), cm(max), cm(Vec2(min.x(), max.y()))}, true};
}

void fit_bounds(Scenario& s, double margin_m) {
  Vec2 lo(1e9, 1e9), hi(-1e9, -1e9);
  auto grow = [&](const Vec2& p) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  };
  for (const Obstacle& o : s.obstacles)
    for (const Vec2& p : obstacle_outline(o)) grow(p);
  grow(s.robot_start.position);
  grow(s.goal.position);
  s.bounds.min = cm(Vec2(lo.x() - margin_m, lo.y() - margin_m));
  s.bounds.max = cm(Vec2(hi.x() + margin_m, hi.y() + margin_m));
}

double clearance(const Scenario& s, const Vec2& p) {
  double d = std::min(
      {p.x() - s.bounds.min.x(), p.y() - s.bounds.min.y(), s.bounds.max.x() - p.x(), s.bounds.max.y() - p.y()});
  for (const Obstacle& o : s.obstacles) {
    if (point_inside_obstacle(o, p)) return 0.0;
    d = std::min(d, distance_to_obstacle(o, p));
  }
  return d;
}

bool spaced(const Scenario& s, const Vec2& p) {
  if ((p - s.robot_start.position).norm() < kStartSpacing_m || (p - s.partner.start).norm() < kStartSpacing_m)
    return false;
  for (const PersonSpec& q : s.people)
    if ((p - q.start).norm() < kStartSpacing_m) return false;
  return true;
}

bool free_for_person(const Scenario& s, const Vec2& p) {
  return clearance(s, p) >= kPersonRadius_m + kPersonClearance_m && spaced(s, p);
}

PersonSpec person(const Scenario& s, PersonKind kind, const Vec2& start, double speed_mps) {
  PersonSpec p;
  p.name = "p" + std::to_string(s.people.size() + 1);
  p.kind = kind;
  p.start = cm(start);
  p.speed_mps = cm(speed_mps);
  p.radius_m = kPersonRadius_m;
  return p;
}

// A walker that goes along `there` and comes back the same way, for ever.
void add_back_and_forth(Scenario& s, PersonSpec p, std::vector<Vec2> there) {
  std::vector<Vec2> back(there.rbegin() + 1, there.rend());
  back.push_back(p.start);
  for (Vec2& v : there) v = cm(v);
  for (Vec2& v : back) v = cm(v);
  p.waypoints = there;
  p.waypoints.insert(p.waypoints.end(), back.begin(), back.end());
  p.loop = true;
  s.people.push_back(p);
}

// Free persons at random free points of the box [lo, hi].
void add_free_people(Scenario& s, Draw& d, int count, const Vec2& lo, const Vec2& hi) {
  for (int k = 0, tries = 0; k < count && tries < 200; ++tries) {
    const Vec2 p = d.point(lo.x(), hi.x(), lo.y(), hi.y());
    if (!free_for_person(s, p)) continue;
    s.people.push_back(person(s, PersonKind::free, p, d.uniform(0.7, 1.3)));
    ++k;
  }
}

void common_fields(Scenario& s, Draw& d) {
  s.goal.radius_m = 0.5;
  s.partner.radius_m = 0.25;
  s.partner.max_speed_mps = 0.75;
  s.lrf.preset = LrfPreset::urg_04lx;
  s.lrf.noise_stddev_m = 0.01;
  s.seed = static_cast<std::uint64_t>(d.integer(1, 1000000));
}

// Robot, partner behind it and the goal on a centre line.
void place_on_line(Scenario& s, Draw& d, const CentreLine& line, double width_m) {
  const double lateral = 0.15 * width_m;
  const double gap = d.uniform(1.2, 2.2);
  const double partner_s = d.uniform(0.5, 0.8);
  const double robot_s = partner_s + gap;
  s.partner.start = cm(line.at(partner_s, d.uniform(-lateral, lateral)));
  s.robot_start.position = cm(line.at(robot_s, d.uniform(-lateral, lateral)));
  s.robot_start.heading_rad = line.heading_at(robot_s);
  const double goal_lateral = d.uniform(-lateral, lateral);
  const double goal_s = line.length_m() - d.uniform(0.7, 1.2);
  s.goal.position = cm(line.at(goal_s, goal_lateral));
}

CentreLine draw_turning_line(Draw& d, int legs, double min_leg_m, double max_leg_m) {
  CentreLine line;
  line.points.push_back({0.0, 0.0});
  double heading = 0.0;
  for (int i = 0; i < legs; ++i) {
    if (i > 0) heading += d.chance(0.5) ? kPi / 2.0 : -kPi / 2.0;
    const double len = cm(d.uniform(min_leg_m, max_leg_m));
    line.points.push_back(
        cm(line.points.back() + len * Vec2(std::round(std::cos(heading)), std::round(std::sin(heading)))));
  }
  return line;
}

// Oncoming walkers on the line: start ahead of the robot, walk to the start end and back.
void add_oncoming(Scenario& s, Draw& d, const CentreLine& line, double width_m, int count, double from_s) {
  const double to_s = line.length_m() - 0.6;
  for (int k = 0, tries = 0; k < count && tries < 200; ++tries) {
    const double start_s = d.uniform(std::min(from_s, to_s), to_s);
    // Walkers keep to their right, most of them.
    const double side = d.chance(0.75) ? -1.0 : 1.0;
    const double lateral = side * d.uniform(0.1, std::max(0.1, width_m / 2.0 - 0.6));
    const Vec2 p = line.at(start_s, -lateral);  // left of the line's direction = right of theirs
    if (!free_for_person(s, p)) continue;
    const PersonSpec walker = person(s, PersonKind::route, p, d.uniform(0.7, 1.3));
    add_back_and_forth(s, walker, line.route(start_s, 0.6, lateral));
    ++k;
  }
}

}  // namespace sfgm::generation
