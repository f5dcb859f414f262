#include "core/draw/scene_draw.hpp"

#include <algorithm>
#include <cmath>
#include <type_traits>

#include "core/draw/scene_draw_detail.hpp"
#include "core/draw/trail_line.hpp"
#include "core/sim/obstacle_geometry.hpp"

namespace sfgm {

using scene_detail::contains;
using scene_detail::draw_polyline;
using scene_detail::ellipse_points;
using scene_detail::kIntimate_m;
using scene_detail::kMaxArrow_m;
using scene_detail::kNone;
using scene_detail::kPersonal_m;
using scene_detail::kSocial_m;
using scene_detail::with_alpha;

namespace {
// Fig. 3 (e)/(f): five sectors s0..s4 (d0..d4) around the heading, with the reaches of
// StateGeometry (state.hpp): s0 left, s1 front-left, s4 front, s2 front-right, s3 right.
void draw_obstacle_zones(DebugDraw& draw, const Pose& robot, const StateGeometry& g, double front_m,
                         double front_side_m, double side_m, const std::vector<int>& active, const Color& lit,
                         const Color& outline) {
  struct Sector {
    int zone;
    double from_rad, to_rad, reach_m;
  };
  const Sector sectors[] = {{0, g.front_side_rad, g.side_rad, side_m},
                            {1, g.front_half_rad, g.front_side_rad, front_side_m},
                            {4, -g.front_half_rad, g.front_half_rad, front_m},
                            {2, -g.front_side_rad, -g.front_half_rad, front_side_m},
                            {3, -g.side_rad, -g.front_side_rad, side_m}};
  for (const Sector& s : sectors) {
    const auto points = annular_sector(robot.position, 0.0, s.reach_m, robot.heading_rad + s.from_rad,
                                       robot.heading_rad + s.to_rad, 12);
    const bool on = contains(active, s.zone);
    draw.polygon(points.data(), static_cast<int>(points.size()), on ? lit : kNone,
                 on ? with_alpha(lit, 0.9f) : outline);
  }
}

// Fig. 3 (a): p0 near disc, p1 comfort band behind, p3 comfort band ahead, p2 beyond.
void draw_partner_zones(DebugDraw& draw, const Pose& robot, const StateGeometry& g, int active, const Color& lit,
                        const Color& outline) {
  const double h = robot.heading_rad, b = g.partner_behind_rad;
  auto fill = [&](int zone) { return zone == active ? lit : kNone; };
  auto line = [&](int zone) { return zone == active ? with_alpha(lit, 0.9f) : outline; };
  const auto p0 = annular_sector(robot.position, 0.0, g.partner_near_m, h - kPi, h + kPi, 48);
  draw.polygon(p0.data(), static_cast<int>(p0.size()), fill(0), line(0));
  const auto p1 = annular_sector(robot.position, g.partner_near_m, g.partner_far_m, h + b, h + 2.0 * kPi - b, 32);
  draw.polygon(p1.data(), static_cast<int>(p1.size()), fill(1), line(1));
  const auto p3 = annular_sector(robot.position, g.partner_near_m, g.partner_far_m, h - b, h + b, 32);
  draw.polygon(p3.data(), static_cast<int>(p3.size()), fill(3), line(3));
  const double outer = g.partner_far_m + 0.5;
  const auto p2 = annular_sector(robot.position, g.partner_far_m, outer, h - kPi, h + kPi, 64);
  draw.polygon(p2.data(), static_cast<int>(p2.size()), fill(2), active == 2 ? line(2) : kNone);
}

void draw_lrf(DebugDraw& draw, const LrfScan& scan, int stride, double metres_per_pixel, const ScenePalette& palette) {
  const int beams = static_cast<int>(std::min(scan.ranges_m.size(), scan.hit_kinds.size()));
  if (beams == 0) return;
  const int step = std::max(1, stride);
  // Each beam a thin wedge from the sensor (a point) to a pixel's width at its hit: one
  // triangle, not the two of a line's quad. Near the sensor, where hundreds of beams overlap
  // and their glow is solid anyway, it is also half the pixels to blend.
  const Vec2& from = scan.sensor.position;
  for (int i = 0; i < beams; i += step) {
    const Vec2 hit = scan.hit_point(i);
    const Vec2 d = hit - from;
    const double length = d.norm();
    if (length <= 0.0) continue;
    const Vec2 half_width = Vec2(-d.y(), d.x()) * (0.5 * metres_per_pixel / length);
    const Vec2 wedge[3] = {from, hit + half_width, hit - half_width};
    draw.polygon(wedge, 3, palette.lrf_ray, scene_detail::kNone);
  }
  for (int i = 0; i < beams; i += step) {
    const HitKind kind = scan.hit_kinds[static_cast<std::size_t>(i)];
    if (kind == HitKind::none) continue;
    draw.point(scan.hit_point(i), 3.0f, kind == HitKind::obstacle ? palette.lrf_hit_obstacle : palette.lrf_hit_agent);
  }
}

}  // namespace

const std::array<bool SceneLayers::*, kSceneLayerCount>& scene_layer_members() {
  static constexpr std::array<bool SceneLayers::*, kSceneLayerCount> kMembers{
      &SceneLayers::obstacles,   &SceneLayers::goal,
      &SceneLayers::robot,       &SceneLayers::partner,
      &SceneLayers::people,      &SceneLayers::routes,
      &SceneLayers::lrf,         &SceneLayers::forces,
      &SceneLayers::proxemics,   &SceneLayers::interaction_ellipse,
      &SceneLayers::state_zones, &SceneLayers::trails,
      &SceneLayers::path,        &SceneLayers::people_forces,
  };
  return kMembers;
}

void SceneLayers::set_all(bool on) {
  for (bool SceneLayers::*member : scene_layer_members()) this->*member = on;
  force_terms.fill(on);
}

namespace {

void draw_state_zones(DebugDraw& draw, const Frame& frame, const Pose& robot_pose, const StateGeometry& g,
                      const ScenePalette& palette) {
  const StateFeatures active = decode_state(frame.state_index);
  draw_partner_zones(draw, robot_pose, g, active.partner_zone, palette.zone_partner_active, palette.zone_outline);
  draw_obstacle_zones(draw, robot_pose, g, g.dynamic_front_m, g.dynamic_front_side_m, g.dynamic_side_m,
                      active.dynamic_zones, palette.zone_dynamic_active, palette.zone_outline);
  draw_obstacle_zones(draw, robot_pose, g, g.static_front_m, g.static_front_side_m, g.static_side_m,
                      active.static_zones, palette.zone_static_active, palette.zone_outline);
}

// The global path e0 follows (eq. 1's desired direction points along it), dashed.
void draw_global_path(DebugDraw& draw, const std::vector<Vec2>& path, double px, const ScenePalette& palette) {
  const double dash = 10.0 * px, gap = 6.0 * px, width = 2.0 * px;
  for (std::size_t i = 1; i < path.size(); ++i) {
    const Vec2 d = path[i] - path[i - 1];
    const double length = d.norm();
    if (length < 1e-12) continue;
    const Vec2 u = d / length;
    for (double at = 0.0; at < length; at += dash + gap)
      draw_thick_segment(draw, path[i - 1] + at * u, path[i - 1] + std::min(at + dash, length) * u, width,
                         palette.global_path);
  }
}

void draw_routes(DebugDraw& draw, const Scenario& scenario, const ScenePalette& palette) {
  // The recorded crowds' tracks, as the window plays them.
  for (const CrowdTracks& c : scenario.crowd_tracks)
    if (c.replay)
      for (const ReplayTrack& t : *c.replay)
        draw_polyline(draw, t.position, false, with_alpha(palette.replayed, 0.25f));
  const Color route = with_alpha(palette.person, 0.35f);
  for (const PersonSpec& person : scenario.people) {
    if (person.kind != PersonKind::route || person.waypoints.empty()) continue;
    std::vector<Vec2> path{person.start};
    path.insert(path.end(), person.waypoints.begin(), person.waypoints.end());
    draw_polyline(draw, path, false, route);
    // A loop walks back to the first waypoint, not to the start (Crowd::advance_goal).
    if (person.loop && person.waypoints.size() >= 2)
      draw.segment(person.waypoints.back(), person.waypoints.front(), route);
    for (const Vec2& w : person.waypoints) draw.point(w, 4.0f, route);
  }
}

// Trails as few segments as stay within half a pixel of the points they pass, thinned to 4
// px apart (core/draw/trail_line). The people's frame by frame (each frame's people are read
// in order, not every frame once per person); then the partner's and the robot's over them.
void draw_trails(DebugDraw& draw, const Frame& frame, const SceneHistory& history, const SceneView& view,
                 const ScenePalette& palette) {
  const std::vector<Frame>& frames = *history.frames;
  const std::size_t end = std::min(history.end, frames.size());
  const std::size_t first = end > view.trail_frames ? end - view.trail_frames : 0;
  const double step = 4.0 * view.metres_per_pixel, tolerance = 0.5 * view.metres_per_pixel;
  TrailSegment s;
  // Not the replayed people's (they enter from and leave to a parking place far away).
  const std::size_t people = frame.people.size() - std::min(frame.people.size(), frame.track_ids.size());
  std::vector<TrailLine> lines(people, TrailLine(step, tolerance));
  const Color person = with_alpha(palette.person, 0.35f);
  for (std::size_t i = first; i < end; ++i) {
    const std::vector<AgentState>& at = frames[i].people;
    const std::size_t n = std::min(people, at.size());
    for (std::size_t k = 0; k < n; ++k)
      if (lines[k].add(at[k].position, i + 1 == end, s)) draw.segment(s.from, s.to, person);
  }
  for (const TrailLine& line : lines)
    if (line.finish(s)) draw.segment(s.from, s.to, person);
  auto agent_trail = [&](const AgentState& (*pick)(const Frame&), const Color& color) {
    TrailLine line(step, tolerance);
    for (std::size_t i = first; i < end; ++i)
      if (line.add(pick(frames[i]).position, i + 1 == end, s)) draw.segment(s.from, s.to, color);
    if (line.finish(s)) draw.segment(s.from, s.to, color);
  };
  agent_trail([](const Frame& f) -> const AgentState& { return f.partner; }, with_alpha(palette.partner, 0.55f));
  agent_trail([](const Frame& f) -> const AgentState& { return f.robot; }, with_alpha(palette.robot, 0.75f));
}

// Replayed people (the last track_ids.size()) in their own colour, hollow: they follow a
// recording and react to nobody. Every disc first, then the dots and headings over them: the
// renderer draws a run of circles in one call, so a crowd is one run, not one per person.
void draw_people(DebugDraw& draw, const Frame& frame, const ScenePalette& palette) {
  const std::size_t first_replayed = frame.people.size() - std::min(frame.people.size(), frame.track_ids.size());
  for (std::size_t i = 0; i < frame.people.size(); ++i) {
    const AgentState& person = frame.people[i];
    const bool replayed = i >= first_replayed;
    const Color c = replayed ? palette.replayed : palette.person;
    draw.circle(person.position, person.radius_m, with_alpha(c, replayed ? 0.30f : 0.85f), c);
  }
  for (std::size_t i = 0; i < frame.people.size(); ++i) {
    const AgentState& person = frame.people[i];
    const bool replayed = i >= first_replayed;
    const Color c = replayed ? palette.replayed : palette.person;
    if (replayed) draw.point(person.position, 3.0f, c);
    if (person.velocity.norm() > 0.05)
      draw.segment(person.position, person.position + 0.8 * person.velocity, with_alpha(c, 0.8f));
  }
}

void draw_partner(DebugDraw& draw, const Frame& frame, double px, const ScenePalette& palette) {
  const AgentState& p = frame.partner;
  draw.circle(p.position, p.radius_m, with_alpha(palette.partner, 0.85f), palette.partner);
  // Head orientation (beta's reference): a line from the centre out past the body.
  const Vec2 head = p.position + (p.radius_m + 0.45) * unit_from_angle(frame.partner_features.head_direction_rad);
  draw.segment(p.position, head, {1, 1, 1, 0.95f});
  draw.circle(head, 4.0 * px, {1, 1, 1, 0.95f}, kNone);
}

void draw_force_arrows(DebugDraw& draw, const Frame& frame, const SceneLayers& layers, const SceneView& view,
                       const ScenePalette& palette) {
  const double width = 3.0 * view.metres_per_pixel;
  for (const ForceArrow& a : force_arrows(frame, layers, view)) {
    const Color& color = palette.forces[static_cast<std::size_t>(a.term)];
    draw_arrow(draw, a.from, a.tip, a.velocity_mps >= 0 ? 1.6 * width : width, color);
    if (!a.cut) continue;
    const Vec2 d = a.tip - a.from;
    const double drawn_m = d.norm();
    const Vec2 u = d / drawn_m;
    const Vec2 n(-u.y(), u.x());
    for (double at : {0.72, 0.76}) {
      const Vec2 c = a.from + at * drawn_m * u;
      const Vec2 bar[4] = {c + 4.0 * width * n - 0.4 * width * u, c + 4.0 * width * n + 0.4 * width * u,
                           c - 4.0 * width * n + 0.4 * width * u, c - 4.0 * width * n - 0.4 * width * u};
      draw.polygon(bar, 4, color, kNone);
    }
  }
}

// The goal's ring and cross, drawn over everything: it must not vanish under the robot or the
// LRF's glow when the robot arrives.
void draw_goal_marker(DebugDraw& draw, const GoalSpec& goal, double px, const ScenePalette& palette) {
  const double ring = 2.5 * px, s = std::max(goal.radius_m * 0.5, 6.0 * px);
  for (int k = 0; k < 24; ++k) {
    const double a0 = 2.0 * kPi * k / 24, a1 = 2.0 * kPi * (k + 1) / 24;
    draw_thick_segment(draw, goal.position + goal.radius_m * unit_from_angle(a0),
                       goal.position + goal.radius_m * unit_from_angle(a1), ring, palette.goal);
  }
  draw_thick_segment(draw, goal.position - Vec2(s, 0), goal.position + Vec2(s, 0), ring, palette.goal);
  draw_thick_segment(draw, goal.position - Vec2(0, s), goal.position + Vec2(0, s), ring, palette.goal);
}

}  // namespace

// Layer by layer, back to front: what is looked for first (the robot, the goal) is drawn last.
void draw_scene(DebugDraw& draw, const Scenario& scenario, const Frame& frame, const SceneLayers& layers,
                const SceneView& view, const ScenePalette& palette, const SceneHistory& history) {
  const double px = view.metres_per_pixel;
  const Pose robot_pose{frame.robot.position, frame.robot.heading_rad};

  // Scenario bounds.
  const Vec2 b[4] = {scenario.bounds.min,
                     {scenario.bounds.max.x(), scenario.bounds.min.y()},
                     scenario.bounds.max,
                     {scenario.bounds.min.x(), scenario.bounds.max.y()}};
  draw.polygon(b, 4, kNone, palette.bounds);

  if (layers.state_zones) draw_state_zones(draw, frame, robot_pose, view.zones, palette);
  if (layers.proxemics) {
    // Zone by zone (every social ring, then the personal discs, then the intimate ones): the
    // nearer zones read over the farther ones of the neighbours too, and each zone is one run
    // of circles for the renderer.
    for (const AgentState& person : frame.people) draw.circle(person.position, kSocial_m, kNone, palette.social);
    for (const AgentState& person : frame.people)
      draw.circle(person.position, kPersonal_m, palette.personal, with_alpha(palette.personal, 0.5f));
    for (const AgentState& person : frame.people)
      draw.circle(person.position, kIntimate_m, palette.intimate, with_alpha(palette.intimate, 0.7f));
  }
  if (layers.obstacles) draw_obstacles(draw, scenario, palette, view.wall_width_px * px);
  if (layers.path && view.global_path != nullptr && view.global_path->size() > 1)
    draw_global_path(draw, *view.global_path, px, palette);
  if (layers.routes) draw_routes(draw, scenario, palette);
  if (layers.goal) {
    const GoalSpec& goal = scenario.goal;
    draw.circle(goal.position, goal.radius_m, with_alpha(palette.goal, 0.18f), palette.goal);
  }
  if (layers.trails && history.frames != nullptr && history.end > 1) draw_trails(draw, frame, history, view, palette);
  if (layers.lrf) draw_lrf(draw, frame.scan, view.lrf_ray_stride, px, palette);
  if (layers.people) draw_people(draw, frame, palette);
  if (layers.partner) draw_partner(draw, frame, px, palette);
  if (layers.interaction_ellipse) {
    const RobotConstants c;
    const auto e =
        ellipse_points(frame.robot.position, c.ellipse_major_m, c.ellipse_minor_m, frame.robot.heading_rad, 64);
    draw.polygon(e.data(), static_cast<int>(e.size()), with_alpha(palette.ellipse, 0.06f), palette.ellipse);
  }
  if (layers.forces) draw_force_arrows(draw, frame, layers, view, palette);
  if (layers.people_forces) draw_people_forces(draw, frame, view, palette);
  if (layers.path && layers.robot && view.local_goal && frame.local_goal.norm() > 0.0) {
    // Over the arrows (its tip is where F_g points). Where e0 aims (the look-ahead point on the global path): why the
    // robot heads that way.
    draw.segment(frame.robot.position, frame.local_goal, with_alpha(palette.global_path, 0.9f));
    draw.circle(frame.local_goal, 5.0 * px, with_alpha(palette.global_path, 1.0f), {1, 1, 1, 0.9f});
  }
  draw_hand(draw, frame, px, palette);
  // The body last: the arrows start at its centre and must not hide it (what the user looks for first).
  if (layers.robot) draw_p3dx(draw, frame.robot, view.robot_body, palette.robot, palette.robot_outline);
  if (layers.goal) draw_goal_marker(draw, scenario.goal, px, palette);
}

}  // namespace sfgm
