// End-to-end episodes on small scenarios: success, collision, timeout, determinism.
#include <gtest/gtest.h>

#include "core/episode.hpp"
#include "tests/support/scenarios.hpp"

namespace sfgm {
namespace {

TEST(Episode, EmptyCorridorEndsInSuccess) {
  const Scenario s = test::corridor();
  const Trajectory t = run_fixed_episode(s, 3, default_parameters());
  EXPECT_EQ(t.status, EpisodeStatus::success) << status_name(t.status);
  const Frame& last = t.frames.back();
  EXPECT_LE((last.robot.position - s.goal.position).norm(), s.goal.radius_m);
  EXPECT_LT(t.end_time_s, s.time_limit_s);
  for (const Frame& f : t.frames) EXPECT_TRUE(f.collisions.empty());
}

TEST(Episode, DrivenIntoAWallEndsWithARecordedCollision) {
  Scenario s = test::corridor();
  // A wall across the corridor between start and goal, and no static repulsion at all.
  s.obstacles.push_back(WallObstacle{{{8.0, 0.0}, {8.0, 4.0}}, false});
  SfgmParameters p = default_parameters();
  p.k_h = 0.0;
  const Trajectory t = run_fixed_episode(s, 3, p);
  ASSERT_EQ(t.status, EpisodeStatus::collision) << status_name(t.status);
  bool recorded = false;
  for (const Frame& f : t.frames)
    for (const CollisionEvent& e : f.collisions)
      recorded = recorded || (e.a.kind == BodyKind::robot && e.b.kind == BodyKind::obstacle && e.b.index == 2);
  EXPECT_TRUE(recorded);
  EXPECT_NEAR(t.frames.back().robot.position.x(), 8.0 - 0.2275, 0.1);
}

TEST(Episode, EndsAtTheTimeLimit) {
  Scenario s = test::corridor();
  s.time_limit_s = 2.0;
  const Trajectory t = run_fixed_episode(s, 3, default_parameters());
  EXPECT_EQ(t.status, EpisodeStatus::timeout);
  EXPECT_NEAR(t.end_time_s, 2.0, 1e-9);
  EXPECT_EQ(t.frames.size(), 21u);  // 20 decisions and the terminal frame
}

TEST(Episode, SameSeedGivesABitIdenticalTrajectory) {
  Scenario s = test::corridor();
  s.people.push_back(PersonSpec{"walker", PersonKind::route, {14.0, 1.0}, {{4.0, 3.0}, {14.0, 1.0}}, 1.0, true, 0.25});
  s.people.push_back(PersonSpec{"free", PersonKind::free, {10.0, 3.0}, {}, 1.1, false, 0.25});
  s.lrf.noise_stddev_m = 0.01;
  const std::uint64_t a = trajectory_hash(run_fixed_episode(s, 11, default_parameters()));
  const std::uint64_t b = trajectory_hash(run_fixed_episode(s, 11, default_parameters()));
  const std::uint64_t c = trajectory_hash(run_fixed_episode(s, 12, default_parameters()));
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
}

TEST(Episode, FramesCarryEveryRecordedValue) {
  const Scenario s = test::corridor();
  Episode e(s, 1);
  const Frame& f = e.step(default_parameters(), mid_levels());
  EXPECT_EQ(f.index, 0);
  EXPECT_EQ(f.scan.ranges_m.size(), 683u);
  EXPECT_EQ(f.levels, mid_levels());
  EXPECT_EQ(f.parameters, default_parameters());
  EXPECT_LT(f.state_index, kStateCount);
  EXPECT_GT(f.forces.F_g.norm(), 0.0);
  EXPECT_NE(f.reward.r_theta, 0.0);
  EXPECT_DOUBLE_EQ(e.world().time_s(), 0.1);
}

}  // namespace
}  // namespace sfgm
