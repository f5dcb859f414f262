// The guide's two rules beyond the paper (docs/MODEL.md): it waits where its partner would go
// out of sight, and it gives way before a corridor too narrow for two.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <random>
#include <vector>

#include "core/model/decision.hpp"
#include "core/model/parameters.hpp"
#include "core/sim/episode.hpp"
#include "core/sim/narrow_passages.hpp"
#include "core/sim/obstacle_geometry.hpp"
#include "core/sim/path_planner.hpp"
#include "core/sim/plan_cache.hpp"
#include "core/sim/sight_lines.hpp"
#include "core/sim/trajectory.hpp"

namespace sfgm {
namespace {

// A 14.45 m x 8.05 m hall cut into three 2.55 m lanes by two 0.2 m walls with 2.4 m gaps at
// alternate ends: start bottom left, goal top right, two U-turns between. The partner walks
// at most 0.43 m/s (the slow partner of the benchmark's hard cases).
Scenario u_turn_hall() {
  Scenario s;
  s.name = "u_turn_hall";
  s.bounds = {{0.0, 0.0}, {14.45, 8.05}};
  s.obstacles.push_back(WallObstacle{{{0.0, 0.0}, {14.45, 0.0}, {14.45, 8.05}, {0.0, 8.05}}, true});
  s.obstacles.push_back(BoxObstacle{{6.025, 2.65}, {6.025, 0.1}, 0.0});
  s.obstacles.push_back(BoxObstacle{{8.425, 5.4}, {6.025, 0.1}, 0.0});
  s.robot_start = {{2.2, 1.27}, 0.0};
  s.partner.start = {0.8, 1.27};
  s.partner.max_speed_mps = 0.43;
  s.goal.position = {12.95, 6.78};
  s.time_limit_s = 240.0;
  return s;
}

// Two rooms joined by a 1.3 m wide corridor from x = 8 to 16; the robot starts in the left
// room, the goal is in the right one, and a walker who does not give way comes through the
// corridor from the right (3 s late) to a point behind the robot's start.
Scenario corridor_meeting() {
  Scenario s;
  s.name = "corridor_meeting";
  s.bounds = {{0.0, 0.0}, {24.0, 10.0}};
  s.obstacles.push_back(WallObstacle{{{0.0, 0.0}, {24.0, 0.0}, {24.0, 10.0}, {0.0, 10.0}}, true});
  s.obstacles.push_back(BoxObstacle{{12.0, 2.175}, {4.0, 2.175}, 0.0});
  s.obstacles.push_back(BoxObstacle{{12.0, 7.825}, {4.0, 2.175}, 0.0});
  s.robot_start = {{3.0, 5.0}, 0.0};
  s.partner.start = {1.6, 5.0};
  s.goal.position = {21.0, 5.0};
  PersonSpec walker;
  walker.name = "w1";
  walker.kind = PersonKind::route;
  walker.start = {20.0, 5.0};
  walker.waypoints = {{6.0, 5.0}, {2.0, 8.0}};
  walker.speed_mps = 1.0;
  walker.start_delay_s = 3.0;
  walker.gives_way = false;
  s.people.push_back(walker);
  s.time_limit_s = 90.0;
  return s;
}

TEST(SightLines, AgreesWithTheObstaclesOwnLineOfSight) {
  // Random boxes, walls and circles in a 30 m square, random segments between points outside
  // them: the grid's answer is the plain test's, segment for segment.
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> at(0.0, 30.0), size(0.2, 3.0), turn(0.0, 180.0);
  Scenario s;
  s.bounds = {{0.0, 0.0}, {30.0, 30.0}};
  for (int i = 0; i < 5; ++i) {
    s.obstacles.push_back(BoxObstacle{{at(rng), at(rng)}, {size(rng), size(rng)}, turn(rng)});
    s.obstacles.push_back(WallObstacle{{{at(rng), at(rng)}, {at(rng), at(rng)}, {at(rng), at(rng)}}, false});
    s.obstacles.push_back(CircleObstacle{{at(rng), at(rng)}, size(rng)});
  }
  const SightLines sight(s.obstacles, s.bounds);
  auto outside = [&](const Vec2& p) {
    return std::none_of(s.obstacles.begin(), s.obstacles.end(),
                        [&](const Obstacle& o) { return obstacle_is_solid(o) && point_inside_obstacle(o, p); });
  };
  int tested = 0, blocked = 0;
  while (tested < 2000) {
    const Vec2 a(at(rng), at(rng)), b(at(rng), at(rng));
    if (!outside(a) || !outside(b)) continue;
    ++tested;
    const bool expected = line_of_sight(s.obstacles, a, b);
    blocked += expected ? 0 : 1;
    ASSERT_EQ(sight.clear(a, b), expected)
        << "from (" << a.x() << ", " << a.y() << ") to (" << b.x() << ", " << b.y() << ")";
  }
  EXPECT_GT(blocked, 150);  // both answers were asked for
  EXPECT_GT(tested - blocked, 150);
}

TEST(SightLines, TheCrossingIsTheFractionAlongTheFirstSegment) {
  // (0,0)-(4,0) meets the upright (1,-1)-(1,1) a quarter of the way along, and (4,-2)-(4,2)
  // at its very end; it misses the upright at x = 5 and never crosses the parallel y = 0 line.
  EXPECT_DOUBLE_EQ(segment_crossing({0.0, 0.0}, {4.0, 0.0}, {1.0, -1.0}, {1.0, 1.0}), 0.25);
  EXPECT_DOUBLE_EQ(segment_crossing({0.0, 0.0}, {4.0, 0.0}, {4.0, -2.0}, {4.0, 2.0}), 1.0);
  EXPECT_EQ(segment_crossing({0.0, 0.0}, {4.0, 0.0}, {5.0, -1.0}, {5.0, 1.0}), kNoCrossing);
  EXPECT_EQ(segment_crossing({0.0, 0.0}, {4.0, 0.0}, {1.0, 0.0}, {3.0, 0.0}), kNoCrossing);
  // Short of the upright's end: (0,0)-(4,0) against (2,0.5)-(2,3) does not cross.
  EXPECT_EQ(segment_crossing({0.0, 0.0}, {4.0, 0.0}, {2.0, 0.5}, {2.0, 3.0}), kNoCrossing);
}

TEST(SightLines, AFreeRayStopsAtTheFirstWall) {
  // Walls at x = 3 and x = 5 across the ray from the origin along +x: it stops at 3; along -x
  // it meets nothing within 2 m; a 2.5 m ray along +x stops short of both.
  Scenario s;
  s.bounds = {{-5.0, -5.0}, {10.0, 5.0}};
  s.obstacles.push_back(WallObstacle{{{5.0, -1.0}, {5.0, 1.0}}, false});
  s.obstacles.push_back(WallObstacle{{{3.0, -1.0}, {3.0, 1.0}}, false});
  const SightLines sight(s.obstacles, s.bounds);
  EXPECT_NEAR(sight.free_distance({0.0, 0.0}, {1.0, 0.0}, 8.0), 3.0, 1e-12);
  EXPECT_NEAR(sight.free_distance({0.0, 0.0}, {-1.0, 0.0}, 2.0), 2.0, 1e-12);
  EXPECT_NEAR(sight.free_distance({0.0, 0.0}, {1.0, 0.0}, 2.5), 2.5, 1e-12);
}

TEST(NarrowPassages, TheCorridorIsTheOneNarrowStretchOfThePath) {
  // The planned path runs along y = 5 from x = 3 to 21; the 1.3 m corridor covers x = 8..16,
  // so its stretch starts about 5 m and ends about 13 m along the path (samples every 0.1 m).
  const Scenario s = corridor_meeting();
  const std::optional<Path> path = plan_path(s, s.robot_start.position, s.goal.position);
  ASSERT_TRUE(path.has_value());
  const SightLines sight(s.obstacles, s.bounds);
  const NarrowPassages narrow(*path, sight, EpisodeConfig{}.pass_width_m);
  ASSERT_EQ(narrow.stretches().size(), 1u);
  EXPECT_NEAR(narrow.stretches()[0].from_m, 5.0, 0.15);
  EXPECT_NEAR(narrow.stretches()[0].to_m, 13.0, 0.15);
  EXPECT_TRUE(NarrowPassages(*path, sight, 1.2).stretches().empty());  // 1.3 m is wide for 1.2
  // The plan cache's shared layout is the same measurement, made once for the path.
  PlanCache cache;
  const auto shared = cache.narrow_passages(s, *path, EpisodeConfig{}.pass_width_m);
  ASSERT_EQ(shared->stretches.size(), 1u);
  EXPECT_EQ(shared->stretches[0].from_m, narrow.stretches()[0].from_m);
  EXPECT_EQ(shared->stretches[0].to_m, narrow.stretches()[0].to_m);
  EXPECT_EQ(cache.narrow_passages(s, *path, EpisodeConfig{}.pass_width_m), shared);
  EXPECT_NE(cache.narrow_passages(s, *path, 1.2), shared);
  EXPECT_EQ(cache.layouts_measured(), 2u);
  EXPECT_EQ(cache.sight_lines_built(), 1u);
}

// The walker's largest step back along his way (-x): how far he was pushed back.
double pushed_back_m(const Scenario& s, const EpisodeConfig& config, EpisodeStatus* status) {
  Episode episode(s, 11, config);
  const Decision mid = Decision::of_levels(mid_levels());
  double least_x = episode.world().person(0).position.x(), back = 0.0;
  while (!episode.done()) {
    episode.step(mid);
    const double x = episode.world().person(0).position.x();
    least_x = std::min(least_x, x);
    back = std::max(back, x - least_x);
  }
  *status = episode.status();
  return back;
}

TEST(GiveWayBeforeACorridor, TheRobotWaitsAsideInsteadOfHerdingTheWalkerBack) {
  // Without the rule the robot drives into the corridor and herds the walker, who does not
  // give way, back through it (several metres). With it, the robot waits beside the path
  // before the entrance, the walker comes out and passes, and the robot still gets there.
  EpisodeConfig off;
  off.pass_width_m = 0.0;
  EpisodeStatus status_off = EpisodeStatus::running, status_on = EpisodeStatus::running;
  const double herded_m = pushed_back_m(corridor_meeting(), off, &status_off);
  const double back_m = pushed_back_m(corridor_meeting(), EpisodeConfig{}, &status_on);
  EXPECT_GT(herded_m, 3.0);
  EXPECT_LT(back_m, 0.5);
  EXPECT_EQ(status_on, EpisodeStatus::success);
}

TEST(GiveWayBeforeACorridor, EpisodesSharingThePlanCacheGiveWayExactlyAsAlone) {
  // The sight lines and the narrow passages come from the shared cache; an episode's waits at
  // a passage are its own: the second episode on the cache waits as long as the first.
  EpisodeConfig shared;
  shared.plan_cache = std::make_shared<PlanCache>();
  const Decision mid = Decision::of_levels(mid_levels());
  auto run = [&](const EpisodeConfig& config, int* gave_way) {
    Episode episode(corridor_meeting(), 11, config);
    while (!episode.done()) {
      episode.step(mid);
      *gave_way += episode.observation().giving_way ? 1 : 0;
    }
    return trajectory_hash(episode.trajectory());
  };
  int alone_waits = 0, first_waits = 0, second_waits = 0;
  const std::uint64_t alone = run(EpisodeConfig{}, &alone_waits);
  EXPECT_EQ(run(shared, &first_waits), alone);
  EXPECT_EQ(run(shared, &second_waits), alone);
  EXPECT_GT(alone_waits, 0);
  EXPECT_EQ(first_waits, alone_waits);
  EXPECT_EQ(second_waits, alone_waits);
  EXPECT_EQ(shared.plan_cache->layouts_measured(), 1u);
}

TEST(WaitForSight, ASlowPartnerIsNotLostAtTheUTurns) {
  // Without the rule the robot rounds a wall's end, walks on down the next lane while the
  // partner (still in the lane before) is near in a straight line, and stops 4 m from him:
  // he must walk back round the end, and is more than 5 m away on the way (lost). With it,
  // the robot waits where he went out of sight until he comes round.
  EpisodeConfig off;
  off.partner_sight_wait_m = 0.0;
  const Decision mid = Decision::of_levels(mid_levels());
  int lost_off = 0, lost_on = 0, success_on = 0;
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    Episode without(u_turn_hall(), seed, off), with(u_turn_hall(), seed, EpisodeConfig{});
    while (!without.done()) without.step(mid);
    while (!with.done()) with.step(mid);
    lost_off += without.status() == EpisodeStatus::partner_lost ? 1 : 0;
    lost_on += with.status() == EpisodeStatus::partner_lost ? 1 : 0;
    success_on += with.status() == EpisodeStatus::success ? 1 : 0;
  }
  EXPECT_GE(lost_off, 3);
  EXPECT_EQ(lost_on, 0);
  EXPECT_GE(success_on, 5);
}

}  // namespace
}  // namespace sfgm
