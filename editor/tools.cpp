#include "editor/tools.hpp"

#include <cmath>

namespace sfgm::editor {

const char* tool_name(Tool tool) {
  switch (tool) {
    case Tool::select:
      return "Select";
    case Tool::rectangle:
      return "Rectangle";
    case Tool::polygon:
      return "Polygon";
    case Tool::wall:
      return "Wall";
    case Tool::circle:
      return "Circle";
    case Tool::eraser:
      return "Eraser";
    case Tool::robot:
      return "Robot start";
    case Tool::goal:
      return "Goal";
    case Tool::partner:
      return "Partner";
    case Tool::person:
      return "Person";
    case Tool::bounds:
      return "Bounds";
  }
  return "";
}

const char* tool_hint(Tool tool) {
  switch (tool) {
    case Tool::select:
      return "click / Shift+click to select, drag to move, Ctrl+drag to rotate, drag on empty space to box-select; "
             "arrows nudge, [ ] rotate, Del erases";
    case Tool::rectangle:
      return "drag from corner to corner";
    case Tool::polygon:
      return "click the vertices; double-click, Enter or the first vertex closes; Esc drops";
    case Tool::wall:
      return "click the points of a segment or polyline; double-click or Enter ends; Esc drops";
    case Tool::circle:
      return "press at the centre, drag out the radius";
    case Tool::eraser:
      return "click or drag over obstacles, people and waypoints";
    case Tool::robot:
      return "press at the start, drag towards the heading";
    case Tool::goal:
      return "press at the goal, drag out its radius";
    case Tool::partner:
      return "click where the partner starts";
    case Tool::person:
      return "click to place; route: then click the waypoints, Enter or double-click ends";
    case Tool::bounds:
      return "drag the world bounds from corner to corner";
  }
  return "";
}

Vec2 Snap::apply(const Vec2& p) const { return {apply(p.x()), apply(p.y())}; }

double Snap::apply(double v) const {
  if (!enabled || step_m <= 0.0) return v;
  const double snapped = std::round(v / step_m) * step_m;
  return std::round(snapped * 1e9) / 1e9;  // 0.30000000000000004 -> 0.3 in the file
}

}  // namespace sfgm::editor
