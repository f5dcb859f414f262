// --input-script's reading and timing (app/studio/core/input_script): the steps a line gives,
// the refusals that name the line, and which step is due on which frame.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include "app/studio/core/input_script.hpp"
#include "app/studio/core/key_codes.hpp"

namespace sfgm::studio {
namespace {

using T = ScriptStep::Type;

std::filesystem::path write_script(const std::string& name, const std::string& text) {
  const std::filesystem::path path = std::filesystem::path(testing::TempDir()) / name;
  std::ofstream(path) << text;
  return path;
}

std::string load_error(const std::string& text) {
  try {
    InputScript::load(write_script("bad.script", text));
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

TEST(InputScript, LinesGiveTheirSteps) {
  const InputScript s =
      InputScript::load(write_script("steps.script",
                                     "# a comment\n\nclick 1 2\nkey S ctrl shift\ntap RIGHT 5\nmenu File Save as...\n"
                                     "drag 0 0 2 4\ntext hello world\n"));
  const auto& steps = s.steps();
  ASSERT_EQ(steps.size(), 3u + 2u + 1u + 1u + 6u + 1u);
  EXPECT_EQ(steps[0].type, T::move_world);
  EXPECT_EQ(steps[0].x, 1.0);
  EXPECT_EQ(steps[0].y, 2.0);
  EXPECT_EQ(steps[0].line, 3);
  EXPECT_EQ(steps[1].type, T::down);
  EXPECT_EQ(steps[2].type, T::up);
  EXPECT_EQ(steps[3].type, T::key_down);
  EXPECT_EQ(steps[3].key, key::a + ('S' - 'A'));
  EXPECT_TRUE(steps[3].ctrl);
  EXPECT_TRUE(steps[3].shift);
  EXPECT_EQ(steps[4].type, T::key_up);
  EXPECT_EQ(steps[5].type, T::key_tap);
  EXPECT_EQ(steps[5].key, key::right);
  EXPECT_EQ(steps[5].frames, 5);
  EXPECT_EQ(steps[6].type, T::menu_item);
  EXPECT_EQ(steps[6].text, "File/Save as...");
  // drag: to the start, press, halfway, the end twice, release.
  EXPECT_EQ(steps[9].type, T::move_world);
  EXPECT_EQ(steps[9].x, 1.0);
  EXPECT_EQ(steps[9].y, 2.0);
  EXPECT_EQ(steps[12].type, T::up);
  EXPECT_EQ(steps[13].type, T::text);
  EXPECT_EQ(steps[13].text, "hello world");
}

TEST(InputScript, RefusalsNameTheLine) {
  EXPECT_NE(load_error("wait 2\nclick 1\n").find("bad.script:2: cannot read 'click 1'"), std::string::npos);
  EXPECT_NE(load_error("key F7\n").find("bad.script:1: unknown key F7"), std::string::npos);
  EXPECT_NE(load_error("key A alt\n").find(":1: cannot read"), std::string::npos);
  EXPECT_NE(load_error("jump 3\n").find(":1: cannot read 'jump 3'"), std::string::npos);
  EXPECT_NE(load_error("menu File\n").find(":1: cannot read"), std::string::npos);
}

TEST(InputScript, WaitsAndSleepsHoldTheSteps) {
  InputScript s = InputScript::load(write_script("timing.script", "wait 2\nsleep 0.5\nquit\n"));
  Actions actions;
  ScriptConditions now;
  ASSERT_NE(s.advance(now, actions), nullptr);  // wait 2: taken now, holds the next two frames
  EXPECT_EQ(s.advance(now, actions), nullptr);
  EXPECT_EQ(s.advance(now, actions), nullptr);
  const ScriptStep* sleep = s.advance(now, actions);
  ASSERT_NE(sleep, nullptr);
  EXPECT_EQ(sleep->type, T::sleep);
  now.clock_s = 0.4;
  EXPECT_EQ(s.advance(now, actions), nullptr);
  EXPECT_FALSE(actions.quit);
  now.clock_s = 0.5;
  ASSERT_NE(s.advance(now, actions), nullptr);
  EXPECT_TRUE(actions.quit);
  EXPECT_TRUE(s.finished());
  EXPECT_EQ(s.advance(now, actions), nullptr);
}

TEST(InputScript, WaitStepsHoldUntilTheirCondition) {
  InputScript s = InputScript::load(write_script("wait.script", "wait_export\ninfo out.json\n"), 200.0);
  Actions actions;
  ScriptConditions now;
  now.exporting = true;
  EXPECT_EQ(s.advance(now, actions), nullptr);
  EXPECT_EQ(s.advance(now, actions), nullptr);
  now.exporting = false;
  ASSERT_NE(s.advance(now, actions), nullptr);  // wait_export passes
  EXPECT_FALSE(actions.write_info.has_value());
  ASSERT_NE(s.advance(now, actions), nullptr);
  EXPECT_EQ(actions.write_info.value_or(""), "out.json");
}

TEST(InputScript, AWaitPastItsLimitThrowsNamingTheLine) {
  InputScript s = InputScript::load(write_script("limit.script", "wait 0\nwait_training_end\n"), -1.0);
  Actions actions;
  ScriptConditions now;
  ASSERT_NE(s.advance(now, actions), nullptr);
  try {
    s.advance(now, actions);
    FAIL() << "no throw";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("limit.script:2: wait_training_end still waiting"), std::string::npos)
        << e.what();
  }
}

TEST(InputScript, TheMouseFollowsPixelMovesAndButtons) {
  InputScript s = InputScript::load(write_script("mouse.script", "click_px 30 40\n"));
  Actions actions;
  const ScriptConditions now;
  EXPECT_FALSE(s.mouse().scripted);
  s.advance(now, actions);
  EXPECT_TRUE(s.mouse().scripted);
  EXPECT_EQ(s.mouse().x, 30.0f);
  EXPECT_EQ(s.mouse().y, 40.0f);
  EXPECT_FALSE(s.mouse().down);
  s.advance(now, actions);
  EXPECT_TRUE(s.mouse().down);
  s.advance(now, actions);
  EXPECT_FALSE(s.mouse().down);
}

}  // namespace
}  // namespace sfgm::studio
