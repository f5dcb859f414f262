// The scenario checks' spatial index gives the answers of testing every obstacle,
// and its work grows with what lies near a query, not with every edge in the scenario.
#include <gtest/gtest.h>

#include <random>

#include "core/io/obstacle_index.hpp"
#include "core/io/segment_geometry.hpp"
#include "core/sim/obstacle_geometry.hpp"

namespace sfgm::scenario_detail {
namespace {

std::optional<std::size_t> brute_point(const std::vector<Obstacle>& obstacles, const Vec2& p, double r) {
  for (std::size_t i = 0; i < obstacles.size(); ++i)
    if (point_inside_obstacle(obstacles[i], p) || distance_to_obstacle(obstacles[i], p) < r) return i;
  return std::nullopt;
}

std::optional<std::size_t> brute_segment(const std::vector<Obstacle>& obstacles, const Vec2& a, const Vec2& b,
                                         double r) {
  for (std::size_t i = 0; i < obstacles.size(); ++i)
    if (segment_obstacle_distance(obstacles[i], a, b) < r) return i;
  return std::nullopt;
}

std::vector<Obstacle> random_obstacles(std::mt19937_64& engine, double side) {
  std::uniform_real_distribution<double> at(0.0, side), step(-3.0, 3.0), size(0.05, 2.0);
  std::vector<Obstacle> out;
  for (int i = 0; i < 40; ++i) {
    const Vec2 c(at(engine), at(engine));
    switch (i % 4) {
      case 0: {
        WallObstacle w;
        w.points.push_back(c);
        for (int k = 0; k < 6; ++k) w.points.push_back(w.points.back() + Vec2(step(engine), step(engine)));
        w.closed = i % 8 == 0;
        out.push_back(w);
        break;
      }
      case 1:
        out.push_back(BoxObstacle{c, {size(engine), size(engine)}, step(engine)});
        break;
      case 2: {
        const double r = size(engine);
        out.push_back(
            PolygonObstacle{{c, c + Vec2(r, 0.0), c + Vec2(r, r), c + Vec2(0.3 * r, 0.4 * r), c + Vec2(0.0, r)}});
        break;
      }
      default:
        out.push_back(CircleObstacle{c, size(engine)});
    }
  }
  return out;
}

TEST(ObstacleIndex, AnswersAsTestingEveryObstacleDoes) {
  std::mt19937_64 engine(5);
  int near = 0, segments = 0;
  for (const double side : {10.0, 60.0, 900.0}) {
    SCOPED_TRACE(side);
    const std::vector<Obstacle> obstacles = random_obstacles(engine, side);
    ObstacleIndex index(obstacles, std::vector<bool>(obstacles.size(), true), 1.0);
    std::uniform_real_distribution<double> at(-1.0, side + 1.0), radius(0.05, 1.0), step(-20.0, 20.0);
    for (int k = 0; k < 3000; ++k) {
      const Vec2 p(at(engine), at(engine));
      const double r = radius(engine);
      const auto expected = brute_point(obstacles, p, r);
      ASSERT_EQ(index.first_near_point(p, r), expected) << p.transpose() << " r " << r;
      near += expected.has_value();
      const Vec2 q = k % 3 == 0 ? Vec2(at(engine), at(engine)) : Vec2(p + Vec2(step(engine), step(engine)));
      if (brute_point(obstacles, p, 0.0) || brute_point(obstacles, q, 0.0)) continue;  // ends inside a solid
      ++segments;
      const auto found = index.first_near_segment(p, q, r);
      ASSERT_EQ(found.has_value(), brute_segment(obstacles, p, q, r).has_value())
          << p.transpose() << " -> " << q.transpose() << " r " << r;
      if (found) {
        EXPECT_LT(segment_obstacle_distance(obstacles[*found], p, q), r);
      }
    }
  }
  EXPECT_GT(near, 1000);  // the cases where something is near, not only misses
  EXPECT_GT(segments, 3000);
}

// 250 walls of 1,000 points each across a 1,000 m world, and a short leg between them: the
// index looks at a few cells, not at the 250,000 edges.
TEST(ObstacleIndex, WorkFollowsWhatIsNearTheQuery) {
  std::vector<Obstacle> walls;
  for (int w = 0; w < 250; ++w) {
    WallObstacle wall;
    for (int k = 0; k < 1000; ++k) wall.points.emplace_back(k, 4.0 * w + (k % 2));
    walls.push_back(wall);
  }
  ObstacleIndex index(walls, std::vector<bool>(walls.size(), true), 1.0);
  EXPECT_EQ(index.first_near_segment({10.0, 2.5}, {20.0, 2.5}, 0.25), std::nullopt);
  EXPECT_EQ(index.first_near_segment({10.0, 2.5}, {20.0, 3.9}, 0.25), std::optional<std::size_t>(1));  // 0.1 m
  EXPECT_EQ(index.first_near_point({500.0, 401.5}, 1.0), std::nullopt);                     // 1.06 m from wall 100
  EXPECT_EQ(index.first_near_point({500.5, 401.2}, 1.0), std::optional<std::size_t>(100));  // 0.54 m
  EXPECT_LT(index.work(), 2000u);
}

}  // namespace
}  // namespace sfgm::scenario_detail
