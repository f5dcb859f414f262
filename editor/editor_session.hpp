#pragma once
// The editing model behind the studio's edit mode: the working Scenario, its undo stack,
// the file it belongs to and whether it has unsaved changes, the selection, the grid snap
// and the tools, driven by pointer events in world metres. No GL and no ImGui, so every
// gesture is unit-testable; the studio translates mouse and keys into these calls.
#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/base/scenario.hpp"
#include "editor/scene_items.hpp"
#include "editor/tools.hpp"
#include "editor/undo_stack.hpp"
#include "editor/validation.hpp"

namespace sfgm::editor {

struct Modifiers {
  bool shift = false;  // select: add to / remove from the selection
  bool ctrl = false;   // select: rotate the selection instead of moving it
};

// What the tool in progress shows before it commits.
struct ToolPreview {
  std::vector<Vec2> polyline;                      // polygon / wall / route vertices so far, then the cursor
  std::optional<std::pair<Vec2, Vec2>> rectangle;  // rectangle, bounds or box selection
  bool selecting = false;                          // the rectangle is a box selection
  std::optional<std::pair<Vec2, double>> circle;   // circle or goal radius
  std::optional<std::pair<Vec2, Vec2>> heading;    // robot start: from -> towards
};

class EditorSession {
 public:
  EditorSession();

  // The document.
  void open(const Scenario& scenario, const std::string& path);  // not dirty, empty history
  const Scenario& scenario() const { return working_; }
  const std::string& path() const { return path_; }
  bool dirty() const { return dirty_; }
  void mark_saved(const std::string& path);  // the committed state is what the file holds
  // Property edits: change edit() live, then commit() once when the field is done.
  Scenario& edit() { return working_; }
  bool commit();
  void revert();  // back to the last committed state (cancels a gesture)
  bool undo();
  bool redo();
  bool can_undo() const { return undo_.can_undo(); }
  bool can_redo() const { return undo_.can_redo(); }
  std::uint64_t revision() const { return revision_; }  // changes with every committed change
  const ValidationReport& validation() const { return validation_; }

  // Tools.
  Tool tool() const { return tool_; }
  void set_tool(Tool tool);
  Snap snap;
  PersonKind person_kind = PersonKind::route;  // kind of the next person placed
  double person_speed_mps = 1.0;
  bool person_loop = true;
  Selection selection;

  // Agents and route points are placed inside the bounds only: a press outside them with the
  // robot, goal, partner or person tool places nothing, and refusal() says why.
  void pointer_down(const Vec2& world, Modifiers modifiers, double pick_tolerance_m);
  const std::string& refusal() const { return refusal_; }  // of the last press ("" none)
  void pointer_move(const Vec2& world);                    // with or without a button held
  void pointer_up(const Vec2& world);
  void double_click(const Vec2& world);  // polygon, wall, route: finish
  void finish();                         // Enter: finish the polygon, wall or route
  void cancel();                         // Escape: drop the shape in progress, or the selection
  bool busy() const { return gesture_ != Gesture::none || !vertices_.empty(); }
  void erase_selection();           // Delete
  void nudge(const Vec2& delta_m);  // arrow keys
  void rotate_selection(double angle_rad);
  Vec2 cursor() const { return cursor_; }  // snapped
  ToolPreview preview() const;

 private:
  enum class Gesture { none, moving, rotating, box_select, shape, erasing };
  void after_change();  // dirty, validation, selection pruning
  void add_obstacle(Obstacle obstacle);
  void finish_vertices(bool closed);
  Vec2 selection_pivot() const;
  std::string next_person_name() const;

  Scenario working_;
  UndoStack undo_;
  std::string path_;
  nlohmann::json saved_json_;
  bool dirty_ = false;
  std::uint64_t revision_ = 0;
  ValidationReport validation_;

  Tool tool_ = Tool::select;
  Gesture gesture_ = Gesture::none;
  bool partner_follows_ = false;  // the robot tool carries the partner along (still where New put it)
  Vec2 press_{0, 0}, cursor_{0, 0}, pivot_{0, 0};
  std::vector<Vec2> vertices_;  // polygon, wall or route in progress (route: start first)
  std::string refusal_;
};

}  // namespace sfgm::editor
