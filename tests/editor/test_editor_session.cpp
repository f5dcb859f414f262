// The editing model: tools driven by pointer events in metres, snapping, undo/redo
// snapshots, the dirty state, selection, nudging and rotating, erasing.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <variant>

#include "core/io/scenario_io.hpp"
#include "editor/editor_session.hpp"
#include "editor/templates.hpp"

namespace sfgm::editor {
namespace {

EditorSession room() {
  EditorSession s;
  s.open(make_template(Template::empty_room), "room.json");
  return s;
}

void click(EditorSession& s, Vec2 p, Modifiers m = {}) {
  s.pointer_down(p, m, 0.1);
  s.pointer_up(p);
}

void drag(EditorSession& s, Vec2 a, Vec2 b, Modifiers m = {}) {
  s.pointer_down(a, m, 0.1);
  s.pointer_move(0.5 * (a + b));
  s.pointer_move(b);
  s.pointer_up(b);
}

TEST(EditorSession, RectangleFromADragIsSnappedToTheGrid) {
  EditorSession s = room();
  const std::size_t before = s.scenario().obstacles.size();
  s.set_tool(Tool::rectangle);
  drag(s, {3.04, 1.02}, {4.97, 2.04});  // snaps to (3, 1) - (5, 2)
  ASSERT_EQ(s.scenario().obstacles.size(), before + 1);
  const auto& box = std::get<BoxObstacle>(s.scenario().obstacles.back());
  EXPECT_DOUBLE_EQ(box.center.x(), 4.0);
  EXPECT_DOUBLE_EQ(box.center.y(), 1.5);
  EXPECT_DOUBLE_EQ(box.half_extents_m.x(), 1.0);
  EXPECT_DOUBLE_EQ(box.half_extents_m.y(), 0.5);
  EXPECT_TRUE(s.dirty());
  ASSERT_EQ(s.selection.size(), 1u);
  EXPECT_EQ(s.selection[0].kind, ItemKind::obstacle);
}

TEST(EditorSession, DragIsOneUndoStepNotOnePerMouseMove) {
  EditorSession s = room();
  s.set_tool(Tool::rectangle);
  drag(s, {3, 1}, {5, 2});
  s.set_tool(Tool::select);
  // Move the rectangle by (+1, +2) through many mouse moves.
  s.pointer_down({4, 1.5}, {}, 0.1);
  for (int i = 1; i <= 10; ++i) s.pointer_move({4 + 0.1 * i, 1.5 + 0.2 * i});
  s.pointer_up({5, 3.5});
  const auto& moved = std::get<BoxObstacle>(s.scenario().obstacles.back());
  EXPECT_NEAR(moved.center.x(), 5.0, 1e-9);
  EXPECT_NEAR(moved.center.y(), 3.5, 1e-9);
  ASSERT_TRUE(s.undo());  // one undo takes the whole move back
  const auto& back = std::get<BoxObstacle>(s.scenario().obstacles.back());
  EXPECT_NEAR(back.center.x(), 4.0, 1e-9);
  EXPECT_NEAR(back.center.y(), 1.5, 1e-9);
  ASSERT_TRUE(s.undo());  // and the next one the rectangle
  EXPECT_EQ(s.scenario().obstacles.size(), 4u);
  EXPECT_FALSE(s.dirty());  // back at what the file holds
  EXPECT_FALSE(s.can_undo());
  ASSERT_TRUE(s.redo());
  ASSERT_TRUE(s.redo());
  EXPECT_NEAR(std::get<BoxObstacle>(s.scenario().obstacles.back()).center.x(), 5.0, 1e-9);
  EXPECT_FALSE(s.can_redo());
}

TEST(EditorSession, PolygonClosesOnEnterAndDoubleClickAddsNoDuplicateVertex) {
  EditorSession s = room();
  s.set_tool(Tool::polygon);
  click(s, {6, 5});
  click(s, {7, 5});
  click(s, {7, 6.5});
  s.pointer_down({7, 6.5}, {}, 0.1);  // second press of a double click
  s.double_click({7, 6.5});
  s.pointer_up({7, 6.5});
  const auto& poly = std::get<PolygonObstacle>(s.scenario().obstacles.back());
  ASSERT_EQ(poly.vertices.size(), 3u);
  EXPECT_EQ(poly.vertices[2], Vec2(7, 6.5));
  EXPECT_FALSE(s.busy());
}

TEST(EditorSession, ClickingTheFirstVertexClosesAPolygon) {
  EditorSession s = room();
  s.set_tool(Tool::polygon);
  for (Vec2 p : {Vec2(2, 5), Vec2(3, 5), Vec2(3, 6), Vec2(2, 6), Vec2(2.05, 5.02)}) click(s, p);
  EXPECT_EQ(std::get<PolygonObstacle>(s.scenario().obstacles.back()).vertices.size(), 4u);
}

TEST(EditorSession, EscapeDropsAShapeInProgress) {
  EditorSession s = room();
  s.set_tool(Tool::wall);
  click(s, {2, 5});
  click(s, {3, 5});
  s.cancel();
  s.finish();
  EXPECT_EQ(s.scenario().obstacles.size(), 4u);
  EXPECT_FALSE(s.dirty());
}

TEST(EditorSession, WallPolylineAndCircle) {
  EditorSession s = room();
  s.set_tool(Tool::wall);
  click(s, {2, 6});
  click(s, {4, 6});
  click(s, {4, 7});
  s.finish();
  const auto& wall = std::get<WallObstacle>(s.scenario().obstacles.back());
  EXPECT_EQ(wall.points.size(), 3u);
  EXPECT_FALSE(wall.closed);
  s.set_tool(Tool::circle);
  drag(s, {6, 2}, {6.5, 2});
  const auto& c = std::get<CircleObstacle>(s.scenario().obstacles.back());
  EXPECT_EQ(c.center, Vec2(6, 2));
  EXPECT_DOUBLE_EQ(c.radius_m, 0.5);
}

TEST(EditorSession, RoutePersonFromClicks) {
  EditorSession s = room();
  s.set_tool(Tool::person);
  s.person_kind = PersonKind::route;
  s.person_speed_mps = 0.8;
  click(s, {2, 6});
  click(s, {5, 7.2});
  click(s, {8, 7.2});
  s.finish();
  ASSERT_EQ(s.scenario().people.size(), 1u);
  const PersonSpec& p = s.scenario().people[0];
  EXPECT_EQ(p.kind, PersonKind::route);
  EXPECT_EQ(p.start, Vec2(2, 6));
  ASSERT_EQ(p.waypoints.size(), 2u);
  EXPECT_EQ(p.waypoints[1], Vec2(8, 7.2));
  EXPECT_TRUE(p.loop);
  EXPECT_DOUBLE_EQ(p.speed_mps, 0.8);
  EXPECT_TRUE(s.validation().ok()) << s.validation().issues.front().message;
}

TEST(EditorSession, OneWaypointLoopWalksBackAndForth) {
  // The loop ticked with one waypoint was dropped without a word; it is kept, the way back to
  // the start written as the second waypoint (the simulation closes a loop to waypoint 0).
  EditorSession s = room();
  s.set_tool(Tool::person);
  s.person_kind = PersonKind::route;
  s.person_loop = true;
  click(s, {2, 6});
  click(s, {6, 6});
  s.finish();
  ASSERT_EQ(s.scenario().people.size(), 1u);
  const PersonSpec& p = s.scenario().people[0];
  EXPECT_TRUE(p.loop);
  ASSERT_EQ(p.waypoints.size(), 2u);
  EXPECT_EQ(p.waypoints[0], Vec2(6, 6));
  EXPECT_EQ(p.waypoints[1], Vec2(2, 6));
  EXPECT_TRUE(s.validation().ok()) << s.validation().issues.front().message;
}

TEST(EditorSession, AgentsAreNotPlacedOutsideTheBounds) {
  // The room is 10 x 8 m: a person, the goal or the robot start at y = -0.8 is refused, and
  // the refusal says why; inside, the same tool places as usual.
  EditorSession s = room();
  s.set_tool(Tool::person);
  s.person_kind = PersonKind::static_person;
  click(s, {5, -0.8});
  EXPECT_TRUE(s.scenario().people.empty());
  EXPECT_NE(s.refusal().find("outside the bounds"), std::string::npos);
  s.set_tool(Tool::goal);
  const Vec2 goal = s.scenario().goal.position;
  click(s, {11, 4});
  EXPECT_EQ(s.scenario().goal.position, goal);
  s.set_tool(Tool::person);
  click(s, {5, 6});
  EXPECT_EQ(s.scenario().people.size(), 1u);
  EXPECT_TRUE(s.refusal().empty());
}

TEST(EditorSession, FreePersonIsPlacedWithOneClick) {
  EditorSession s = room();
  s.set_tool(Tool::person);
  s.person_kind = PersonKind::free;
  click(s, {5, 6});
  ASSERT_EQ(s.scenario().people.size(), 1u);
  EXPECT_EQ(s.scenario().people[0].kind, PersonKind::free);
  EXPECT_EQ(s.scenario().people[0].start, Vec2(5, 6));
  EXPECT_TRUE(s.scenario().people[0].waypoints.empty());
  EXPECT_FALSE(s.busy());  // placed: no second click awaited
}

TEST(EditorSession, RobotDragSetsTheHeading) {
  EditorSession s = room();
  s.set_tool(Tool::robot);
  drag(s, {2, 2}, {2, 3});
  EXPECT_EQ(s.scenario().robot_start.position, Vec2(2, 2));
  EXPECT_NEAR(s.scenario().robot_start.heading_rad, kPi / 2, 1e-12);
  s.set_tool(Tool::goal);
  drag(s, {8, 6}, {8.7, 6});
  EXPECT_EQ(s.scenario().goal.position, Vec2(8, 6));
  EXPECT_NEAR(s.scenario().goal.radius_m, 0.7, 1e-12);
}

TEST(EditorSession, BoxSelectNudgeRotateAndErase) {
  EditorSession s = room();
  s.set_tool(Tool::rectangle);
  drag(s, {3, 1}, {5, 2});
  s.set_tool(Tool::select);
  drag(s, {2.5, 0.5}, {5.5, 2.5});  // empty space: box selection, just the rectangle
  ASSERT_EQ(s.selection.size(), 1u);
  s.nudge({0.1, 0});
  EXPECT_NEAR(std::get<BoxObstacle>(s.scenario().obstacles.back()).center.x(), 4.1, 1e-12);
  s.rotate_selection(kPi / 2);
  const auto& box = std::get<BoxObstacle>(s.scenario().obstacles.back());
  EXPECT_NEAR(box.angle_rad, kPi / 2, 1e-12);
  EXPECT_NEAR(box.center.x(), 4.1, 1e-12);  // about its own centre
  s.erase_selection();
  EXPECT_EQ(s.scenario().obstacles.size(), 4u);
  EXPECT_TRUE(s.selection.empty());
  s.undo();
  EXPECT_EQ(s.scenario().obstacles.size(), 5u);
}

TEST(EditorSession, EraserDragErasesOnceAsOneStep) {
  EditorSession s = room();
  s.set_tool(Tool::eraser);
  drag(s, {5, 0}, {5, 0});  // on the bottom wall
  EXPECT_EQ(s.scenario().obstacles.size(), 3u);
  s.undo();
  EXPECT_EQ(s.scenario().obstacles.size(), 4u);
}

TEST(EditorSession, SavedStateIsNotDirtyAndTheSavedFileValidates) {
  EditorSession s = room();
  s.set_tool(Tool::circle);
  drag(s, {6, 2}, {6.4, 2});
  EXPECT_TRUE(s.dirty());
  const std::string file = ::testing::TempDir() + "editor_saved.json";
  save_scenario(s.scenario(), file);
  s.mark_saved(file);
  EXPECT_FALSE(s.dirty());
  const Scenario back = load_scenario(file);  // throws on any problem
  EXPECT_TRUE(same_scenario(back, s.scenario()));
  s.undo();
  EXPECT_TRUE(s.dirty());
}

TEST(EditorSession, SnappedSumsSaveAsShortDecimals) {
  EditorSession s = room();
  s.set_tool(Tool::rectangle);
  drag(s, {6.7, 1.2}, {8.2, 1.9});  // centre 7.45, 1.55 in decimal; the sums in binary are off by 1 ulp
  const auto& box = std::get<BoxObstacle>(s.scenario().obstacles.back());
  EXPECT_EQ(box.center.x(), 7.45);
  EXPECT_EQ(box.center.y(), 1.55);
  EXPECT_EQ(box.half_extents_m.x(), 0.75);
  EXPECT_EQ(box.half_extents_m.y(), 0.35);
}

TEST(EditorSession, SnapOffKeepsExactCoordinates) {
  EditorSession s = room();
  s.snap.enabled = false;
  s.set_tool(Tool::circle);
  drag(s, {6.123, 2.456}, {6.623, 2.456});
  const auto& c = std::get<CircleObstacle>(s.scenario().obstacles.back());
  EXPECT_DOUBLE_EQ(c.center.x(), 6.123);
  EXPECT_NEAR(c.radius_m, 0.5, 1e-12);
}

// A drag due east with a pixel of slack below the line: the heading snaps to exactly 0
// (before: -0.60 deg), and the file never says -0.
TEST(EditorSession, RobotDraggedDueEastWithSnapHasHeadingExactlyZero) {
  EditorSession s = room();
  s.set_tool(Tool::robot);
  drag(s, {3.0, 4.0}, {4.0, 3.99});
  EXPECT_EQ(s.scenario().robot_start.heading_rad, 0.0);
  EXPECT_FALSE(std::signbit(s.scenario().robot_start.heading_rad));
  drag(s, {3.0, 4.0}, {3.0, 5.0});  // due north: 90 deg
  EXPECT_NEAR(s.scenario().robot_start.heading_rad, kPi / 2.0, 1e-12);
  s.snap.enabled = false;
  drag(s, {3.0, 4.0}, {4.0, 3.99});  // without snap the drag's own angle
  EXPECT_NEAR(s.scenario().robot_start.heading_rad, std::atan2(-0.01, 1.0), 1e-12);
}

// The partner New put behind the robot follows the robot tool; one the user placed does not.
TEST(EditorSession, TemplatePartnerFollowsTheRobotUntilPlaced) {
  EditorSession s = room();
  s.set_tool(Tool::robot);
  drag(s, {4.0, 3.0}, {4.0, 4.0});  // at (4, 3) facing north
  EXPECT_NEAR((s.scenario().partner.start - Vec2(4.0, 1.2)).norm(), 0.0, 1e-9);
  s.set_tool(Tool::partner);
  click(s, {6.0, 6.0});
  s.set_tool(Tool::robot);
  drag(s, {3.0, 3.0}, {4.0, 3.0});
  EXPECT_NEAR((s.scenario().partner.start - Vec2(6.0, 6.0)).norm(), 0.0, 1e-9);
}

TEST(EditorSession, NegativeZeroIsNeverSaved) {
  Scenario sc = make_template(Template::blank);
  sc.robot_start.heading_rad = -0.0;
  sc.goal.position = Vec2(-0.0, 4.0);
  const std::string text = scenario_to_json(sc).dump();
  EXPECT_EQ(text.find("-0.0"), std::string::npos) << text;
  EXPECT_EQ(text.find(":-0,"), std::string::npos) << text;
}

// New from a template: the layout only. No template text in the description, the shipped
// scenarios' LRF noise (not zero), the partner 1.8 m behind the robot wherever it starts.
TEST(EditorTemplates, NewScenarioTakesNoTemplateTextAndSensesLikeTheShippedOnes) {
  for (Template t : all_templates()) {
    const Scenario s = make_template(t);
    EXPECT_EQ(s.name, "untitled") << template_name(t);
    EXPECT_TRUE(s.description.empty()) << template_name(t);
    EXPECT_DOUBLE_EQ(s.lrf.noise_stddev_m, 0.01) << template_name(t);
    const Vec2 behind = s.robot_start.position - 1.8 * unit_from_angle(s.robot_start.heading_rad);
    EXPECT_NEAR((s.partner.start - behind).norm(), 0.0, 1e-12) << template_name(t);
  }
  const Scenario blank = make_template(Template::blank);
  EXPECT_TRUE(blank.obstacles.empty());
  EXPECT_TRUE(blank.people.empty());
  EXPECT_EQ(all_templates().front(), Template::blank);
}

}  // namespace
}  // namespace sfgm::editor
