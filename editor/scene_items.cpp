#include "editor/scene_items.hpp"

#include <algorithm>
#include <cmath>
#include <variant>

#include "core/sim/obstacle_geometry.hpp"

namespace sfgm::editor {
namespace {

constexpr double kRobotRadius_m = 0.3;  // the P3DX footprint, for picking only

bool in_box(const Vec2& p, const Vec2& lo, const Vec2& hi) {
  return p.x() >= lo.x() && p.y() >= lo.y() && p.x() <= hi.x() && p.y() <= hi.y();
}

std::vector<Vec2> circle_points(const Vec2& c, double r, int n = 24) {
  std::vector<Vec2> pts;
  for (int i = 0; i < n; ++i) pts.push_back(c + r * unit_from_angle(2.0 * kPi * i / n));
  return pts;
}

Vec2 obstacle_center(const Obstacle& o) {
  if (const auto* b = std::get_if<BoxObstacle>(&o)) return b->center;
  if (const auto* c = std::get_if<CircleObstacle>(&o)) return c->center;
  const std::vector<Vec2> pts = obstacle_outline(o);
  Vec2 sum(0, 0);
  for (const Vec2& p : pts) sum += p;
  return pts.empty() ? sum : Vec2(sum / static_cast<double>(pts.size()));
}

}  // namespace

const char* item_kind_name(ItemKind kind) {
  switch (kind) {
    case ItemKind::obstacle:
      return "obstacle";
    case ItemKind::person:
      return "person";
    case ItemKind::waypoint:
      return "waypoint";
    case ItemKind::robot:
      return "robot start";
    case ItemKind::goal:
      return "goal";
    case ItemKind::partner:
      return "partner start";
  }
  return "";
}

bool item_exists(const Scenario& s, const ItemRef& item) {
  switch (item.kind) {
    case ItemKind::obstacle:
      return item.index < s.obstacles.size();
    case ItemKind::person:
      return item.index < s.people.size();
    case ItemKind::waypoint:
      return item.index < s.people.size() && item.sub < s.people[item.index].waypoints.size();
    default:
      return true;
  }
}

std::optional<ItemRef> hit_test(const Scenario& s, const Vec2& p, double tol) {
  for (std::size_t i = s.people.size(); i-- > 0;)
    for (std::size_t k = 0; k < s.people[i].waypoints.size(); ++k)
      if ((s.people[i].waypoints[k] - p).norm() <= tol) return ItemRef{ItemKind::waypoint, i, k};
  if ((s.robot_start.position - p).norm() <= kRobotRadius_m + tol) return ItemRef{ItemKind::robot, 0, 0};
  if ((s.partner.start - p).norm() <= s.partner.radius_m + tol) return ItemRef{ItemKind::partner, 0, 0};
  for (std::size_t i = s.people.size(); i-- > 0;)
    if ((s.people[i].start - p).norm() <= s.people[i].radius_m + tol) return ItemRef{ItemKind::person, i, 0};
  if ((s.goal.position - p).norm() <= std::max(0.2, s.goal.radius_m * 0.5) + tol) return ItemRef{ItemKind::goal, 0, 0};
  for (std::size_t i = s.obstacles.size(); i-- > 0;)
    if (distance_to_obstacle(s.obstacles[i], p) <= tol) return ItemRef{ItemKind::obstacle, i, 0};
  return std::nullopt;
}

Selection items_in_box(const Scenario& s, const Vec2& a, const Vec2& b) {
  const Vec2 lo = a.cwiseMin(b), hi = a.cwiseMax(b);
  Selection out;
  for (std::size_t i = 0; i < s.obstacles.size(); ++i) {
    const std::vector<Vec2> outline = obstacle_outline(s.obstacles[i]);
    if (!outline.empty() &&
        std::all_of(outline.begin(), outline.end(), [&](const Vec2& q) { return in_box(q, lo, hi); }))
      out.push_back({ItemKind::obstacle, i, 0});
  }
  for (std::size_t i = 0; i < s.people.size(); ++i)
    if (in_box(s.people[i].start, lo, hi)) out.push_back({ItemKind::person, i, 0});
  if (in_box(s.robot_start.position, lo, hi)) out.push_back({ItemKind::robot, 0, 0});
  if (in_box(s.goal.position, lo, hi)) out.push_back({ItemKind::goal, 0, 0});
  if (in_box(s.partner.start, lo, hi)) out.push_back({ItemKind::partner, 0, 0});
  return out;
}

Vec2 item_position(const Scenario& s, const ItemRef& item) {
  switch (item.kind) {
    case ItemKind::obstacle:
      return obstacle_center(s.obstacles[item.index]);
    case ItemKind::person:
      return s.people[item.index].start;
    case ItemKind::waypoint:
      return s.people[item.index].waypoints[item.sub];
    case ItemKind::robot:
      return s.robot_start.position;
    case ItemKind::goal:
      return s.goal.position;
    case ItemKind::partner:
      return s.partner.start;
  }
  return Vec2::Zero();
}

void translate_item(Scenario& s, const ItemRef& item, const Vec2& d) {
  if (!item_exists(s, item)) return;
  switch (item.kind) {
    case ItemKind::obstacle:
      std::visit(
          [&d](auto& o) {
            using T = std::decay_t<decltype(o)>;
            if constexpr (std::is_same_v<T, WallObstacle>) {
              for (Vec2& p : o.points) p += d;
            } else if constexpr (std::is_same_v<T, PolygonObstacle>) {
              for (Vec2& p : o.vertices) p += d;
            } else {
              o.center += d;
            }
          },
          s.obstacles[item.index]);
      break;
    case ItemKind::person: {
      // A person moves with its route, so the route keeps its shape.
      PersonSpec& p = s.people[item.index];
      p.start += d;
      for (Vec2& w : p.waypoints) w += d;
      break;
    }
    case ItemKind::waypoint:
      s.people[item.index].waypoints[item.sub] += d;
      break;
    case ItemKind::robot:
      s.robot_start.position += d;
      break;
    case ItemKind::goal:
      s.goal.position += d;
      break;
    case ItemKind::partner:
      s.partner.start += d;
      break;
  }
}

void rotate_item(Scenario& s, const ItemRef& item, const Vec2& pivot, double a) {
  if (!item_exists(s, item)) return;
  auto turn = [&](Vec2& p) { p = pivot + rotate(p - pivot, a); };
  switch (item.kind) {
    case ItemKind::obstacle:
      std::visit(
          [&](auto& o) {
            using T = std::decay_t<decltype(o)>;
            if constexpr (std::is_same_v<T, WallObstacle>) {
              for (Vec2& p : o.points) turn(p);
            } else if constexpr (std::is_same_v<T, PolygonObstacle>) {
              for (Vec2& p : o.vertices) turn(p);
            } else if constexpr (std::is_same_v<T, BoxObstacle>) {
              turn(o.center);
              o.angle_rad = wrap_angle(o.angle_rad + a);
            } else {
              turn(o.center);
            }
          },
          s.obstacles[item.index]);
      break;
    case ItemKind::person: {
      PersonSpec& p = s.people[item.index];
      turn(p.start);
      for (Vec2& w : p.waypoints) turn(w);
      break;
    }
    case ItemKind::waypoint:
      turn(s.people[item.index].waypoints[item.sub]);
      break;
    case ItemKind::robot:
      turn(s.robot_start.position);
      s.robot_start.heading_rad = wrap_angle(s.robot_start.heading_rad + a);
      break;
    case ItemKind::goal:
      turn(s.goal.position);
      break;
    case ItemKind::partner:
      turn(s.partner.start);
      break;
  }
}

std::size_t erase_items(Scenario& s, Selection items) {
  // Highest indices first, so the lower ones stay valid; waypoints before their people.
  std::sort(items.begin(), items.end(), [](const ItemRef& a, const ItemRef& b) {
    if (a.index != b.index) return a.index > b.index;
    return a.sub > b.sub;
  });
  std::size_t erased = 0;
  for (const ItemRef& item : items) {
    if (item.kind == ItemKind::waypoint && item_exists(s, item)) {
      auto& w = s.people[item.index].waypoints;
      w.erase(w.begin() + static_cast<std::ptrdiff_t>(item.sub));
      if (w.empty()) {
        s.people[item.index].loop = false;
        s.people[item.index].kind = PersonKind::static_person;
      }
      keep_single_waypoint_loop(s.people[item.index]);
      ++erased;
    }
  }
  for (const ItemRef& item : items) {
    if (item.kind == ItemKind::person && item_exists(s, item)) {
      s.people.erase(s.people.begin() + static_cast<std::ptrdiff_t>(item.index));
      ++erased;
    }
  }
  for (const ItemRef& item : items) {
    if (item.kind == ItemKind::obstacle && item_exists(s, item)) {
      s.obstacles.erase(s.obstacles.begin() + static_cast<std::ptrdiff_t>(item.index));
      ++erased;
    }
  }
  return erased;
}

std::vector<Vec2> item_outline(const Scenario& s, const ItemRef& item) {
  if (!item_exists(s, item)) return {};
  switch (item.kind) {
    case ItemKind::obstacle: {
      std::vector<Vec2> pts = obstacle_outline(s.obstacles[item.index]);
      return pts;
    }
    case ItemKind::person:
      return circle_points(s.people[item.index].start, s.people[item.index].radius_m + 0.08);
    case ItemKind::waypoint:
      return circle_points(s.people[item.index].waypoints[item.sub], 0.15, 12);
    case ItemKind::robot:
      return circle_points(s.robot_start.position, kRobotRadius_m + 0.08);
    case ItemKind::goal:
      return circle_points(s.goal.position, s.goal.radius_m + 0.05);
    case ItemKind::partner:
      return circle_points(s.partner.start, s.partner.radius_m + 0.08);
  }
  return {};
}

bool keep_single_waypoint_loop(PersonSpec& person) {
  if (person.kind != PersonKind::route || !person.loop || person.waypoints.size() != 1) return false;
  person.waypoints.push_back(person.start);
  return true;
}

}  // namespace sfgm::editor
