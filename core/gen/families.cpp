// The scenario families (docs/SCENARIO.md, "Generated families"): sizes, widths, people and
// routes drawn at random within each family's ranges.
#include "core/gen/families.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace sfgm::generation {
namespace {

Scenario corridor(Draw& d, const TierSpec& tier) {
  Scenario s;
  const double width = cm(d.uniform(tier.corridor_width_m.lo, tier.corridor_width_m.hi));
  const CentreLine line = draw_turning_line(d, d.integer(2, 3), 3.5, 9.0);
  s.obstacles.push_back(corridor_walls(line, width));
  common_fields(s, d);
  place_on_line(s, d, line, width);
  fit_bounds(s, 0.5);
  add_oncoming(s, d, line, width, d.integer(1, 4), line.length_m() * 0.4);
  s.description = "Generated corridor: " + std::to_string(line.points.size() - 2) + " right-angle turn(s), " +
                  std::to_string(width).substr(0, 4) + " m wide, people coming the other way.";
  return s;
}

Scenario counterflow(Draw& d, const TierSpec& tier) {
  Scenario s;
  const double width = cm(d.uniform(tier.counterflow_width_m.lo, tier.counterflow_width_m.hi));
  CentreLine line;
  line.points = {{0.0, 0.0}, {cm(d.uniform(9.5, 26.0)), 0.0}};
  s.obstacles.push_back(corridor_walls(line, width));
  common_fields(s, d);
  place_on_line(s, d, line, width);
  fit_bounds(s, 0.5);
  add_oncoming(s, d, line, width, d.integer(10, 14), (s.robot_start.position.x() + 2.5));
  s.description = "Generated counter-flow: a straight corridor " + std::to_string(width).substr(0, 4) +
                  " m wide with a dozen people walking against the robot.";
  return s;
}

Scenario doorway(Draw& d, const TierSpec& tier) {
  Scenario s;
  const double wa = cm(d.uniform(4.0, 9.0)), wb = cm(d.uniform(4.0, 9.0)), h = cm(d.uniform(4.5, 9.0));
  const double t = 0.15;  // the dividing wall's thickness
  const double door = cm(d.uniform(tier.door_width_m.lo, tier.door_width_m.hi));
  const double door_y = cm(d.uniform(0.6 + door / 2.0, h - 0.6 - door / 2.0));
  const double x_wall = wa + t / 2.0;
  s.obstacles.push_back(rectangle_walls({0.0, 0.0}, {wa + t + wb, h}));
  const double low = door_y - door / 2.0, high = door_y + door / 2.0;
  s.obstacles.push_back(BoxObstacle{cm(Vec2(x_wall, low / 2.0)), cm(Vec2(t / 2.0, low / 2.0)), 0.0});
  s.obstacles.push_back(BoxObstacle{cm(Vec2(x_wall, (high + h) / 2.0)), cm(Vec2(t / 2.0, (h - high) / 2.0)), 0.0});
  common_fields(s, d);
  s.bounds = {{0.0, 0.0}, {wa + t + wb, h}};
  // Robot in room A, partner behind it (away from the door), goal in room B.
  const Vec2 door_a(wa - 0.3, door_y);
  for (int tries = 0; tries < 100; ++tries) {
    const Vec2 r = d.point(0.8, wa - 0.8, 0.8, h - 0.8);
    const Vec2 back = (r - door_a).norm() > 1e-6 ? Vec2((r - door_a).normalized()) : Vec2(-1.0, 0.0);
    const Vec2 p = r + d.uniform(1.2, 2.0) * back;
    if (clearance(s, r) < 0.6 || clearance(s, p) < 0.6) continue;
    s.robot_start.position = cm(r);
    s.robot_start.heading_rad = std::round(angle_of(-back) * 180.0 / kPi) * kPi / 180.0;
    s.partner.start = cm(p);
    break;
  }
  const double goal_y = d.uniform(0.8, h - 0.8);
  s.goal.position = cm(Vec2(wa + t + d.uniform(0.8, wb - 0.8), goal_y));
  // Furniture in each room, off the door.
  for (int k = d.integer(0, 3); k > 0; --k) {
    const bool in_a = d.chance(0.5);
    const double y = d.uniform(0.8, h - 0.8);
    const Vec2 c(in_a ? d.uniform(0.8, wa - 1.2) : wa + t + d.uniform(1.2, wb - 0.8), y);
    const Vec2 half = cm(d.point(0.2, 0.6, 0.2, 0.6));
    if ((c - s.robot_start.position).norm() < 1.5 || (c - s.partner.start).norm() < 1.5 ||
        (c - s.goal.position).norm() < 1.5 || std::abs(c.x() - x_wall) < 1.6)
      continue;
    s.obstacles.push_back(BoxObstacle{cm(c), half, 0.0});
  }
  // People coming through the door from room B, and someone standing or walking about.
  for (int k = d.integer(1, 2), tries = 0; k > 0 && tries < 100; ++tries) {
    const double y = d.uniform(0.8, h - 0.8);
    const Vec2 p(wa + t + d.uniform(0.8, wb - 0.8), y);
    if (!free_for_person(s, p)) continue;
    const Vec2 target = d.point(0.8, wa - 0.8, 0.8, h - 0.8);
    if (clearance(s, target) < 0.6) continue;
    add_back_and_forth(s, person(s, PersonKind::route, p, d.uniform(0.7, 1.2)),
                       {Vec2(wa + t + 0.8, door_y), Vec2(wa - 0.8, door_y), target});
    --k;
  }
  if (d.chance(0.5)) {
    for (int tries = 0; tries < 100; ++tries) {
      const double y = d.uniform(0.8, h - 0.8);
      const Vec2 p(wa + t + d.uniform(0.8, wb - 0.8), y);
      if (!free_for_person(s, p) || (p - s.goal.position).norm() < 1.2) continue;
      s.people.push_back(person(s, PersonKind::static_person, p, 1.0));
      break;
    }
  }
  s.description = "Generated doorway: two rooms joined by a " + std::to_string(door).substr(0, 4) +
                  " m door; the goal is in the other room and people come through the door.";
  return s;
}

Scenario plaza(Draw& d) {
  Scenario s;
  const double w = cm(d.uniform(12.0, 24.0)), h = cm(d.uniform(10.0, 18.0));
  s.bounds = {{0.0, 0.0}, {w, h}};
  common_fields(s, d);
  s.robot_start.position = cm(d.point(2.5, 4.0, 1.5, h - 1.5));
  s.robot_start.heading_rad = 0.0;
  s.partner.start = cm(s.robot_start.position - Vec2(d.uniform(1.2, 2.0), 0.0));
  s.goal.position = cm(d.point(w / 2.0, w - 1.5, 1.5, h - 1.5));
  for (int k = d.integer(2, 6); k > 0; --k) {
    const Vec2 c = d.point(4.5, w - 1.0, 1.0, h - 1.0);
    if ((c - s.goal.position).norm() < 1.5 || (c - s.robot_start.position).norm() < 2.0) continue;
    if (d.chance(0.6))
      s.obstacles.push_back(CircleObstacle{cm(c), cm(d.uniform(0.2, 0.5))});
    else
      s.obstacles.push_back(BoxObstacle{cm(c), cm(d.point(0.3, 0.9, 0.2, 0.4)), 0.0});
  }
  const int crowd = d.integer(8, 20);
  const int walkers = crowd / 3;
  for (int k = 0, tries = 0; k < walkers && tries < 200; ++tries) {
    const Vec2 a = d.point(1.0, w - 1.0, 1.0, h - 1.0);
    const Vec2 b = d.point(1.0, w - 1.0, 1.0, h - 1.0);
    if (!free_for_person(s, a) || clearance(s, b) < 0.7 || (a - b).norm() < 5.0) continue;
    add_back_and_forth(s, person(s, PersonKind::route, a, d.uniform(0.7, 1.3)), {b});
    ++k;
  }
  add_free_people(s, d, crowd - walkers, {1.0, 1.0}, {w - 1.0, h - 1.0});
  s.description = "Generated plaza: open ground " + std::to_string(static_cast<int>(w)) + " x " +
                  std::to_string(static_cast<int>(h)) + " m with " + std::to_string(s.people.size()) +
                  " people walking about and a few trees, benches and kiosks.";
  return s;
}

// Paper Fig. 6(a): a walled room with furniture near the line to the goal and two free persons.
Scenario indoor(Draw& d) {
  Scenario s;
  const double w = cm(d.uniform(8.0, 14.0)), h = cm(d.uniform(7.0, 11.0));
  s.obstacles.push_back(rectangle_walls({0.0, 0.0}, {w, h}));
  s.bounds = {{0.0, 0.0}, {w, h}};
  common_fields(s, d);
  s.robot_start.position = cm(d.point(2.2, 3.0, 1.5, h - 1.5));
  s.robot_start.heading_rad = 0.0;
  s.partner.start = cm(s.robot_start.position - Vec2(d.uniform(1.2, 1.8), 0.0));
  s.goal.position = cm(d.point(w - 3.0, w - 1.0, 1.2, h - 1.2));
  const Vec2 a = s.robot_start.position, b = s.goal.position;
  for (int k = d.integer(3, 6); k > 0; --k) {
    const double t = d.uniform(0.25, 0.8);
    const Vec2 c = a + t * (b - a) + d.uniform(-1.2, 1.2) * left_normal((b - a).normalized());
    if ((c - b).norm() < 1.4 || (c - a).norm() < 1.4 || clearance(s, c) < 1.0) continue;
    const int shape = d.integer(0, 2);
    if (shape == 0)
      s.obstacles.push_back(BoxObstacle{cm(c), cm(d.point(0.2, 0.6, 0.2, 0.6)), 0.0});
    else if (shape == 1)
      s.obstacles.push_back(CircleObstacle{cm(c), cm(d.uniform(0.15, 0.35))});
    else
      s.obstacles.push_back(PolygonObstacle{
          {cm(c + Vec2(-0.5, -0.3)), cm(c + Vec2(0.5, -0.35)), cm(c + Vec2(0.4, 0.3)), cm(c + Vec2(-0.45, 0.35))}});
  }
  add_free_people(s, d, 2, {1.0, 1.0}, {w - 1.0, h - 1.0});
  s.description =
      "Generated indoor (after Fig. 6a): a walled room with furniture near the line to the goal "
      "and two free-moving persons.";
  return s;
}

// Paper Fig. 6(b): open ground, a few obstacles and free persons around the line.
Scenario outdoor(Draw& d) {
  Scenario s;
  const double w = cm(d.uniform(10.0, 18.0)), h = cm(d.uniform(9.0, 14.0));
  s.bounds = {{0.0, 0.0}, {w, h}};
  common_fields(s, d);
  s.robot_start.position = cm(d.point(2.5, 3.5, 2.0, h - 2.0));
  s.robot_start.heading_rad = 0.0;
  s.partner.start = cm(s.robot_start.position - Vec2(d.uniform(1.2, 1.8), 0.0));
  s.goal.position = cm(d.point(w - 4.0, w - 1.2, 2.0, h - 2.0));
  for (int k = d.integer(3, 5); k > 0; --k) {
    const Vec2 c = d.point(4.5, w - 1.0, 1.0, h - 1.0);
    if ((c - s.goal.position).norm() < 1.5) continue;
    if (d.chance(0.5))
      s.obstacles.push_back(CircleObstacle{cm(c), cm(d.uniform(0.25, 0.5))});
    else
      s.obstacles.push_back(BoxObstacle{cm(c), cm(d.point(0.4, 1.0, 0.2, 0.5)), 0.0});
  }
  const Vec2 a = s.robot_start.position, b = s.goal.position;
  const Vec2 lo = a.cwiseMin(b) - Vec2(0.0, 3.0), hi = a.cwiseMax(b) + Vec2(0.0, 3.0);
  add_free_people(s, d, d.integer(6, 12), lo.cwiseMax(Vec2(1.0, 1.0)), hi.cwiseMin(Vec2(w - 1.0, h - 1.0)));
  s.description =
      "Generated outdoor (after Fig. 6b): open ground with free-moving persons spread around the "
      "line to the goal, trees and benches.";
  return s;
}

// Paper Fig. 6(c): an L-shaped corridor, a cabinet in the second leg, one free person in the
// first leg and one walker back and forth along the second.
Scenario narrow(Draw& d, const TierSpec& tier) {
  Scenario s;
  const double width = cm(d.uniform(tier.narrow_width_m.lo, tier.narrow_width_m.hi));
  const CentreLine line = draw_turning_line(d, 2, 5.0, 10.0);
  s.obstacles.push_back(corridor_walls(line, width));
  common_fields(s, d);
  place_on_line(s, d, line, width);
  fit_bounds(s, 0.5);
  // The cabinet against one wall of the second leg, leaving at least the tier's passage.
  const double leg2 = line.leg_start(1);
  const double cabinet_s = leg2 + d.uniform(1.8, std::max(1.9, line.length_m() - leg2 - 2.5));
  const double depth = std::min(0.3, width - tier.min_passage_m);
  const double side = d.chance(0.5) ? 1.0 : -1.0;
  const Vec2 dir = line.direction(1);
  const Vec2 c = line.at(cabinet_s, side * (width / 2.0 - depth / 2.0));
  const double half_along = 0.6;
  const Vec2 half = std::abs(dir.x()) > 0.5 ? Vec2(half_along, depth / 2.0) : Vec2(depth / 2.0, half_along);
  if ((c - s.goal.position).norm() > 1.5) s.obstacles.push_back(BoxObstacle{cm(c), cm(half), 0.0});
  // The free person in the first leg, the walker in the second.
  for (int tries = 0; tries < 100; ++tries) {
    const double lateral = d.uniform(-0.3, 0.3) * width;
    const Vec2 p = line.at(d.uniform(2.5, line.leg_start(1)), lateral);
    if (!free_for_person(s, p)) continue;
    s.people.push_back(person(s, PersonKind::free, p, d.uniform(0.8, 1.2)));
    break;
  }
  add_oncoming(s, d, line, width, 1, leg2 + 1.0);
  fit_bounds(s, 0.5);
  s.description = "Generated narrow (after Fig. 6c): an L-shaped corridor " + std::to_string(width).substr(0, 4) +
                  " m wide with a cabinet, a free person and a walker coming the other way.";
  return s;
}

}  // namespace

Scenario draw_family(ScenarioFamily family, Draw& d, const TierSpec& tier) {
  switch (family) {
    case ScenarioFamily::corridor:
      return corridor(d, tier);
    case ScenarioFamily::doorway:
      return doorway(d, tier);
    case ScenarioFamily::plaza:
      return plaza(d);
    case ScenarioFamily::counterflow:
      return counterflow(d, tier);
    case ScenarioFamily::indoor:
      return indoor(d);
    case ScenarioFamily::outdoor:
      return outdoor(d);
    case ScenarioFamily::narrow:
      return narrow(d, tier);
    case ScenarioFamily::recorded:
      break;  // drawn from a track file (recorded_episodes.cpp); generate_scenario refuses it
  }
  return corridor(d, tier);
}

}  // namespace sfgm::generation
