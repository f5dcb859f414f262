#pragma once
// The editor's tools, their names and one-line hints as the studio shows them, and the grid snap.
#include "core/base/vec2.hpp"

namespace sfgm::editor {

enum class Tool { select, rectangle, polygon, wall, circle, eraser, robot, goal, partner, person, bounds };
constexpr int kToolCount = 11;
const char* tool_name(Tool tool);
const char* tool_hint(Tool tool);  // one line on how to use it

struct Snap {
  bool enabled = true;
  double step_m = 0.1;
  Vec2 apply(const Vec2& p) const;
  double apply(double v) const;
};

}  // namespace sfgm::editor
