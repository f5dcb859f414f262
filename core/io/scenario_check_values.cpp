// The value and shape checks of docs/SCENARIO.md, "Checks": ranges, the caps of
// scenario_limits.hpp, and shapes that Box2D can build.
#include <cmath>
#include <string>
#include <variant>

#include "core/io/json_reader.hpp"
#include "core/io/scenario_issue_log.hpp"
#include "core/io/scenario_limits.hpp"
#include "core/io/segment_geometry.hpp"
#include "core/sim/box2d_exact.hpp"

namespace sfgm::scenario_detail {
namespace {

// Names end up in terminals, CSV cells, SVG text and window titles: a control character,
// a byte that is not UTF-8 or a bidirectional override there could forge or hide output.
void check_printable(IssueLog& log, const std::string& at, const std::string& text, bool line_breaks_allowed) {
  if (!log.usable(at)) return;
  std::string checked = text;
  if (line_breaks_allowed)
    for (std::size_t i = 0; i < checked.size(); ++i) {
      const bool crlf = checked[i] == '\r' && i + 1 < checked.size() && checked[i + 1] == '\n';
      if (checked[i] == '\n' || checked[i] == '\t' || crlf) checked[i] = ' ';  // "\r\n": a Windows line break
    }
  if (escape_control(checked) != checked) {
    log.error(at,
              "holds characters that cannot be shown as they are (control characters, bytes that are not "
              "UTF-8 or text-direction overrides): \"" +
                  escape_control(text) + "\"");
    return;
  }
  // U+2028 and U+2029 are line breaks to many CSV readers and editors: a name holding one
  // would split its row of trials.csv.
  const bool separator =
      text.find("\xE2\x80\xA8") != std::string::npos || text.find("\xE2\x80\xA9") != std::string::npos;
  if (!line_breaks_allowed && separator)
    log.error(at, "holds a Unicode line or paragraph separator (U+2028, U+2029), which splits lines in CSV readers");
}

// The caps of scenario_limits.hpp, checked first: a list over its cap is reported once
// and its items are not checked one by one.
void check_limits(const Scenario& s, IssueLog& log) {
  const auto cap = [&log](std::size_t count, std::size_t limit, const std::string& at, const char* what) {
    if (count > limit)
      log.error(at,
                "holds " + std::to_string(count) + " " + what + ", more than the limit of " + std::to_string(limit));
  };
  cap(s.obstacles.size(), kMaxObstacles, "/obstacles", "obstacles");
  cap(s.people.size(), kMaxPeople, "/people", "people");
  if (log.usable("/name") && s.name.size() > kMaxNameBytes)
    log.error("/name", "is " + std::to_string(s.name.size()) + " bytes long, more than the limit of " +
                           std::to_string(kMaxNameBytes));
  check_printable(log, "/name", s.name, false);
  check_printable(log, "/description", s.description, true);
  if (log.usable("/bounds") && std::isfinite(s.bounds.min.x()) && std::isfinite(s.bounds.max.x()) &&
      std::isfinite(s.bounds.min.y()) && std::isfinite(s.bounds.max.y())) {
    const Vec2 size = s.bounds.max - s.bounds.min;
    if (size.x() > kMaxBoundsSide_m || size.y() > kMaxBoundsSide_m)
      log.error("/bounds", "spans " + metres(size.x()) + " x " + metres(size.y()) + ", more than the limit of " +
                               metres(kMaxBoundsSide_m) + " a side");
  }
  for (std::size_t i = 0; i < s.obstacles.size() && log.usable("/obstacles"); ++i) {
    const Obstacle& o = s.obstacles[i];
    const std::string at = index_pointer("/obstacles", i);
    if (const auto* wall = std::get_if<WallObstacle>(&o))
      cap(wall->points.size(), kMaxShapePoints, at + "/points", "points");
    else if (const auto* polygon = std::get_if<PolygonObstacle>(&o))
      cap(polygon->vertices.size(), kMaxShapePoints, at + "/vertices", "vertices");
  }
  for (std::size_t i = 0; i < s.people.size() && log.usable("/people"); ++i) {
    const std::string at = index_pointer("/people", i);
    cap(s.people[i].waypoints.size(), kMaxWaypoints, at + "/waypoints", "waypoints");
    if (s.people[i].name.size() > kMaxNameBytes && log.usable(at + "/name"))
      log.error(at + "/name", "is longer than the limit of " + std::to_string(kMaxNameBytes) + " bytes");
    check_printable(log, at + "/name", s.people[i].name, false);
  }
}

// Box2D asserts on chain vertices that are not farther apart than its slop in float
// (box2d_exact.hpp), so the check is made on the float values.
void check_edges(IssueLog& log, const std::vector<Vec2>& points, bool closed, const std::string& at) {
  for (std::size_t k = 1; k < points.size(); ++k)
    if (!box2d_points_apart(points[k], points[k - 1]))
      log.error(at + "/" + std::to_string(k), "point " + std::to_string(k) + " " + point_text(points[k]) +
                                                  " is not farther than " + format_number(kMinEdge_m) +
                                                  " m (Box2D's linear slop, in single precision) from point " +
                                                  std::to_string(k - 1) + " " + point_text(points[k - 1]));
  if (closed && points.size() >= 3 && !box2d_points_apart(points.front(), points.back()))
    log.error(at + "/" + std::to_string(points.size() - 1),
              "the last point is not farther than " + format_number(kMinEdge_m) +
                  " m from the first (the shape closes itself; do not repeat the first point)");
}

void check_polygon(IssueLog& log, const std::vector<Vec2>& v, const std::string& at) {
  for (std::size_t k = 0; k < v.size(); ++k) log.finite(v[k], at + "/" + std::to_string(k));
  if (v.size() < 3) {
    log.error(at, "a polygon needs at least 3 vertices, got " + std::to_string(v.size()));
    return;
  }
  if (!log.usable(at)) return;
  check_edges(log, v, true, at);
  if (!log.usable(at)) return;
  const std::size_t n = v.size();
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 2; j < n; ++j) {
      if (i == 0 && j == n - 1) continue;  // adjacent through the closing edge
      if (segments_intersect(v[i], v[(i + 1) % n], v[j], v[(j + 1) % n])) {
        log.error(at, "edges " + std::to_string(i) + "-" + std::to_string((i + 1) % n) + " and " + std::to_string(j) +
                          "-" + std::to_string((j + 1) % n) + " cross (the polygon must be simple)");
        return;
      }
    }
  if (std::abs(signed_area(v)) < 1e-6) log.error(at, "the polygon has no area");
}

// The reader bounds the angles of a file (JsonReader::angle); this bounds those set in memory.
void check_angle(IssueLog& log, double rad, const std::string& at) {
  const double limit = kMaxAngle_deg * (kPi / 180.0);
  log.in_range(rad, at, -limit, true, limit);
}

void check_shape(IssueLog& log, const Obstacle& o, const std::string& at) {
  if (!log.usable(at)) return;
  if (const auto* wall = std::get_if<WallObstacle>(&o)) {
    for (std::size_t k = 0; k < wall->points.size(); ++k)
      log.finite(wall->points[k], at + "/points/" + std::to_string(k));
    const std::size_t needed = wall->closed ? 3 : 2;
    if (wall->points.size() < needed)
      log.error(at + "/points", std::string("a ") + (wall->closed ? "closed " : "") + "wall needs at least " +
                                    std::to_string(needed) + " points, got " + std::to_string(wall->points.size()));
    else if (log.usable(at + "/points"))
      check_edges(log, wall->points, wall->closed, at + "/points");
  } else if (const auto* box = std::get_if<BoxObstacle>(&o)) {
    log.finite(box->center, at + "/center");
    log.positive(box->half_extents_m.x(), at + "/half_extents_m/0", INFINITY);
    log.positive(box->half_extents_m.y(), at + "/half_extents_m/1", INFINITY);
    check_angle(log, box->angle_rad, at + "/angle_rad");
  } else if (const auto* polygon = std::get_if<PolygonObstacle>(&o)) {
    check_polygon(log, polygon->vertices, at + "/vertices");
  } else {
    const auto& circle = std::get<CircleObstacle>(o);
    log.finite(circle.center, at + "/center");
    log.positive(circle.radius_m, at + "/radius_m", INFINITY);
  }
}

void check_person_values(const Scenario& s, IssueLog& log, std::size_t i) {
  const PersonSpec& p = s.people[i];
  const std::string at = index_pointer("/people", i);
  if (!log.usable(at + "/name")) {
  } else if (p.name.empty()) {
    log.error(at + "/name", "must not be empty");
  } else {
    for (std::size_t j = 0; j < i; ++j)
      if (s.people[j].name == p.name && log.usable(index_pointer("/people", j) + "/name")) {
        log.error(at + "/name", "name \"" + p.name + "\" is already used by /people/" + std::to_string(j));
        break;
      }
  }
  log.finite(p.start, at + "/start");
  for (std::size_t k = 0; k < p.waypoints.size(); ++k)
    log.finite(p.waypoints[k], at + "/waypoints/" + std::to_string(k));
  log.positive(p.speed_mps, at + "/speed_mps", kMaxPersonSpeed_mps);
  log.in_range(p.radius_m, at + "/radius_m", kMinPersonRadius_m, true, kMaxPersonRadius_m);
  if (!log.usable(at + "/kind") || !log.usable(at + "/waypoints")) return;
  if (p.kind == PersonKind::route && p.waypoints.empty())
    log.error(at + "/waypoints", "a route person needs at least one waypoint");
  if (p.kind != PersonKind::route && !p.waypoints.empty())
    log.error(at + "/waypoints", "only route persons have waypoints; use [] for kind \"" +
                                     std::string(p.kind == PersonKind::free ? "free" : "static") + "\"");
  if (p.kind != PersonKind::route && p.loop && log.usable(at + "/loop"))
    log.error(at + "/loop", "only route persons loop; use false for this kind");
  // Version 2 fields.
  log.in_range(p.start_delay_s, at + "/start_delay_s", 0.0, true, kMaxTimeLimit_s);
  if (p.leave_at_end && log.usable(at + "/leave_at_end")) {
    if (p.kind != PersonKind::route)
      log.error(at + "/leave_at_end", "only route persons leave at the end of their route");
    else if (p.loop)
      log.error(at + "/leave_at_end", "a looping route has no end to leave at; set loop or leave_at_end, not both");
  }
  if (p.region && log.usable(at + "/region")) {
    log.finite(p.region->min, at + "/region/min");
    log.finite(p.region->max, at + "/region/max");
    if (p.kind != PersonKind::free)
      log.error(at + "/region", "only free persons keep to a region");
    else if (p.region->min.x() >= p.region->max.x() || p.region->min.y() >= p.region->max.y())
      log.error(at + "/region", "min " + point_text(p.region->min) + " must be below max " + point_text(p.region->max) +
                                    " in both x and y");
    else if (p.start.x() < p.region->min.x() || p.start.y() < p.region->min.y() || p.start.x() > p.region->max.x() ||
             p.start.y() > p.region->max.y())
      log.error(at + "/region", "the start " + point_text(p.start) + " is outside the person's region");
    else if (log.usable("/bounds") && (p.region->min.x() < s.bounds.min.x() || p.region->min.y() < s.bounds.min.y() ||
                                       p.region->max.x() > s.bounds.max.x() || p.region->max.y() > s.bounds.max.y()))
      log.error(at + "/region", "the region " + point_text(p.region->min) + " - " + point_text(p.region->max) +
                                    " reaches outside the bounds " + point_text(s.bounds.min) + " - " +
                                    point_text(s.bounds.max) + " (the person would walk off the world)");
  }
}

// Version 3: the partner's behaviour object.
void check_partner_behaviour(const PartnerSpec& partner, IssueLog& log) {
  const PartnerBehaviourSpec& b = partner.behaviour;
  const std::string at = "/partner/behaviour";
  log.in_range(b.min_speed_mps, at + "/min_speed_mps", 0.0, true, kMaxPartnerSpeed_mps);
  if (log.usable(at + "/min_speed_mps") && log.usable("/partner/max_speed_mps") &&
      b.min_speed_mps > partner.max_speed_mps)
    log.error(at + "/min_speed_mps", "the least speed " + format_number(b.min_speed_mps) +
                                         " m/s is above max_speed_mps " + format_number(partner.max_speed_mps));
  if (b.pause_every_min_s == 0.0 && b.pause_every_max_s == 0.0 && b.pause_duration_min_s == 0.0 &&
      b.pause_duration_max_s == 0.0)
    return;  // no pauses
  auto span = [&](double lo, double hi, const std::string& key, bool lo_inclusive) {
    log.in_range(lo, at + "/" + key + "/0", 0.0, lo_inclusive, kMaxTimeLimit_s);
    log.in_range(hi, at + "/" + key + "/1", 0.0, lo_inclusive, kMaxTimeLimit_s);
    if (std::isfinite(lo) && std::isfinite(hi) && lo > hi && log.usable(at + "/" + key))
      log.error(at + "/" + key, "[min, max] with min " + format_number(lo) + " above max " + format_number(hi));
  };
  span(b.pause_every_min_s, b.pause_every_max_s, "pause_every_s", false);
  span(b.pause_duration_min_s, b.pause_duration_max_s, "pause_duration_s", true);
}

}  // namespace

void check_values(const Scenario& s, IssueLog& log) {
  check_limits(s, log);
  if (log.usable("/name") && s.name.empty()) log.error("/name", "must not be empty");
  log.finite(s.bounds.min, "/bounds/min");
  log.finite(s.bounds.max, "/bounds/max");
  if (log.usable("/bounds"))
    for (const Vec2& corner : {s.bounds.min, s.bounds.max})
      if (std::abs(corner.x()) > kMaxCoordinate_m || std::abs(corner.y()) > kMaxCoordinate_m) {
        log.error("/bounds", "reach " + point_text(corner) + "; every coordinate must be within +-" +
                                 format_number(kMaxCoordinate_m) +
                                 " m, where single precision (the physics) still resolves 0.5 mm");
        break;
      }
  if (log.usable("/bounds") && (s.bounds.min.x() >= s.bounds.max.x() || s.bounds.min.y() >= s.bounds.max.y()))
    log.error("/bounds", "min " + point_text(s.bounds.min) + " must be below max " + point_text(s.bounds.max) +
                             " in both x and y");
  for (std::size_t i = 0; i < s.obstacles.size(); ++i) check_shape(log, s.obstacles[i], index_pointer("/obstacles", i));

  log.finite(s.robot_start.position, "/robot/start");
  check_angle(log, s.robot_start.heading_rad, "/robot/heading_rad");
  log.finite(s.goal.position, "/goal/position");
  log.positive(s.goal.radius_m, "/goal/radius_m", kMaxGoalRadius_m);
  log.finite(s.partner.start, "/partner/start");
  log.in_range(s.partner.radius_m, "/partner/radius_m", kMinPersonRadius_m, true, kMaxPersonRadius_m);
  log.positive(s.partner.max_speed_mps, "/partner/max_speed_mps", kMaxPartnerSpeed_mps);
  log.positive(s.partner.arrival_m, "/partner/arrival_m", kMaxArrival_m);
  check_partner_behaviour(s.partner, log);

  for (std::size_t i = 0; i < s.people.size(); ++i) check_person_values(s, log, i);

  log.in_range(s.lrf.noise_stddev_m, "/lrf/noise_stddev_m", 0.0, true, kMaxNoise_m);
  log.positive(s.time_limit_s, "/time_limit_s", kMaxTimeLimit_s);
}

}  // namespace sfgm::scenario_detail
