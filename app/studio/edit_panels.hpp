#pragma once
// Edit mode's panels as free functions of the editor session they show or change, like the
// studio's panels.hpp: what a panel may touch is in its signature.
#include "editor/editor_session.hpp"

namespace sfgm::studio {

// What the toolbar's buttons ask of edit mode (they need its prompts).
struct ToolbarRequests {
  bool new_scenario = false;
  bool save_as = false;
};
// Tools, the new person's kind and speed, snapping (`snap_choice`: the step's index), undo/redo.
ToolbarRequests draw_edit_toolbar(editor::EditorSession& session, int& snap_choice);
void draw_edit_properties(editor::EditorSession& session);        // of the selection
void draw_edit_scenario_fields(editor::EditorSession& session);   // name, description, bounds, ...
void draw_edit_validation(editor::EditorSession& session);        // a click on an issue selects its item
void draw_edit_status_bar(const editor::EditorSession& session);  // tool, cursor, snap, file, problems

}  // namespace sfgm::studio
