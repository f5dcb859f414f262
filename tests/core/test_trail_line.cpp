// The trail's simplification (core/draw/trail_line): as few segments as keep every point
// within the tolerance of the drawn polyline, after thinning to min_step apart.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/draw/trail_line.hpp"

namespace sfgm {
namespace {

std::vector<TrailSegment> run(const std::vector<Vec2>& points, double min_step, double tolerance) {
  TrailLine line(min_step, tolerance);
  std::vector<TrailSegment> out;
  TrailSegment s;
  for (std::size_t i = 0; i < points.size(); ++i)
    if (line.add(points[i], i + 1 == points.size(), s)) out.push_back(s);
  if (line.finish(s)) out.push_back(s);
  return out;
}

double distance_to_segment(const Vec2& p, const TrailSegment& s) {
  const Vec2 d = s.to - s.from;
  const double t = std::clamp((p - s.from).dot(d) / std::max(d.squaredNorm(), 1e-30), 0.0, 1.0);
  return (p - (s.from + t * d)).norm();
}

double distance_to_polyline(const Vec2& p, const std::vector<TrailSegment>& segments) {
  double best = 1e300;
  for (const TrailSegment& s : segments) best = std::min(best, distance_to_segment(p, s));
  return best;
}

TEST(TrailLine, AStraightWalkIsOneSegmentFromItsStartToItsEnd) {
  std::vector<Vec2> points;
  for (int i = 0; i <= 600; ++i) points.emplace_back(0.013 * i, 0.5 + 0.0065 * i);
  const auto segments = run(points, 0.1, 0.05);
  ASSERT_EQ(segments.size(), 1u);
  EXPECT_NEAR((segments[0].from - points.front()).norm(), 0.0, 1e-12);
  EXPECT_NEAR((segments[0].to - points.back()).norm(), 0.0, 1e-12);
}

TEST(TrailLine, ACornerKeepsItsVertex) {
  // 1 m east then 1 m north, points 1 cm apart: two segments meeting at (1, 0).
  std::vector<Vec2> points;
  for (int i = 0; i <= 100; ++i) points.emplace_back(0.01 * i, 0.0);
  for (int i = 1; i <= 100; ++i) points.emplace_back(1.0, 0.01 * i);
  const auto segments = run(points, 0.0, 0.005);
  ASSERT_EQ(segments.size(), 2u);
  EXPECT_NEAR((segments[0].to - Vec2(1.0, 0.0)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((segments[1].to - Vec2(1.0, 1.0)).norm(), 0.0, 1e-12);
}

TEST(TrailLine, EveryPointStaysWithinTheToleranceOfACircleWalk) {
  // A circle of 2 m radius, 2 cm steps; tolerance 1 cm: chords of about 2 sqrt(2 r tol) = 0.4 m.
  std::vector<Vec2> points;
  for (int i = 0; i <= 628; ++i) points.push_back(2.0 * unit_from_angle(0.01 * i));
  const double tolerance = 0.01;
  const auto segments = run(points, 0.0, tolerance);
  for (const Vec2& p : points) EXPECT_LE(distance_to_polyline(p, segments), tolerance + 1e-12);
  EXPECT_GE(segments.size(), 20u);  // 12.6 m of arc in chords of at most 0.4 m
  EXPECT_LE(segments.size(), 70u);  // not one per point (628)
}

TEST(TrailLine, TurningBackOnItselfEndsTheSegment) {
  // 1 m east and back to 0.5 m: the way back is not hidden under the way out.
  std::vector<Vec2> points;
  for (int i = 0; i <= 100; ++i) points.emplace_back(0.01 * i, 0.0);
  for (int i = 1; i <= 50; ++i) points.emplace_back(1.0 - 0.01 * i, 0.0);
  const auto segments = run(points, 0.0, 0.005);
  ASSERT_EQ(segments.size(), 2u);
  EXPECT_NEAR((segments[1].to - Vec2(0.5, 0.0)).norm(), 0.0, 1e-12);
}

TEST(TrailLine, ThinningSkipsPointsCloserThanTheStepButKeepsTheLast) {
  // A zigzag of 1 cm teeth, thinned at 10 cm: the teeth are not drawn; the last point is.
  std::vector<Vec2> points;
  for (int i = 0; i <= 95; ++i) points.emplace_back(0.01 * i, (i % 2) * 0.01);
  const auto segments = run(points, 0.1, 0.02);
  ASSERT_EQ(segments.size(), 1u);
  EXPECT_NEAR((segments[0].to - points.back()).norm(), 0.0, 1e-12);
}

TEST(TrailLine, APointAloneDrawsNothing) {
  EXPECT_TRUE(run({Vec2(1, 1)}, 0.1, 0.01).empty());
  EXPECT_TRUE(run({Vec2(1, 1), Vec2(1.001, 1)}, 0.1, 0.01).empty());
}

}  // namespace
}  // namespace sfgm
