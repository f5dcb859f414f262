#include "core/sim/people_bodies.hpp"

#include <algorithm>
#include <cmath>

#include "core/sim/obstacle_geometry.hpp"

namespace sfgm {
namespace {

// Bodies this close count as touching (Box2D's linear slop: how far its touching bodies stay
// apart or overlap), so a contact that rests does not begin again at every step.
constexpr double kTouchSlop_m = 0.005;
// Pairs nearer than their radii plus this are the ones separated; pushing one person out of
// another moves him far less within a step.
constexpr double kCloseMargin_m = 0.05;
// Passes over the people's pairs, before the hard limits (robot, partner, obstacles) last.
constexpr int kPairPasses = 3;

enum class Touch : std::uint64_t { robot = 0, partner = 1, person = 2, obstacle = 3 };

std::uint64_t contact_key(Touch kind, int first, int second) {
  return (static_cast<std::uint64_t>(kind) << 60) | (static_cast<std::uint64_t>(first) << 30) |
         static_cast<std::uint64_t>(second);
}

RobotBox robot_box(const GuidedBodies& g) {
  RobotBox box;
  box.present = g.robot_present;
  box.centre = g.robot.position;
  box.axis = unit_from_angle(g.robot.heading_rad);
  box.side = Vec2(-box.axis.y(), box.axis.x());
  box.half_length_m = g.robot_half_length_m;
  box.half_width_m = g.robot_half_width_m;
  box.bound_m = std::hypot(box.half_length_m, box.half_width_m);
  return box;
}

// Where p stands against the robot's box: the signed distance to its outline (negative
// inside), the nearest point of the outline and the outward direction there.
struct BoxContact {
  double distance_m = 0.0;
  Vec2 closest{0, 0};
  Vec2 normal{1, 0};
};
BoxContact box_contact(const Vec2& p, const RobotBox& g) {
  const Vec2 offset = p - g.centre;
  const double lx = offset.dot(g.axis), ly = offset.dot(g.side);
  const double hl = g.half_length_m, hw = g.half_width_m;
  const double cx = std::clamp(lx, -hl, hl), cy = std::clamp(ly, -hw, hw);
  BoxContact c;
  if (cx != lx || cy != ly) {
    c.closest = g.centre + cx * g.axis + cy * g.side;
    c.distance_m = (p - c.closest).norm();
    c.normal = unit_or_zero(p - c.closest);
    return c;
  }
  // Inside: out through the nearer face.
  const double to_end = hl - std::abs(lx), to_side = hw - std::abs(ly);
  if (to_end <= to_side) {
    c.normal = (lx >= 0.0 ? 1.0 : -1.0) * g.axis;
    c.closest = g.centre + (lx >= 0.0 ? hl : -hl) * g.axis + ly * g.side;
    c.distance_m = -to_end;
  } else {
    c.normal = (ly >= 0.0 ? 1.0 : -1.0) * g.side;
    c.closest = g.centre + lx * g.axis + (ly >= 0.0 ? hw : -hw) * g.side;
    c.distance_m = -to_side;
  }
  return c;
}

// Calls touch(obstacle, closest point, distance, outward direction) for every obstacle part
// within `reach` of a disc centred at p: wall segments from either side, solid faces from
// their outer side, circles; and, if p lies inside a solid obstacle, its nearest face. The
// parts are those WallGeometry::near lists.
template <class Touched>
void for_each_obstacle_near(const WallGeometry& walls, const Scenario& scenario, const Vec2& p, double reach,
                            Touched&& touch) {
  auto beyond = [&](const Vec2& low, const Vec2& high) {
    return (low - p).cwiseMax(p - high).cwiseMax(0.0).squaredNorm() > reach * reach;
  };
  // A solid's faces that p is behind, by outline: if p is inside it, out through the nearest.
  int outline = -1;
  bool behind_a_face = false;
  double inner_distance = 0.0;
  Vec2 inner_closest{0, 0}, inner_normal{0, 0};
  auto finish_outline = [&] {
    if (outline < 0 || !behind_a_face) return;
    const int obstacle = walls.outlines[static_cast<std::size_t>(outline)].obstacle;
    if (point_inside_obstacle(scenario.obstacles[static_cast<std::size_t>(obstacle)], p))
      touch(obstacle, inner_closest, -inner_distance, inner_normal);
  };
  auto segment = [&](std::size_t k) {
    const WallGeometry::Segment& s = walls.segments[k];
    if (s.outline != outline) {
      finish_outline();
      outline = s.outline;
      behind_a_face = false;
    }
    if (beyond(s.low, s.high)) return;
    Vec2 closest;
    const double d = distance_to_segment(s.a, s.b, p, &closest);
    if (d >= reach) return;
    const bool solid = s.outward.squaredNorm() > 0.0;
    if (solid && (p - s.a).dot(s.outward) < 0.0) {
      if (!behind_a_face || d < inner_distance) inner_distance = d, inner_closest = closest, inner_normal = s.outward;
      behind_a_face = true;
      return;
    }
    const Vec2 normal = d > 1e-12 ? Vec2((p - closest) / d)
                        : solid   ? s.outward
                                  : unit_or_zero(Vec2(s.a.y() - s.b.y(), s.b.x() - s.a.x()));
    touch(walls.outlines[static_cast<std::size_t>(s.outline)].obstacle, closest, d, normal);
  };
  auto circle = [&](std::size_t k) {
    const CircleObstacle& c = walls.circles[k];
    const Vec2 offset = p - c.center;
    const double far = c.radius_m + reach;
    if (offset.squaredNorm() >= far * far) return;  // the root only for the near ones
    const double from_centre = offset.norm();
    const Vec2 normal = from_centre > 1e-12 ? Vec2(offset / from_centre) : Vec2(1.0, 0.0);
    touch(walls.circle_obstacles[k], Vec2(c.center + c.radius_m * normal), from_centre - c.radius_m, normal);
  };
  const WallGeometry::Near near = walls.near(p, reach);
  for (const int* k = near.segments_first; k != near.segments_last; ++k) segment(static_cast<std::size_t>(*k));
  finish_outline();
  for (const int* k = near.circles_first; k != near.circles_last; ++k) circle(static_cast<std::size_t>(*k));
}

}  // namespace

PeopleBodies::PeopleBodies(const Scenario& scenario) : scenario_(&scenario), walls_(wall_geometry(scenario)) {}

void PeopleBodies::find_close_pairs() {
  // Sort and sweep along x: the order kept from the last step is nearly sorted already, so the
  // insertion sort costs about the people's count, and each person is compared only with
  // those in the strip of his x ahead of him that is as wide as two people can be and touch.
  const std::size_t n = bodies_.size();
  if (by_x_.size() != n) {
    by_x_.resize(n);
    for (std::size_t i = 0; i < n; ++i) by_x_[i] = static_cast<int>(i);
  }
  double largest_radius = 0.0;
  for (const PersonBody& b : bodies_)
    largest_radius = b.present ? std::max(largest_radius, b.radius_m) : largest_radius;
  auto x_of = [this](int i) { return bodies_[static_cast<std::size_t>(i)].position.x(); };
  for (std::size_t k = 1; k < n; ++k) {
    const int moving = by_x_[k];
    const double x = x_of(moving);
    std::size_t m = k;
    for (; m > 0 && x_of(by_x_[m - 1]) > x; --m) by_x_[m] = by_x_[m - 1];
    by_x_[m] = moving;
  }
  close_.clear();
  const double strip = 2.0 * largest_radius + kCloseMargin_m;
  for (std::size_t k = 0; k < n; ++k) {
    const PersonBody& a = bodies_[static_cast<std::size_t>(by_x_[k])];
    if (!a.present) continue;
    for (std::size_t l = k + 1; l < n; ++l) {
      const PersonBody& b = bodies_[static_cast<std::size_t>(by_x_[l])];
      if (b.position.x() - a.position.x() > strip) break;
      const double reach = a.radius_m + b.radius_m + kCloseMargin_m;
      if (b.present && (a.position - b.position).squaredNorm() < reach * reach)
        close_.emplace_back(std::min(by_x_[k], by_x_[l]), std::max(by_x_[k], by_x_[l]));
    }
  }
  std::sort(close_.begin(), close_.end());  // whatever the order of equal x, the same pairs in the same order
}

void PeopleBodies::separate_pair(std::size_t i, std::size_t j) {
  PersonBody& a = bodies_[i];
  PersonBody& b = bodies_[j];
  if (a.kinematic && b.kinematic) return;
  const Vec2 offset = b.position - a.position;
  const double d = offset.norm();
  const double overlap = a.radius_m + b.radius_m - d;
  if (!(overlap > 0.0)) return;
  // On top of each other: apart along x (any fixed way keeps runs reproducible).
  const Vec2 n = d > 1e-12 ? Vec2(offset / d) : Vec2(1.0, 0.0);
  // Two walkers share the correction; a replayed one goes where his track says.
  const double share_a = a.kinematic ? 0.0 : b.kinematic ? 1.0 : 0.5;
  a.position -= share_a * overlap * n;
  b.position += (1.0 - share_a) * overlap * n;
}

void PeopleBodies::settle(std::size_t i, const GuidedBodies& g, const RobotBox& robot, double time_s) {
  PersonBody& p = bodies_[i];
  const bool movable = !p.kinematic;
  const double r = p.radius_m, reach = r + kTouchSlop_m;
  const BodyRef person{BodyKind::person, static_cast<int>(i)};
  const int index = static_cast<int>(i);
  auto found = [&](Touch kind, int second, BodyRef a, BodyRef b, const Vec2& point) {
    found_.push_back({contact_key(kind, index, second), CollisionEvent{time_s, a, b, point}});
  };
  // Out of the robot and the partner (neither gives way), then out of the obstacles, one part
  // at a time, each from where the last left him (a corner's two faces in turn); what he
  // touches then is recorded.
  if (robot.present && (p.position - robot.centre).squaredNorm() < (reach + robot.bound_m) * (reach + robot.bound_m)) {
    const BoxContact c = box_contact(p.position, robot);
    if (movable && c.distance_m < r) p.position += (r - c.distance_m) * c.normal;
    if (c.distance_m < reach) found(Touch::robot, 0, {BodyKind::robot, 0}, person, c.closest);
  }
  if (g.partner_present) {
    const Vec2 offset = p.position - g.partner;
    const double d = offset.norm(), wanted = r + g.partner_radius_m;
    const Vec2 n = d > 1e-12 ? Vec2(offset / d) : Vec2(1.0, 0.0);
    if (movable && d < wanted) p.position = g.partner + wanted * n;
    if (d < wanted + kTouchSlop_m)
      found(Touch::partner, 0, {BodyKind::partner, 0}, person, g.partner + g.partner_radius_m * n);
  }
  for_each_obstacle_near(walls_, *scenario_, p.position, reach,
                         [&](int obstacle, const Vec2& closest, double d, const Vec2& normal) {
                           if (movable && d < r) p.position += (r - d) * normal;
                           found(Touch::obstacle, obstacle, person, {BodyKind::obstacle, obstacle}, closest);
                         });
}

void PeopleBodies::step(double dt_s, double time_s, const GuidedBodies& guided, std::vector<CollisionEvent>& events) {
  from_.resize(bodies_.size());
  for (std::size_t i = 0; i < bodies_.size(); ++i) {
    PersonBody& b = bodies_[i];
    from_[i] = b.position;
    if (b.present) b.position = b.kinematic ? b.target : Vec2(b.position + dt_s * b.velocity);
  }
  find_close_pairs();
  for (int pass = 0; pass < kPairPasses; ++pass)
    for (const auto& [i, j] : close_) separate_pair(static_cast<std::size_t>(i), static_cast<std::size_t>(j));
  const RobotBox robot = robot_box(guided);
  found_.clear();
  for (std::size_t i = 0; i < bodies_.size(); ++i) {
    PersonBody& b = bodies_[i];
    if (!b.present) continue;
    settle(i, guided, robot, time_s);
    if (!b.kinematic) b.velocity = (b.position - from_[i]) / dt_s;
  }
  record_contacts(time_s, events);
}

void PeopleBodies::record_contacts(double time_s, std::vector<CollisionEvent>& events) {
  for (const auto& [i, j] : close_) {
    const PersonBody& a = bodies_[static_cast<std::size_t>(i)];
    const PersonBody& b = bodies_[static_cast<std::size_t>(j)];
    const Vec2 offset = b.position - a.position;
    const double reach = a.radius_m + b.radius_m + kTouchSlop_m;
    if (offset.squaredNorm() < reach * reach)
      found_.push_back(
          {contact_key(Touch::person, i, j),
           CollisionEvent{
               time_s, {BodyKind::person, i}, {BodyKind::person, j}, a.position + a.radius_m * unit_or_zero(offset)}});
  }
  std::sort(found_.begin(), found_.end(), [](const Found& x, const Found& y) { return x.key < y.key; });
  touching_now_.clear();
  for (const Found& f : found_) {
    if (!touching_now_.empty() && touching_now_.back() == f.key) continue;  // two faces of one obstacle
    touching_now_.push_back(f.key);
    if (!std::binary_search(touching_.begin(), touching_.end(), f.key)) events.push_back(f.event);
  }
  touching_.swap(touching_now_);
}

}  // namespace sfgm
