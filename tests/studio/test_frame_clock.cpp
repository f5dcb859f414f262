// The studio's clock (app/studio/core/frame_clock.hpp): a fixed step ignores how long the frames took,
// the wall clock follows them.
#include <gtest/gtest.h>

#include "app/studio/core/frame_clock.hpp"

namespace sfgm::studio {
namespace {

TEST(FrameClock, FixedStepAdvancesTheSameWhateverTheFramesTook) {
  FrameClock fast(1.0 / 60.0), loaded(1.0 / 60.0);
  for (int i = 0; i < 120; ++i) {
    EXPECT_EQ(fast.advance(0.002), 1.0 / 60.0);
    EXPECT_EQ(loaded.advance(0.4), 1.0 / 60.0);  // a frame of a loaded machine
  }
  EXPECT_TRUE(fast.fixed());
  EXPECT_EQ(fast.now_s(), loaded.now_s());
  EXPECT_NEAR(fast.now_s(), 2.0, 1e-9);
}

TEST(FrameClock, WallClockFollowsTheFrames) {
  FrameClock wall(0.0);
  EXPECT_FALSE(wall.fixed());
  EXPECT_EQ(wall.advance(0.0), 0.0);  // the first frame
  EXPECT_EQ(wall.advance(0.25), 0.25);
  EXPECT_EQ(wall.advance(-1.0), 0.0);  // never backwards
  EXPECT_EQ(wall.now_s(), 0.25);
}

}  // namespace
}  // namespace sfgm::studio
