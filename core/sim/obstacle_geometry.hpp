#pragma once
// Exact distances and containment for the scenario's obstacle shapes. Used where the
// simulator, not the robot, needs geometry: pedestrians, validation, the editor.
#include <vector>

#include "core/base/scenario.hpp"

namespace sfgm {

// Distance from p to the obstacle's surface (0 inside a solid shape); *closest receives the
// nearest surface point.
double distance_to_obstacle(const Obstacle& obstacle, const Vec2& p, Vec2* closest = nullptr);
// Solid shapes (box, polygon, circle) contain their interior; walls, open or closed (a room's
// outline), are thin and contain nothing.
bool point_inside_obstacle(const Obstacle& obstacle, const Vec2& p);
bool obstacle_is_solid(const Obstacle& obstacle);
double distance_to_segment(const Vec2& a, const Vec2& b, const Vec2& p, Vec2* closest = nullptr);
bool point_in_polygon(const std::vector<Vec2>& vertices, const Vec2& p);
std::vector<Vec2> box_corners(const BoxObstacle& box);  // counter-clockwise
// Outline of any obstacle as a polyline (circles approximated with `circle_segments`).
std::vector<Vec2> obstacle_outline(const Obstacle& obstacle, int circle_segments = 32);
bool obstacle_is_closed(const Obstacle& obstacle);
// Where the segment p-p2 crosses the segment q-q2, as the fraction of p-p2 from p (in [0, 1]),
// or kNoCrossing (> 1) when they do not cross. Parallel segments never cross: a line grazing
// an edge along its own direction is clear. The one crossing test of line_of_sight() and of
// the sight-line grid (core/sim/sight_lines.hpp), so both give the same answer.
constexpr double kNoCrossing = 2.0;
double segment_crossing(const Vec2& p, const Vec2& p2, const Vec2& q, const Vec2& q2);
// Whether the segment a-b crosses no obstacle outline (and enters no solid shape): a clear
// line of sight between two people.
bool line_of_sight(const std::vector<Obstacle>& obstacles, const Vec2& a,
                   const Vec2& b);  // the outline's last point joins its first

}  // namespace sfgm
