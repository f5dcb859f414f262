# sfgm_editor: the scenario editor's model (tools, selection, hit testing, snapping,
# undo/redo snapshots, autosave, templates, validation while editing) and its drawing as
# DebugDraw calls. No GL and no ImGui: the studio's edit mode (app/studio/edit_*.cpp)
# drives it, and tests/editor unit-tests it.
add_library(sfgm_editor STATIC undo_stack.cpp scene_items.cpp editor_session.cpp tools.cpp tidy_lengths.cpp validation.cpp autosave.cpp
                               autosave_slot.cpp
                               templates.cpp edit_draw.cpp behaviour_fields.cpp file_name.cpp)
target_include_directories(sfgm_editor PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sfgm_editor PUBLIC sfgm_core)
sfgm_precompile(sfgm_editor ${SFGM_PCH_STD} <Eigen/Core> <nlohmann/json.hpp>)
