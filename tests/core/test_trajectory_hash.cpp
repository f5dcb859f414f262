// trajectory_hash: FNV-1a's step over 64-bit words, each folded (w ^ w >> 32) first; two LRF
// ranges share a word, after their count (core/sim/trajectory.cpp). The values below were computed by hand from
// that definition (offset basis 0xcbf29ce484222325, prime 0x100000001b3), not by the code.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>

#include "core/sim/trajectory.hpp"

namespace sfgm {
namespace {

TEST(TrajectoryHash, AnEmptyTrajectoryHashesItsSeedFrameCountAndStatusAsWords) {
  Trajectory t;
  t.seed = 5;
  t.status = EpisodeStatus::success;  // 1
  // step(step(step(basis, 5), 0 frames), 1)
  EXPECT_EQ(trajectory_hash(t), 0xadfdac1853873813ull);
  t.seed = 0xfedcba9876543210ull;     // the fold mixes the high half in
  t.status = EpisodeStatus::timeout;  // 4
  EXPECT_EQ(trajectory_hash(t), 0xb7d5fd1d69714bc3ull);
}

Trajectory one_frame() {
  Trajectory t;
  t.seed = 1;
  Frame f;
  f.scan.ranges_m = {1.0f, 2.0f, 3.0f};  // a pair, then an odd one alone
  t.frames.push_back(f);
  return t;
}

TEST(TrajectoryHash, EveryRangeAndItsPlaceInAPairCount) {
  const std::uint64_t base = trajectory_hash(one_frame());
  Trajectory swapped = one_frame();
  std::swap(swapped.frames[0].scan.ranges_m[0], swapped.frames[0].scan.ranges_m[1]);
  EXPECT_NE(trajectory_hash(swapped), base);
  Trajectory last = one_frame();
  last.frames[0].scan.ranges_m[2] = std::nextafter(3.0f, 4.0f);  // the last bit of the odd one
  EXPECT_NE(trajectory_hash(last), base);
  Trajectory longer = one_frame();
  longer.frames[0].scan.ranges_m.push_back(0.0f);  // 3.0 and 0.0 in a word, as 3.0 alone: the count
  EXPECT_NE(trajectory_hash(longer), base);
}

TEST(TrajectoryHash, ASignBitChangesTheHashAndTwoDoNotCancel) {
  // A multiply carries bits upwards only: without the fold, the sign bits of two doubles would
  // reach only the hash's top bit and two flips would cancel.
  const std::uint64_t base = trajectory_hash(one_frame());
  Trajectory one = one_frame();
  one.frames[0].robot.heading_rad = -0.0;
  EXPECT_NE(trajectory_hash(one), base);
  Trajectory two = one;
  two.frames[0].partner.heading_rad = -0.0;
  EXPECT_NE(trajectory_hash(two), base);
  EXPECT_NE(trajectory_hash(two), trajectory_hash(one));
}

}  // namespace
}  // namespace sfgm
