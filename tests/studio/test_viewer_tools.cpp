// The viewer's tools (app/studio/core): a click told from a drag and the agent it pins, the
// pinned agent's values, the ruler's measure, the typed frame jump, ghosts hidden by source.
#include <gtest/gtest.h>

#include "app/studio/core/agent_pin.hpp"
#include "app/studio/core/frame_jump.hpp"
#include "app/studio/core/ghost_runs.hpp"
#include "app/studio/core/ruler.hpp"
#include "core/draw/scene_draw.hpp"

namespace sfgm::studio {
namespace {

TEST(ViewportClick, AClickStaysWithinTheSlop) {
  ViewportClick c;
  EXPECT_FALSE(c.frame(true, false, true, 0.0));
  EXPECT_FALSE(c.frame(false, false, true, 3.0));
  EXPECT_TRUE(c.frame(false, true, true, 3.0));
  // Moved beyond the slop before the release: a drag.
  EXPECT_FALSE(c.frame(true, false, true, 0.0));
  EXPECT_FALSE(c.frame(false, false, true, kClickSlopPx + 0.5));
  EXPECT_FALSE(c.frame(false, true, true, 1.0));
  // Pressed over a panel: no click in the viewport.
  EXPECT_FALSE(c.frame(true, false, false, 0.0));
  EXPECT_FALSE(c.frame(false, true, true, 0.0));
}

Frame three_agents() {
  Frame f;
  f.robot.position = {0.0, 0.0};
  f.robot.radius_m = 0.25;
  f.partner.position = {-1.0, 0.0};
  f.people.resize(2);
  f.people[0].position = {2.0, 0.0};
  f.people[1].position = {4.0, 0.0};
  f.people[1].velocity = {0.6, 0.8};
  f.track_ids = {17};  // the last person is replayed
  return f;
}

TEST(AgentPin, PicksTheAgentUnderTheClickOrNone) {
  const Frame f = three_agents();
  EXPECT_EQ(pick_pin_agent(f, {0.1, 0.1}, 0.05)->kind, AgentPin::Kind::robot);
  EXPECT_EQ(pick_pin_agent(f, {-1.2, 0.0}, 0.05)->kind, AgentPin::Kind::partner);
  const auto person = pick_pin_agent(f, {3.8, 0.1}, 0.05);
  ASSERT_TRUE(person);
  EXPECT_EQ(person->kind, AgentPin::Kind::person);
  EXPECT_EQ(person->person, 1);
  EXPECT_FALSE(pick_pin_agent(f, {1.0, 1.0}, 0.05));  // empty floor
}

TEST(AgentPin, ValuesOfAReplayedPerson) {
  const Frame f = three_agents();
  Scenario s;
  s.people.resize(2);
  s.people[0].name = "Anna";
  const PinnedValues anna = pinned_values(f, s, {AgentPin::Kind::person, 0});
  EXPECT_EQ(anna.name, "Anna");
  EXPECT_FALSE(anna.track_id);
  const PinnedValues replayed = pinned_values(f, s, {AgentPin::Kind::person, 1});
  EXPECT_EQ(replayed.name, "person 2");
  ASSERT_TRUE(replayed.track_id);
  EXPECT_EQ(*replayed.track_id, 17);
  const nlohmann::json j = pinned_json(replayed, f, {AgentPin::Kind::person, 1});
  EXPECT_DOUBLE_EQ(j["speed_mps"].get<double>(), 1.0);
  EXPECT_EQ(j["track_id"], 17);
  EXPECT_FALSE(pinned_values(f, s, {AgentPin::Kind::person, 5}).present);
  EXPECT_EQ(pinned_values(f, s, {AgentPin::Kind::robot, 0}).forces.size(), sfgm::kForceTermCount);
}

TEST(Ruler, MeasuresADrag) {
  Ruler r;
  r.frame({0, 0}, true, true, true);  // off: nothing
  EXPECT_FALSE(r.measure());
  r.set_active(true);
  r.frame({1.0, 1.0}, true, true, true);
  r.frame({4.0, 5.0}, false, true, true);
  EXPECT_TRUE(r.dragging());
  r.frame({4.0, 5.0}, false, false, true);
  EXPECT_FALSE(r.dragging());
  ASSERT_TRUE(r.measure());
  EXPECT_DOUBLE_EQ(r.measure()->length_m(), 5.0);
  EXPECT_NEAR(r.measure()->angle_deg(), 53.130102, 1e-5);
  r.frame({9.0, 9.0}, false, false, true);  // moving without the button keeps the measure
  EXPECT_DOUBLE_EQ(r.measure()->length_m(), 5.0);
  EXPECT_EQ(ruler_json(r)["length_m"], 5.0);
  r.set_active(false);
  EXPECT_TRUE(ruler_json(r).is_null());
}

TEST(FrameJump, FramesAndTimes) {
  const std::vector<double> t = {0.0, 0.1, 0.2, 0.3, 0.4};
  EXPECT_EQ(resolve_jump("3", t).frame, 3u);
  EXPECT_EQ(resolve_jump(" 0 ", t).frame, 0u);
  EXPECT_EQ(resolve_jump("0.25s", t).frame, 3u);  // the first frame at or after 0.25 s
  EXPECT_EQ(resolve_jump("0.2 s", t).frame, 2u);
  EXPECT_EQ(resolve_jump("0.4S", t).frame, 4u);
  const JumpResult far = resolve_jump("5", t);
  EXPECT_FALSE(far.frame);
  EXPECT_EQ(far.message, "frame 5 is outside this episode (frames 0-4, 0-0.40 s)");
  EXPECT_FALSE(resolve_jump("0.5s", t).frame);
  EXPECT_FALSE(resolve_jump("-1", t).frame);
  EXPECT_FALSE(resolve_jump("2.5", t).frame);
  const JumpResult bad = resolve_jump("abc", t);
  EXPECT_FALSE(bad.frame);
  EXPECT_NE(bad.message.find("neither a frame number (123) nor a time (12.5s)"), std::string::npos);
  EXPECT_FALSE(resolve_jump("", t).frame);
  EXPECT_FALSE(resolve_jump("s", t).frame);
  EXPECT_FALSE(resolve_jump("3", {}).frame);
}

TEST(GhostRuns, HiddenBySource) {
  GhostRuns g;
  EXPECT_TRUE(g.shown(kGhostPolicy));
  g.set_shown(kGhostPolicy, false);
  EXPECT_FALSE(g.shown(kGhostPolicy));
  EXPECT_TRUE(g.shown(kGhostTuned));
  g.clear();  // kept across the ghosts' restarts
  EXPECT_FALSE(g.shown(kGhostPolicy));
  g.set_shown(kGhostPolicy, true);
  EXPECT_TRUE(g.shown(kGhostPolicy));
}

}  // namespace
}  // namespace sfgm::studio
