// The geometric checks of docs/SCENARIO.md, "Checks": starts, goal and routes against the
// obstacles and the bounds, and starts against each other.
#include <cmath>
#include <optional>
#include <string>
#include <utility>
#include <variant>

#include "core/io/obstacle_index.hpp"
#include "core/io/scenario_issue_log.hpp"
#include "core/io/scenario_limits.hpp"
#include "core/io/segment_geometry.hpp"
#include "core/sim/obstacle_geometry.hpp"
#include "core/sim/path_planner.hpp"
#include "core/sim/planner_grid.hpp"
#include "core/sim/robot_spec.hpp"

namespace sfgm::scenario_detail {
namespace {

// Reports if a disc of `radius` at p leaves the bounds or comes closer than `radius` to an
// obstacle. Returns true when it is clear.
bool disc_clear(const Scenario& s, IssueLog& log, ObstacleIndex& index, const Vec2& p, double radius,
                const std::string& at, const std::string& what) {
  if (log.usable("/bounds")) {
    const Bounds& b = s.bounds;
    if (p.x() - radius < b.min.x() || p.y() - radius < b.min.y() || p.x() + radius > b.max.x() ||
        p.y() + radius > b.max.y()) {
      const bool outside = p.x() < b.min.x() || p.y() < b.min.y() || p.x() > b.max.x() || p.y() > b.max.y();
      log.error(at, what + " " + point_text(p) +
                        (outside ? " is outside the bounds"
                                 : " is closer than its radius " + metres(radius) + " to the bounds") +
                        " " + point_text(b.min) + " - " + point_text(b.max));
      return false;
    }
  }
  const std::optional<std::size_t> i = index.first_near_point(p, radius);
  if (!i) return true;
  const std::string obstacle_at = index_pointer("/obstacles", *i);
  const Obstacle& o = s.obstacles[*i];
  if (point_inside_obstacle(o, p))
    log.error(at, what + " " + point_text(p) + " is inside obstacle " + obstacle_at + " (" + type_name(o) + ")");
  else
    log.error(at, what + " " + point_text(p) + " is " + metres(distance_to_obstacle(o, p)) + " from obstacle " +
                      obstacle_at + " (" + type_name(o) + "), less than its radius " + metres(radius));
  return false;
}

void discs_apart(IssueLog& log, const Vec2& a, double ra, const Vec2& b, double rb, const std::string& at,
                 const std::string& what) {
  if ((a - b).norm() < ra + rb) log.error(at, what);
}

void check_obstacles_inside_bounds(const Scenario& s, IssueLog& log) {
  if (!log.usable("/bounds")) return;
  const Bounds& b = s.bounds;
  const auto outside = [&b](const Vec2& q) {
    return q.x() < b.min.x() || q.y() < b.min.y() || q.x() > b.max.x() || q.y() > b.max.y();
  };
  for (std::size_t i = 0; i < s.obstacles.size(); ++i) {
    const std::string at = index_pointer("/obstacles", i);
    if (!log.usable(at)) continue;
    std::vector<Vec2> extremes;
    if (const auto* circle = std::get_if<CircleObstacle>(&s.obstacles[i])) {
      const double r = circle->radius_m;
      extremes = {circle->center - Vec2(r, r), circle->center + Vec2(r, r)};
    } else {
      extremes = obstacle_outline(s.obstacles[i]);
    }
    for (const Vec2& q : extremes)
      if (outside(q)) {
        log.error(at, std::string(type_name(s.obstacles[i])) + " reaches outside the bounds " + point_text(b.min) +
                          " - " + point_text(b.max) + " (at " + point_text(q) + ")");
        break;
      }
  }
}

// The global path planner rasterises every obstacle edge (core/sim/planner_grid.hpp): its work
// grows with the edges' length in grid cells, which the file caps alone do not bound well
// enough (500 zigzag polygons across a 1,000 m world). False past the cap: the checks after
// it, on the same edges, are skipped.
bool check_planner_work(const Scenario& s, IssueLog& log) {
  if (!log.usable("/bounds")) return true;
  const OccupancyGrid frame = occupancy_frame(s.bounds, PlannerConfig{}.cell_m);
  std::uint64_t work = 0;
  for (std::size_t i = 0; i < s.obstacles.size(); ++i) {
    const std::string at = index_pointer("/obstacles", i);
    if (!log.usable(at)) continue;
    work += rasterising_work(s.obstacles[i], frame);
    if (work > kMaxPlannerWork) {
      log.error(at, "the obstacles up to this one have edges too long in all for the global path planner: over " +
                        std::to_string(kMaxPlannerWork) + " steps of its " + metres(frame.cell) +
                        " grid (docs/SCENARIO.md, \"Limits\"); use fewer or shorter edges");
      return false;
    }
  }
  return true;
}

// False when the index's work passed kMaxCheckWork (then the routes are not checked further).
bool check_route(const Scenario& s, IssueLog& log, ObstacleIndex& index, std::size_t i) {
  const PersonSpec& p = s.people[i];
  const std::string at = index_pointer("/people", i);
  bool waypoints_clear = true;
  for (std::size_t k = 0; k < p.waypoints.size(); ++k)
    waypoints_clear = disc_clear(s, log, index, p.waypoints[k], p.radius_m, at + "/waypoints/" + std::to_string(k),
                                 "waypoint " + std::to_string(k)) &&
                      waypoints_clear;
  if (!waypoints_clear || !log.usable(at + "/start")) return index.work() <= kMaxCheckWork;
  // Legs: start -> w0 -> w1 ... and, looping, back from the last waypoint to w0. Their ends
  // are clear of every obstacle (checked above), so none is inside a solid shape.
  const auto leg = [&](const Vec2& a, const Vec2& b, const std::string& leg_at) {
    if (const std::optional<std::size_t> j = index.first_near_segment(a, b, p.radius_m))
      log.error(leg_at, "the route leg " + point_text(a) + " -> " + point_text(b) +
                            " passes closer than the person's radius to obstacle " + index_pointer("/obstacles", *j) +
                            " (" + type_name(s.obstacles[*j]) + ")");
  };
  Vec2 from = p.start;
  for (std::size_t k = 0; k < p.waypoints.size() && index.work() <= kMaxCheckWork; ++k) {
    leg(from, p.waypoints[k], at + "/waypoints/" + std::to_string(k));
    from = p.waypoints[k];
  }
  if (p.loop && p.waypoints.size() >= 2 && log.usable(at + "/loop"))
    leg(p.waypoints.back(), p.waypoints.front(), at + "/loop");
  return index.work() <= kMaxCheckWork;
}

// A closed wall is thin, not solid (things may stand inside it, a room's outline), but nothing
// passes through it: the robot, its goal and the partner must be on the same side of each.
void check_closed_walls(const Scenario& s, IssueLog& log) {
  if (!log.usable("/robot/start")) return;
  for (std::size_t i = 0; i < s.obstacles.size(); ++i) {
    const auto* wall = std::get_if<WallObstacle>(&s.obstacles[i]);
    const std::string at = index_pointer("/obstacles", i);
    if (!wall || !wall->closed || wall->points.size() < 3 || !log.usable(at)) continue;
    const bool robot_in = point_in_polygon(wall->points, s.robot_start.position);
    const auto apart = [&](const char* what, const Vec2& p) {
      return std::string("the ") + what + " " + point_text(p) + " is " + (robot_in ? "outside" : "inside") +
             " closed wall " + at + " and the robot starts " + (robot_in ? "inside" : "outside") +
             " it: nothing passes through a closed wall";
    };
    if (log.usable("/goal/position") && point_in_polygon(wall->points, s.goal.position) != robot_in)
      log.error("/goal/position", apart("goal", s.goal.position));
    if (log.usable("/partner/start") && point_in_polygon(wall->points, s.partner.start) != robot_in)
      log.error("/partner/start", apart("partner", s.partner.start));
  }
}

}  // namespace

void check_geometry(const Scenario& s, IssueLog& log) {
  const RobotSpec robot;
  const double robot_radius_m = 0.5 * std::hypot(robot.length_m, robot.width_m);
  check_obstacles_inside_bounds(s, log);
  if (!check_planner_work(s, log)) return;
  check_closed_walls(s, log);
  std::vector<bool> indexed(s.obstacles.size());
  for (std::size_t i = 0; i < s.obstacles.size(); ++i) indexed[i] = log.usable(index_pointer("/obstacles", i));
  ObstacleIndex index(s.obstacles, indexed, kMaxPersonRadius_m);
  const double robot_r = robot_radius_m;
  const bool robot_ok = log.usable("/robot/start");
  if (robot_ok)
    disc_clear(s, log, index, s.robot_start.position, robot_r, "/robot/start",
               "robot start (footprint radius " + metres(robot_r) + ")");

  if (log.usable("/goal/position")) {
    const Vec2& g = s.goal.position;
    const Bounds& b = s.bounds;
    if (log.usable("/bounds") && (g.x() < b.min.x() || g.y() < b.min.y() || g.x() > b.max.x() || g.y() > b.max.y())) {
      log.error("/goal/position",
                "goal " + point_text(g) + " is outside the bounds " + point_text(b.min) + " - " + point_text(b.max));
    } else {
      for (std::size_t i = 0; i < s.obstacles.size(); ++i) {
        const std::string obstacle_at = index_pointer("/obstacles", i);
        if (!log.usable(obstacle_at)) continue;
        if (point_inside_obstacle(s.obstacles[i], g)) {
          log.error("/goal/position", "goal " + point_text(g) + " is inside obstacle " + obstacle_at + " (" +
                                          type_name(s.obstacles[i]) + ")");
          break;
        }
        if (distance_to_obstacle(s.obstacles[i], g) < robot_r) {
          log.error("/goal/position", "goal " + point_text(g) + " is closer to obstacle " + obstacle_at +
                                          " than the robot's footprint radius; the robot cannot reach it");
          break;
        }
      }
    }
    if (robot_ok && log.usable("/goal/radius_m") && (s.robot_start.position - g).norm() <= s.goal.radius_m)
      log.error("/goal/position", "the robot starts inside the goal");
  }

  const bool partner_ok = log.usable("/partner/start") && log.usable("/partner/radius_m");
  if (partner_ok) {
    disc_clear(s, log, index, s.partner.start, s.partner.radius_m, "/partner/start", "partner start");
    if (robot_ok)
      discs_apart(log, s.partner.start, s.partner.radius_m, s.robot_start.position, robot_r, "/partner/start",
                  "partner start overlaps the robot");
  }

  for (std::size_t i = 0; i < s.people.size(); ++i) {
    const PersonSpec& p = s.people[i];
    const std::string at = index_pointer("/people", i);
    if (!log.usable(at + "/radius_m")) continue;
    if (log.usable(at + "/start")) {
      const std::string who = "person \"" + p.name + "\" start";
      if (disc_clear(s, log, index, p.start, p.radius_m, at + "/start", who)) {
        if (robot_ok)
          discs_apart(log, p.start, p.radius_m, s.robot_start.position, robot_r, at + "/start",
                      who + " overlaps the robot");
        if (partner_ok)
          discs_apart(log, p.start, p.radius_m, s.partner.start, s.partner.radius_m, at + "/start",
                      who + " overlaps the partner");
        for (std::size_t j = 0; j < i; ++j) {
          const std::string other = index_pointer("/people", j);
          if (log.usable(other + "/start") && log.usable(other + "/radius_m"))
            discs_apart(log, p.start, p.radius_m, s.people[j].start, s.people[j].radius_m, at + "/start",
                        who + " overlaps " + other);
        }
      }
    }
    if (p.kind == PersonKind::route && log.usable(at + "/waypoints") && log.usable(at + "/kind") &&
        !check_route(s, log, index, i)) {
      log.error(at + "/waypoints", "the routes run near more obstacle edges than the checks' limit of " +
                                       std::to_string(kMaxCheckWork) +
                                       " exact tests (docs/SCENARIO.md, \"Limits\"); simplify the obstacles "
                                       "near the routes or shorten them");
      return;
    }
  }
}

}  // namespace sfgm::scenario_detail
