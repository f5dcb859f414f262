#pragma once
// Segment geometry the scenario checks need beyond core/sim/obstacle_geometry.hpp.
#include <vector>

#include "core/base/scenario.hpp"

namespace sfgm::scenario_detail {

double cross(const Vec2& a, const Vec2& b);
bool segments_intersect(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d);
double segment_segment_distance(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d);
// Distance from the segment ab to the obstacle's surface (0 if it touches or enters it).
double segment_obstacle_distance(const Obstacle& o, const Vec2& a, const Vec2& b);
double signed_area(const std::vector<Vec2>& v);

}  // namespace sfgm::scenario_detail
