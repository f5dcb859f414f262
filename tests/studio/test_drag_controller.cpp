// Drag to perturb (app/studio/core/drag_controller): which agent a press takes, the hand it
// holds while the button is down, and a paused episode played meanwhile and paused again.
#include <gtest/gtest.h>

#include "app/studio/core/drag_controller.hpp"
#include "core/base/source_dir.hpp"
#include "core/io/scenario_io.hpp"

namespace sfgm::studio {
namespace {

TEST(DragController, PicksTheNearestAgentWithinReach) {
  Frame f;
  f.partner.position = {0.0, 0.0};
  f.people.resize(2);
  f.people[0].position = {1.0, 0.0};
  f.people[1].position = {0.3, 0.0};
  Scenario s;
  s.people.resize(2);
  s.people[1].name = "Anna";
  const auto near_partner = pick_drag_agent(f, s, {-0.1, 0.0}, 0.5);
  ASSERT_TRUE(near_partner);
  EXPECT_EQ(near_partner->agent, Hand::Agent::partner);
  EXPECT_EQ(near_partner->name, "partner");
  const auto anna = pick_drag_agent(f, s, {0.25, 0.0}, 0.5);
  ASSERT_TRUE(anna);
  EXPECT_EQ(anna->person, 1);
  EXPECT_EQ(anna->name, "Anna");
  const auto unnamed = pick_drag_agent(f, s, {1.1, 0.0}, 0.5);
  ASSERT_TRUE(unnamed);
  EXPECT_EQ(unnamed->name, "person 1");
  EXPECT_FALSE(pick_drag_agent(f, s, {5.0, 5.0}, 0.5));
}

TEST(DragController, HoldsWhileDownAndRestoresThePause) {
  const Scenario s = load_scenario(data_dir() / "scenarios" / "test_outdoor.json");
  LiveSimulation live(s, 5, fixed_mid_levels());
  StepController steps;  // paused
  DragController drag;
  const Vec2 person = live.frame(0).people[0].position;
  DragMouse mouse;
  mouse.world_m = person + Vec2(0.1, 0.0);
  mouse.down = mouse.clicked = mouse.in_viewport = true;
  mouse.pixels_per_m = 40.0;
  drag.frame(mouse, false, 0, live, steps);  // not the live head: nothing
  EXPECT_FALSE(drag.active());
  drag.frame(mouse, true, 0, live, steps);
  // Pressed on P1 but not moved yet: a click so far, the episode untouched.
  EXPECT_FALSE(drag.active());
  EXPECT_TRUE(steps.paused());
  EXPECT_FALSE(live.hand().has_value());
  mouse.clicked = false;
  mouse.moved_px = kClickSlopPx + 1.0;  // now a drag
  drag.frame(mouse, true, 0, live, steps);
  ASSERT_TRUE(drag.active());
  EXPECT_FALSE(drag.name().empty());
  EXPECT_FALSE(steps.paused());  // played while held
  ASSERT_TRUE(live.hand().has_value());
  EXPECT_EQ(live.hand()->person, 0);
  mouse.clicked = false;
  mouse.world_m = person + Vec2(1.0, 1.0);
  drag.frame(mouse, true, 0, live, steps);
  EXPECT_EQ(live.hand()->target_m, person + Vec2(1.0, 1.0));
  mouse.down = false;
  drag.frame(mouse, true, 0, live, steps);
  EXPECT_FALSE(drag.active());
  EXPECT_TRUE(drag.name().empty());
  EXPECT_FALSE(live.hand().has_value());
  EXPECT_TRUE(steps.paused());  // paused again on release
}

TEST(DragController, AClickInPlaceTakesNoAgent) {
  const Scenario s = load_scenario(data_dir() / "scenarios" / "test_outdoor.json");
  LiveSimulation live(s, 5, fixed_mid_levels());
  StepController steps;  // paused
  DragController drag;
  DragMouse mouse;
  mouse.world_m = live.frame(0).people[0].position;
  mouse.down = mouse.clicked = mouse.in_viewport = true;
  mouse.pixels_per_m = 40.0;
  drag.frame(mouse, true, 0, live, steps);
  mouse.clicked = false;
  mouse.moved_px = kClickSlopPx;  // within the slop
  drag.frame(mouse, true, 0, live, steps);
  mouse.down = false;  // released: a click
  drag.frame(mouse, true, 0, live, steps);
  EXPECT_FALSE(drag.active());
  EXPECT_TRUE(steps.paused());
  EXPECT_EQ(live.perturbed_steps(), 0u);
  EXPECT_FALSE(live.hand().has_value());
}

}  // namespace
}  // namespace sfgm::studio
