// The key queue and a frame's presses (app/studio/core/key_queue, key_codes).
#include <gtest/gtest.h>

#include "app/studio/core/key_codes.hpp"
#include "app/studio/core/key_queue.hpp"

namespace sfgm::studio {
namespace {

TEST(KeyQueue, TakeReturnsThePressesInOrderAndEmpties) {
  KeyQueue q;
  for (int k : {key::right, key::right, key::left}) {
    KeyPress p;
    p.key = k;
    q.push(p);
  }
  const std::vector<KeyPress> presses = q.take();
  ASSERT_EQ(presses.size(), 3u);
  EXPECT_EQ(presses[2].key, key::left);
  EXPECT_TRUE(q.take().empty());
}

TEST(KeyQueue, PressedMatchesCtrlShiftAltAndRepeat) {
  FrameKeys keys;
  KeyPress ctrl_s;
  ctrl_s.key = key::a + ('S' - 'A');
  ctrl_s.ctrl = true;
  KeyPress repeat_right;
  repeat_right.key = key::right;
  repeat_right.repeat = true;
  KeyPress alt_f1;
  alt_f1.key = key::f1;
  alt_f1.alt = true;
  keys.presses = {ctrl_s, repeat_right, alt_f1};
  EXPECT_TRUE(keys.pressed(ctrl_s.key, true));
  EXPECT_FALSE(keys.pressed(ctrl_s.key, false));
  EXPECT_TRUE(keys.pressed_shift(ctrl_s.key, true, false));
  EXPECT_FALSE(keys.pressed_shift(ctrl_s.key, true, true));
  EXPECT_FALSE(keys.pressed(key::right));  // only a repeat
  EXPECT_TRUE(keys.pressed(key::right, false, true));
  EXPECT_FALSE(keys.pressed(key::f1));  // with Alt
}

TEST(KeyCodes, NamesMapToGlfwCodes) {
  EXPECT_EQ(key::code_of("A"), 65);
  EXPECT_EQ(key::code_of("Z"), 90);
  EXPECT_EQ(key::code_of("7"), 55);
  EXPECT_EQ(key::code_of("ESCAPE"), 256);
  EXPECT_EQ(key::code_of("RIGHT_BRACKET"), 93);
  EXPECT_FALSE(key::code_of("a").has_value());
  EXPECT_FALSE(key::code_of("F2").has_value());
}

}  // namespace
}  // namespace sfgm::studio
