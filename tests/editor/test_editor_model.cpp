// Validation while editing, the JSON-pointer -> item mapping, templates, the undo stack's
// branch and limit, and the autosave file.
#include <gtest/gtest.h>

#include <filesystem>

#include "core/io/scenario_io.hpp"
#include "editor/autosave.hpp"
#include "editor/autosave_slot.hpp"
#include "editor/templates.hpp"
#include "editor/undo_stack.hpp"
#include "editor/validation.hpp"

namespace sfgm::editor {
namespace {

TEST(EditorTemplates, EveryTemplateIsValidAndReachable) {
  for (Template t : all_templates()) {
    const Scenario s = make_template(t);
    const ValidationReport r = validate_for_editing(s);
    EXPECT_TRUE(r.ok()) << template_name(t) << ": " << (r.issues.empty() ? "" : r.issues[0].message);
    EXPECT_TRUE(r.goal_reachable) << template_name(t);
  }
}

TEST(EditorTemplates, BlankTakesTheSizeOfTheScenarioOpenLast) {
  // 10.7 x 9.6 m from (1, 2), as test_outdoor's bounds shifted: the robot a quarter in, the goal
  // 15 % from the far side, at mid height; still valid and reachable.
  const Bounds last{{1.0, 2.0}, {11.7, 11.6}};
  const Scenario s = make_template(Template::blank, last);
  EXPECT_EQ(s.bounds.min, last.min);
  EXPECT_EQ(s.bounds.max, last.max);
  EXPECT_NEAR(s.robot_start.position.x(), 1.0 + 0.25 * 10.7, 1e-12);
  EXPECT_NEAR(s.robot_start.position.y(), 6.8, 1e-12);
  EXPECT_NEAR(s.goal.position.x(), 1.0 + 0.85 * 10.7, 1e-12);
  const ValidationReport r = validate_for_editing(s);
  EXPECT_TRUE(r.ok()) << (r.issues.empty() ? "" : r.issues[0].message);
  EXPECT_TRUE(r.goal_reachable);
  // The other templates keep their own size.
  EXPECT_EQ(make_template(Template::corridor, last).bounds.max, Vec2(20.0, 3.0));
}

TEST(EditorValidation, WallAcrossTheRoomMakesTheGoalUnreachable) {
  Scenario s = make_template(Template::empty_room);  // 10 x 8, start (2.5, 4), goal (8.5, 4)
  s.obstacles.emplace_back(WallObstacle{{{5, 0}, {5, 8}}, false});
  const ValidationReport r = validate_for_editing(s);
  EXPECT_FALSE(r.goal_reachable);
  ASSERT_FALSE(r.issues.empty());
  EXPECT_EQ(r.issues.back().location, "/goal/position");
  ASSERT_TRUE(r.issues.back().item);
  EXPECT_EQ(r.issues.back().item->kind, ItemKind::goal);
  // A 0.3 m gap is narrower than the robot (0.6 m across): still unreachable; 1.2 m is enough.
  s.obstacles.back() = WallObstacle{{{5, 0}, {5, 7.7}}, false};
  EXPECT_FALSE(validate_for_editing(s).goal_reachable);
  s.obstacles.back() = WallObstacle{{{5, 0}, {5, 6.8}}, false};
  EXPECT_TRUE(validate_for_editing(s).goal_reachable);
}

TEST(EditorValidation, ThePathGoesRoundAStandingPersonAndWarnsWhenHeClosesTheWay) {
  // A standing person on the straight line start -> goal: the path is planned round him as the
  // episode plans it (before, the editor's path ran through him and it said "No problems").
  Scenario s = make_template(Template::empty_room);  // start (2.5, 4), goal (8.5, 4)
  PersonSpec p;
  p.name = "standing";
  p.kind = PersonKind::static_person;
  p.start = {5.5, 4.0};
  s.people.push_back(p);
  ValidationReport r = validate_for_editing(s);
  ASSERT_TRUE(r.path);
  EXPECT_GT(r.path->length_m(), 6.05);
  EXPECT_TRUE(r.people_on_path.empty());
  EXPECT_TRUE(r.warnings.empty());
  // A wall across the room with one gap, and him in the gap: the only way runs through him.
  s.obstacles.emplace_back(WallObstacle{{{5.5, 0}, {5.5, 3.4}}, false});
  s.obstacles.emplace_back(WallObstacle{{{5.5, 4.6}, {5.5, 8}}, false});
  r = validate_for_editing(s);
  EXPECT_TRUE(r.ok());  // `sfgm validate` accepts it
  ASSERT_TRUE(r.path);
  ASSERT_EQ(r.people_on_path, std::vector<std::size_t>{0});
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_EQ(r.warnings[0].location, "/people/0");
  EXPECT_NE(r.warnings[0].message.find("standing stands on the robot's only way"), std::string::npos);
}

TEST(EditorValidation, StartInsideObstacleAndRouteThroughWallAndOverlappingPeopleAreFlagged) {
  Scenario s = make_template(Template::empty_room);
  s.obstacles.emplace_back(CircleObstacle{{2.5, 4.0}, 0.5});  // on the robot start: index 4
  PersonSpec a;
  a.name = "a";
  a.kind = PersonKind::route;
  a.start = {3, 6};
  a.waypoints = {{3, 9.5}};  // leaves the room through the top wall
  PersonSpec b;
  b.name = "b";
  b.start = {3.3, 6};  // overlaps a
  s.people = {a, b};
  const ValidationReport r = validate_for_editing(s);
  bool robot = false, route = false, overlap = false;
  for (const EditIssue& i : r.issues) {
    if (i.item && i.item->kind == ItemKind::robot) robot = true;
    if (i.location == "/people/0/waypoints/0") route = true;
    if (i.location == "/people/1/start" && i.item && i.item->kind == ItemKind::person && i.item->index == 1)
      overlap = true;
  }
  EXPECT_TRUE(robot);
  EXPECT_TRUE(route);
  EXPECT_TRUE(overlap);
  // The same validator as `sfgm validate`: every check_scenario issue is in the list, at its
  // pointer and with its message.
  const std::vector<ScenarioIssue> checked = check_scenario(s, "x");
  ASSERT_FALSE(checked.empty());
  for (const ScenarioIssue& c : checked) {
    bool listed = false;
    for (const EditIssue& i : r.issues) listed = listed || (i.location == c.pointer && i.message == c.message);
    EXPECT_TRUE(listed) << c.str();
  }
}

TEST(EditorValidation, PointersMapToItems) {
  EXPECT_EQ(*item_at_pointer("/obstacles/3"), (ItemRef{ItemKind::obstacle, 3, 0}));
  EXPECT_EQ(*item_at_pointer("/people/2/waypoints/1"), (ItemRef{ItemKind::waypoint, 2, 1}));
  EXPECT_EQ(*item_at_pointer("/people/2/speed_mps"), (ItemRef{ItemKind::person, 2, 0}));
  EXPECT_EQ(item_at_pointer("/robot/start")->kind, ItemKind::robot);
  EXPECT_FALSE(item_at_pointer("/time_limit_s"));
  EXPECT_FALSE(item_at_pointer("/obstacles/x"));
}

TEST(EditorUndoStack, CommitAfterUndoDropsTheRedoBranchAndTheLimitHolds) {
  Scenario s;
  UndoStack u(3);
  u.reset(s);
  EXPECT_FALSE(u.commit(s));  // nothing changed
  s.seed = 2;
  EXPECT_TRUE(u.commit(s));
  s.seed = 3;
  u.commit(s);
  EXPECT_EQ(u.undo().seed, 2u);
  s.seed = 4;
  u.commit(s);
  EXPECT_FALSE(u.can_redo());
  EXPECT_EQ(u.undo().seed, 2u);
  EXPECT_EQ(u.undo().seed, 1u);
  s.seed = 5;
  u.commit(s);
  s.seed = 6;
  u.commit(s);
  s.seed = 7;
  u.commit(s);
  EXPECT_EQ(u.size(), 3u);  // the oldest fell off
  u.undo();
  EXPECT_EQ(u.undo().seed, 5u);
  EXPECT_FALSE(u.can_undo());
}

TEST(EditorAutosave, WritesAfterThePeriodOnlyWhenDirtyAndFindsItBack) {
  const std::filesystem::path file = std::filesystem::path(::testing::TempDir()) / "sfgm-editor-test" / "autosave.json";
  std::filesystem::remove(file);
  Autosave a(file, 60.0);
  Scenario s = make_template(Template::corridor);
  s.obstacles.emplace_back(CircleObstacle{{1.5, 1.5}, 0.4});  // on the robot: a working copy may be invalid
  EXPECT_FALSE(a.tick(0.0, true, s, "/x/corridor.json"));
  EXPECT_FALSE(a.tick(59.0, true, s, "/x/corridor.json"));
  EXPECT_FALSE(a.tick(61.0, false, s, "/x/corridor.json"));  // nothing unsaved
  EXPECT_FALSE(std::filesystem::exists(file));
  EXPECT_TRUE(a.tick(61.0, true, s, "/x/corridor.json"));
  ASSERT_TRUE(std::filesystem::exists(file));
  const auto found = Autosave::find(file);
  ASSERT_TRUE(found);
  EXPECT_EQ(found->original_path, "/x/corridor.json");
  EXPECT_TRUE(same_scenario(found->scenario, s));
  a.remove();
  EXPECT_FALSE(Autosave::find(file));
}

TEST(EditorAutosave, TwoStudiosTakeTwoSlotsAndAFreedSlotIsTakenAgain) {
  const std::filesystem::path dir = std::filesystem::path(::testing::TempDir()) / "sfgm-editor-slots";
  std::filesystem::remove_all(dir);
  {
    AutosaveSlot first(dir);
    ASSERT_TRUE(first.locked());
    EXPECT_EQ(first.file(), dir / "autosave.json");
    {
      AutosaveSlot second(dir);  // another studio while the first runs
      ASSERT_TRUE(second.locked());
      EXPECT_EQ(second.file(), dir / "autosave-2.json");
    }
    AutosaveSlot third(dir);  // the second one ended (or crashed): its slot is free again
    EXPECT_EQ(third.file(), dir / "autosave-2.json");
  }
  AutosaveSlot after(dir);  // every studio gone: the first slot, where a crashed one's copy waits
  EXPECT_EQ(after.file(), dir / "autosave.json");
}

}  // namespace
}  // namespace sfgm::editor
