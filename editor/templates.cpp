#include "editor/templates.hpp"

#include <algorithm>

namespace sfgm::editor {
namespace {

WallObstacle wall(Vec2 a, Vec2 b) { return WallObstacle{{a, b}, false}; }

void add_room_walls(Scenario& s) {
  const Vec2 lo = s.bounds.min, hi = s.bounds.max;
  s.obstacles.emplace_back(wall(lo, {hi.x(), lo.y()}));
  s.obstacles.emplace_back(wall({hi.x(), lo.y()}, hi));
  s.obstacles.emplace_back(wall(hi, {lo.x(), hi.y()}));
  s.obstacles.emplace_back(wall({lo.x(), hi.y()}, lo));
}

PersonSpec person(std::string name, PersonKind kind, Vec2 start, std::vector<Vec2> waypoints, double speed_mps,
                  bool loop) {
  PersonSpec p;
  p.name = std::move(name);
  p.kind = kind;
  p.start = start;
  p.waypoints = std::move(waypoints);
  p.speed_mps = speed_mps;
  p.loop = loop;
  return p;
}

// Behind the robot, as in every shipped scenario (the partner starts 1.8 m behind it).
constexpr double kPartnerBehind_m = 1.8;
// The LRF noise of the shipped scenarios (URG-04LX, 1 cm): a new scenario senses like them.
constexpr double kLrfNoise_m = 0.01;

}  // namespace

const std::vector<Template>& all_templates() {
  static const std::vector<Template> kAll{Template::blank, Template::empty_room, Template::corridor, Template::plaza};
  return kAll;
}

const char* template_name(Template t) {
  switch (t) {
    case Template::blank:
      return "blank";
    case Template::empty_room:
      return "empty room";
    case Template::corridor:
      return "corridor";
    case Template::plaza:
      return "plaza";
  }
  return "";
}

const char* template_description(Template t) {
  switch (t) {
    case Template::blank:
      return "10 m x 8 m of open ground: the robot, its partner and the goal, nothing else.";
    case Template::empty_room:
      return "A 10 m x 8 m room with walls all round; start on the left, goal on the right.";
    case Template::corridor:
      return "A straight corridor 20 m long and 3 m wide; one person walks towards the robot and back.";
    case Template::plaza:
      return "An open 20 m x 20 m plaza with a fountain and two pillars, people standing and walking freely.";
  }
  return "";
}

Scenario make_template(Template t, const std::optional<Bounds>& sized_as) {
  // The template gives the layout only: the new scenario is "untitled" with no description
  // (the dialog's text describes the template, not the user's scenario), and its LRF noise
  // and partner placement are those of the shipped scenarios.
  Scenario s;
  s.name = "untitled";
  s.time_limit_s = 60.0;
  s.seed = 1;
  s.lrf.noise_stddev_m = kLrfNoise_m;
  s.partner.radius_m = 0.25;
  s.partner.max_speed_mps = 0.75;
  switch (t) {
    case Template::blank: {
      s.bounds = sized_as ? *sized_as : Bounds{{0.0, 0.0}, {10.0, 8.0}};
      const Vec2 size = s.bounds.max - s.bounds.min, lo = s.bounds.min;
      s.robot_start = {{lo.x() + 0.25 * size.x(), lo.y() + 0.5 * size.y()}, 0.0};
      s.goal = {{lo.x() + 0.85 * size.x(), lo.y() + 0.5 * size.y()}, 0.5};
      break;
    }
    case Template::empty_room:
      s.bounds = {{0.0, 0.0}, {10.0, 8.0}};
      add_room_walls(s);
      s.robot_start = {{2.5, 4.0}, 0.0};
      s.goal = {{8.5, 4.0}, 0.5};
      break;
    case Template::corridor:
      s.bounds = {{0.0, 0.0}, {20.0, 3.0}};
      add_room_walls(s);
      s.robot_start = {{2.3, 1.5}, 0.0};
      s.goal = {{18.5, 1.5}, 0.5};
      s.people.push_back(person("walker", PersonKind::route, {17.0, 2.2}, {{3.0, 2.2}, {17.0, 2.2}}, 1.0, true));
      s.time_limit_s = 90.0;
      break;
    case Template::plaza:
      s.bounds = {{0.0, 0.0}, {20.0, 20.0}};
      s.obstacles.emplace_back(CircleObstacle{{10.0, 10.0}, 1.5});
      s.obstacles.emplace_back(CircleObstacle{{6.0, 14.0}, 0.4});
      s.obstacles.emplace_back(CircleObstacle{{14.0, 6.0}, 0.4});
      s.robot_start = {{3.0, 3.0}, kPi / 4.0};
      s.goal = {{18.0, 18.0}, 0.5};
      s.people.push_back(person("standing", PersonKind::static_person, {12.0, 15.0}, {}, 1.0, false));
      s.people.push_back(person("stroller", PersonKind::free, {15.0, 12.0}, {}, 0.9, false));
      s.people.push_back(person("crosser", PersonKind::route, {3.0, 7.0}, {{17.0, 7.0}}, 1.1, false));
      s.time_limit_s = 90.0;
      break;
  }
  s.partner.start = s.robot_start.position - kPartnerBehind_m * unit_from_angle(s.robot_start.heading_rad);
  // A blank world under 7.2 m wide has no room 1.8 m behind the robot: the partner stands at
  // the near edge instead.
  s.partner.start.x() = std::max(s.partner.start.x(), s.bounds.min.x() + 0.4);
  return s;
}

}  // namespace sfgm::editor
