#include "editor/edit_draw.hpp"

#include <algorithm>
#include <cmath>

#include "core/sim/world.hpp"

namespace sfgm::editor {
namespace {

void polyline(DebugDraw& d, const std::vector<Vec2>& pts, bool closed, const Color& c) {
  for (std::size_t i = 1; i < pts.size(); ++i) d.segment(pts[i - 1], pts[i], c);
  if (closed && pts.size() > 2) d.segment(pts.back(), pts.front(), c);
}

void dashed(DebugDraw& d, const Vec2& a, const Vec2& b, double dash_m, const Color& c) {
  const double len = (b - a).norm();
  if (len < 1e-9) return;
  const Vec2 u = (b - a) / len;
  for (double s = 0.0; s < len; s += 2.0 * dash_m) d.segment(a + s * u, a + std::min(s + dash_m, len) * u, c);
}

void outline_item(DebugDraw& d, const Scenario& s, const ItemRef& item, const Color& c, double px) {
  const std::vector<Vec2> pts = item_outline(s, item);
  const bool closed = !(item.kind == ItemKind::obstacle && s.obstacles[item.index].index() == 0 &&
                        !std::get<WallObstacle>(s.obstacles[item.index]).closed);
  // Thicker than one pixel: three parallel passes.
  for (int k = -1; k <= 1; ++k) {
    std::vector<Vec2> shifted = pts;
    for (Vec2& p : shifted) p += Vec2(k * px, k * px) * 0.7;
    polyline(d, shifted, closed, c);
  }
  if (item.kind == ItemKind::obstacle)
    for (const Vec2& p : pts) d.point(p, 5.0f, c);
}

}  // namespace

void draw_edit_scene(DebugDraw& d, const EditorSession& session, const EditView& view, const ScenePalette& palette,
                     const EditPalette& edit) {
  const Scenario& s = session.scenario();
  const double px = view.metres_per_pixel;

  // Bounds (dashed) and obstacles.
  const Vec2 lo = s.bounds.min, hi = s.bounds.max;
  const Vec2 corners[4] = {lo, {hi.x(), lo.y()}, hi, {lo.x(), hi.y()}};
  for (int i = 0; i < 4; ++i) dashed(d, corners[i], corners[(i + 1) % 4], 8.0 * px, palette.bounds);
  draw_obstacles(d, s, palette);

  // Planned path when the goal is reachable.
  const ValidationReport& report = session.validation();
  if (view.show_path && report.path)
    for (std::size_t i = 1; i < report.path->points.size(); ++i)
      dashed(d, report.path->points[i - 1], report.path->points[i], 5.0 * px, edit.path);

  // Goal and its radius.
  d.circle(s.goal.position, s.goal.radius_m, Color{palette.goal.r, palette.goal.g, palette.goal.b, 0.18f},
           palette.goal);
  d.point(s.goal.position, 6.0f, palette.goal);

  // Recorded crowds (format 3): each replayed track as the window plays it, where it starts.
  for (const CrowdTracks& c : s.crowd_tracks) {
    if (!c.replay) continue;
    const Color track{palette.replayed.r, palette.replayed.g, palette.replayed.b, 0.35f};
    for (const ReplayTrack& t : *c.replay) {
      polyline(d, t.position, false, track);
      d.circle(t.position.front(), c.radius_m, track, palette.replayed);
    }
  }

  // People, their routes and waypoints.
  for (const PersonSpec& p : s.people) {
    if (!p.waypoints.empty()) {
      Vec2 from = p.start;
      for (const Vec2& w : p.waypoints) {
        dashed(d, from, w, 6.0 * px, edit.route);
        from = w;
      }
      if (p.loop && p.waypoints.size() >= 2) dashed(d, p.waypoints.back(), p.waypoints.front(), 3.0 * px, edit.route);
      for (const Vec2& w : p.waypoints) d.circle(w, 5.0 * px, edit.route, edit.route);
    }
    const Color fill{palette.person.r, palette.person.g, palette.person.b,
                     p.kind == PersonKind::static_person ? 0.45f : 0.85f};
    d.circle(p.start, p.radius_m, fill, palette.person);
    if (p.kind == PersonKind::free) d.circle(p.start, p.radius_m * 0.4, palette.background, palette.background);
  }

  // Partner and robot (with its heading).
  d.circle(s.partner.start, s.partner.radius_m, palette.partner, palette.partner);
  AgentState robot;
  robot.position = s.robot_start.position;
  robot.heading_rad = s.robot_start.heading_rad;
  draw_p3dx(d, robot, RobotSpec{}, palette.robot, palette.robot_outline);
  draw_arrow(d, robot.position, robot.position + 0.6 * unit_from_angle(robot.heading_rad), 2.0 * px,
             palette.robot_outline);

  // Problems, then the selection on top.
  for (const EditIssue& issue : report.issues)
    if (issue.item && item_exists(s, *issue.item)) outline_item(d, s, *issue.item, edit.problem, px);
  for (const ItemRef& item : session.selection) outline_item(d, s, item, edit.selection, px);

  // Snap grid dots around the cursor.
  const Vec2 c = session.cursor();
  if (view.show_snap_dots && view.cursor_inside && session.snap.enabled && session.snap.step_m / px >= 6.0) {
    const double step = session.snap.step_m;
    const int n = 6;
    for (int i = -n; i <= n; ++i)
      for (int j = -n; j <= n; ++j) d.point(c + Vec2(i * step, j * step), 2.0f, edit.snap_dot);
  }

  // The tool in progress.
  const ToolPreview pv = session.preview();
  if (!pv.polyline.empty()) {
    const bool polygon = session.tool() == Tool::polygon && pv.polyline.size() >= 3;
    if (polygon)
      d.polygon(pv.polyline.data(), static_cast<int>(pv.polyline.size()), edit.preview_fill, edit.preview);
    else
      polyline(d, pv.polyline, false, session.tool() == Tool::person ? edit.route : edit.preview);
    for (std::size_t i = 0; i + 1 < pv.polyline.size(); ++i) d.point(pv.polyline[i], 7.0f, edit.preview);
  }
  if (pv.rectangle) {
    const Vec2 a = pv.rectangle->first.cwiseMin(pv.rectangle->second),
               b = pv.rectangle->first.cwiseMax(pv.rectangle->second);
    const Vec2 r[4] = {a, {b.x(), a.y()}, b, {a.x(), b.y()}};
    d.polygon(r, 4, pv.selecting ? edit.box_select : edit.preview_fill, edit.preview);
  }
  if (pv.circle) d.circle(pv.circle->first, pv.circle->second, edit.preview_fill, edit.preview);
  if (pv.heading) draw_arrow(d, pv.heading->first, pv.heading->second, 2.5 * px, edit.preview);
  d.point(c, 6.0f, edit.preview);
}

}  // namespace sfgm::editor
