// Edit mode's panels and modals: the toolbar, validation list and status bar as free
// functions of the session they show (edit_panels.hpp; the property panels are in
// edit_properties.cpp), and EditMode's mode switch, panel layout and prompts.
#include "app/studio/edit_panels.hpp"

#include <imgui.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <variant>

#include "app/studio/edit_mode.hpp"
#include "core/io/scenario_io.hpp"

namespace sfgm::studio {
namespace {

using editor::ItemKind;
using editor::ItemRef;
using editor::Tool;

struct ToolButton {
  Tool tool;
  const char* label;
  const char* key;
};
constexpr ToolButton kTools[] = {
    {Tool::select, "Select", "V"}, {Tool::rectangle, "Rect", "B"}, {Tool::polygon, "Polygon", "P"},
    {Tool::wall, "Wall", "W"},     {Tool::circle, "Circle", "C"},  {Tool::eraser, "Eraser", "X"},
    {Tool::robot, "Robot", "S"},   {Tool::goal, "Goal", "G"},      {Tool::partner, "Partner", "A"},
    {Tool::person, "Person", "H"}, {Tool::bounds, "Bounds", "D"}};

}  // namespace

void EditMode::draw_mode_switch() {
  const float w = (ImGui::GetContentRegionAvail().x - ImGui::GetStyle().ItemSpacing.x) * 0.5f;
  const ImVec4 on = ImVec4(0.95f, 0.55f, 0.15f, 0.85f);
  ImGui::PushStyleColor(ImGuiCol_Button, !active_ ? on : ImGui::GetStyle().Colors[ImGuiCol_Button]);
  if (ImGui::Button("Simulate", ImVec2(w, 0))) set_active(false);
  ImGui::PopStyleColor();
  ImGui::SameLine();
  ImGui::PushStyleColor(ImGuiCol_Button, active_ ? on : ImGui::GetStyle().Colors[ImGuiCol_Button]);
  if (ImGui::Button("Edit (E)", ImVec2(w, 0))) set_active(true);
  ImGui::PopStyleColor();
  ImGui::Separator();
}

ToolbarRequests draw_edit_toolbar(editor::EditorSession& s, int& snap_choice) {
  ToolbarRequests requests;
  const float avail = ImGui::GetContentRegionAvail().x;
  const float spacing = ImGui::GetStyle().ItemSpacing.x;
  const float w = (avail - 2 * spacing) / 3.0f;
  int column = 0;
  for (const ToolButton& t : kTools) {
    const bool current = s.tool() == t.tool;
    if (current) ImGui::PushStyleColor(ImGuiCol_Button, ImVec4(0.95f, 0.55f, 0.15f, 0.85f));
    char text[40];
    std::snprintf(text, sizeof text, "%s  %s", t.label, t.key);
    if (ImGui::Button(text, ImVec2(w, 0))) s.set_tool(t.tool);
    if (current) ImGui::PopStyleColor();
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip("%s (%s): %s", editor::tool_name(t.tool), t.key, editor::tool_hint(t.tool));
    if (++column % 3 != 0) ImGui::SameLine();
  }
  if (column % 3 != 0) ImGui::NewLine();
  ImGui::TextWrapped("%s", editor::tool_hint(s.tool()));
  if (s.tool() == Tool::person) {
    int kind = static_cast<int>(s.person_kind);
    ImGui::TextUnformatted("new person:");
    ImGui::SameLine();
    ImGui::RadioButton("static", &kind, 0);
    ImGui::SameLine();
    ImGui::RadioButton("route", &kind, 1);
    ImGui::SameLine();
    ImGui::RadioButton("free", &kind, 2);
    s.person_kind = static_cast<PersonKind>(kind);
    ImGui::SetNextItemWidth(90);
    ImGui::InputDouble("speed m/s", &s.person_speed_mps, 0.0, 0.0, "%.2f");
    if (s.person_kind == PersonKind::route) {
      ImGui::SameLine();
      ImGui::Checkbox("loop", &s.person_loop);
    }
  }
  ImGui::Checkbox("Snap to grid (Ctrl+G)", &s.snap.enabled);
  ImGui::SameLine();
  ImGui::SetNextItemWidth(-FLT_MIN);
  if (ImGui::Combo("##step", &snap_choice, "0.05 m\0000.1 m\0000.25 m\0000.5 m\0001 m\0")) {
    constexpr double kSteps[] = {0.05, 0.1, 0.25, 0.5, 1.0};
    s.snap.step_m = kSteps[snap_choice];
  }
  ImGui::BeginDisabled(!s.can_undo());
  if (ImGui::Button("Undo")) s.undo();
  ImGui::EndDisabled();
  ImGui::SameLine();
  ImGui::BeginDisabled(!s.can_redo());
  if (ImGui::Button("Redo")) s.redo();
  ImGui::EndDisabled();
  ImGui::SameLine();
  requests.new_scenario = ImGui::Button("New...");
  ImGui::SameLine();
  requests.save_as = ImGui::Button("Save as...");
  return requests;
}

// Warnings: accepted by `sfgm validate`, worth knowing (a standing person on the only way).
void draw_edit_warnings(editor::EditorSession& session) {
  const editor::ValidationReport& r = session.validation();
  for (std::size_t i = 0; i < r.warnings.size(); ++i) {
    const editor::EditIssue& w = r.warnings[i];
    ImGui::PushID(static_cast<int>(1000 + i));
    ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 0.82f, 0.35f, 1.0f));
    ImGui::Bullet();
    ImGui::TextWrapped("warning %s: %s", w.location.c_str(), w.message.c_str());
    ImGui::PopStyleColor();
    if (ImGui::IsItemClicked() && w.item && editor::item_exists(session.scenario(), *w.item))
      session.selection = {*w.item};
    ImGui::PopID();
  }
}

void draw_edit_validation(editor::EditorSession& session) {
  const editor::ValidationReport& r = session.validation();
  if (r.ok()) {
    ImGui::TextColored(ImVec4(0.35f, 0.86f, 0.45f, 1.0f), "No problems: `sfgm validate` accepts it.");
    if (r.path) ImGui::TextDisabled("path start -> goal %.1f m (dashed green)", r.path->length_m());
    draw_edit_warnings(session);
    return;
  }
  ImGui::TextColored(ImVec4(1.0f, 0.45f, 0.40f, 1.0f), "%zu problem(s), flagged red in the viewport:", r.issues.size());
  for (std::size_t i = 0; i < r.issues.size(); ++i) {
    const editor::EditIssue& issue = r.issues[i];
    ImGui::PushID(static_cast<int>(i));
    ImGui::Bullet();
    ImGui::TextWrapped("%s: %s", issue.location.c_str(), issue.message.c_str());
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("click to select it");
    if (ImGui::IsItemClicked() && issue.item && editor::item_exists(session.scenario(), *issue.item))
      session.selection = {*issue.item};
    ImGui::PopID();
  }
  draw_edit_warnings(session);
}

void EditMode::draw_left_panel(const render::Camera& /*camera*/) {
  draw_mode_switch();
  if (ImGui::CollapsingHeader("Tools", ImGuiTreeNodeFlags_DefaultOpen)) {
    const ToolbarRequests requests = draw_edit_toolbar(session_, snap_choice_);
    if (requests.new_scenario) ask_unsaved(Pending::new_scenario);
    if (requests.save_as) open_save_as(session_.path());
  }
  if (ImGui::CollapsingHeader("Properties", ImGuiTreeNodeFlags_DefaultOpen)) draw_edit_properties(session_);
}

void EditMode::draw_right_panel() {
  if (ImGui::CollapsingHeader("Scenario", ImGuiTreeNodeFlags_DefaultOpen)) draw_edit_scenario_fields(session_);
  if (ImGui::CollapsingHeader("Validation", ImGuiTreeNodeFlags_DefaultOpen)) draw_edit_validation(session_);
}

void EditMode::draw_status_bar(const render::Camera& /*camera*/) const { draw_edit_status_bar(session_); }

void draw_edit_status_bar(const editor::EditorSession& s) {
  ImGui::AlignTextToFramePadding();
  ImGui::Text("EDIT  %s  |  cursor %.2f, %.2f m  |  snap %s  |  %s%s  |  undo %s", editor::tool_name(s.tool()),
              s.cursor().x(), s.cursor().y(),
              s.snap.enabled ? (std::to_string(s.snap.step_m).substr(0, 4) + " m").c_str() : "off",
              s.path().empty() ? "untitled" : s.path().c_str(), s.dirty() ? " *" : "", s.can_undo() ? "yes" : "no");
  ImGui::SameLine(ImGui::GetWindowWidth() - 230.0f);
  const std::size_t n = s.validation().issues.size();
  if (n == 0)
    ImGui::TextColored(ImVec4(0.35f, 0.86f, 0.45f, 1.0f), "valid, goal reachable");
  else
    ImGui::TextColored(ImVec4(1.0f, 0.45f, 0.40f, 1.0f), "%zu problem(s)", n);
}

void EditMode::draw_overlay(ImDrawList* list, const render::Camera& camera) const {
  if (!cursor_inside_) return;
  const Vec2 c = session_.cursor();
  const Vec2 px = camera.world_to_screen(c);
  char text[48];
  std::snprintf(text, sizeof text, "%.2f, %.2f", c.x(), c.y());
  list->AddText(ImVec2(static_cast<float>(px.x()) + 12, static_cast<float>(px.y()) + 10), IM_COL32(200, 225, 255, 230),
                text);
}

void EditMode::draw_modals() {
  const ImVec2 center = ImGui::GetMainViewport()->GetCenter();
  auto open = [](bool& flag, const char* id) {
    if (flag) {
      ImGui::OpenPopup(id);
      flag = false;
    }
  };
  // Not on the first frames: ImGui 1.86 asserts when windows first appear under an open modal.
  if (++frames_drawn_ > 2) open(open_recovery_, "Recover unsaved work?");
  open(open_unsaved_, "Unsaved changes");
  open(open_templates_, "New scenario");

  draw_recovery_modal(center);
  draw_unsaved_modal(center);
  draw_templates_modal(center);

  if (save_as_) {
    bool closed = false;
    if (const std::optional<std::filesystem::path> chosen = draw_file_dialog(*save_as_, {}, closed)) {
      const std::string path = chosen->string();
      if (save_to(path)) rebuild_ = Rebuild{session_.scenario(), path, false};
    }
    if (closed) save_as_.reset();
  }
}

// After a crash: restore the autosave (unsaved, one undo away from its file) or discard it.
void EditMode::draw_recovery_modal(ImVec2 center) {
  ImGui::SetNextWindowPos(center, ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
  if (ImGui::BeginPopupModal("Recover unsaved work?", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    ImGui::TextUnformatted("The studio did not exit cleanly; an autosave of the edited scenario is left:");
    if (recovered_) {
      ImGui::BulletText("%s (%s)", recovered_->scenario.name.c_str(),
                        recovered_->original_path.empty() ? "untitled" : recovered_->original_path.c_str());
      ImGui::BulletText("saved %s", recovered_->saved_at.c_str());
    }
    ImGui::TextDisabled("Enter restores, Esc discards.");
    const bool restore =
        ImGui::Button("Restore", ImVec2(120, 0)) || ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Enter));
    if (restore && recovered_) {
      std::vector<ScenarioIssue> issues;
      Scenario base = session_.scenario();
      std::string path = recovered_->original_path;
      try {
        if (!path.empty()) base = load_scenario_for_editing(path, issues);
      } catch (const std::exception&) {
        path.clear();
      }
      session_.open(base, path);
      session_.edit() = recovered_->scenario;
      session_.commit();  // unsaved again, and one undo away from the file
      rebuild_ = Rebuild{session_.scenario(), path, true};
      active_ = true;
      notice("restored the autosave (unsaved)");
      recovered_.reset();
      ImGui::CloseCurrentPopup();
    }
    ImGui::SameLine();
    if (ImGui::Button("Discard", ImVec2(120, 0)) || ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape))) {
      autosave_.remove();
      recovered_.reset();
      ImGui::CloseCurrentPopup();
    }
    ImGui::EndPopup();
  }
}

// Unsaved edits before quitting, opening or a new scenario: save, discard or cancel.
void EditMode::draw_unsaved_modal(ImVec2 center) {
  ImGui::SetNextWindowPos(center, ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
  if (ImGui::BeginPopupModal("Unsaved changes", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    ImGui::Text("\"%s\" has unsaved changes.", session_.scenario().name.c_str());
    ImGui::TextUnformatted(pending_ == Pending::quit ? "Save them before quitting?" : "Save them first?");
    const bool can_save = !session_.path().empty();
    ImGui::BeginDisabled(!can_save);
    if (ImGui::Button("Save", ImVec2(110, 0))) {
      if (save_to(session_.path())) after_confirm();
      ImGui::CloseCurrentPopup();
    }
    ImGui::EndDisabled();
    ImGui::SameLine();
    if (ImGui::Button("Discard", ImVec2(110, 0))) {
      after_confirm();
      ImGui::CloseCurrentPopup();
    }
    ImGui::SameLine();
    if (ImGui::Button("Cancel", ImVec2(110, 0)) || ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape))) {
      pending_ = Pending::none;
      ImGui::CloseCurrentPopup();
    }
    ImGui::EndPopup();
  }
}

// File > New: a template, the blank one sized as the scenario open last.
void EditMode::draw_templates_modal(ImVec2 center) {
  ImGui::SetNextWindowPos(center, ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
  if (ImGui::BeginPopupModal("New scenario", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    ImGui::TextUnformatted("Start from a template (Enter takes the highlighted one):");
    int choice = static_cast<int>(pending_template_);
    for (editor::Template t : editor::all_templates()) {
      ImGui::RadioButton(editor::template_name(t), &choice, static_cast<int>(t));
      ImGui::SameLine(130.0f * ImGui::GetFontSize() / 14.0f);
      if (t == editor::Template::blank) {  // sized as the scenario open last
        const Vec2 size = session_.scenario().bounds.max - session_.scenario().bounds.min;
        ImGui::TextDisabled("%.1f m x %.1f m of open ground (the size of \"%s\"): the robot, its partner and the goal.",
                            size.x(), size.y(), session_.scenario().name.c_str());
      } else {
        ImGui::TextDisabled("%s", editor::template_description(t));
      }
    }
    pending_template_ = static_cast<editor::Template>(choice);
    const bool enter = ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Enter));
    if (ImGui::Button("Create", ImVec2(110, 0)) || enter) {
      session_.open(editor::make_template(pending_template_, session_.scenario().bounds), "");
      rebuild_ = Rebuild{session_.scenario(), "", true};
      active_ = true;
      ImGui::CloseCurrentPopup();
    }
    ImGui::SameLine();
    if (ImGui::Button("Cancel", ImVec2(110, 0))) ImGui::CloseCurrentPopup();
    ImGui::EndPopup();
  }
}

}  // namespace sfgm::studio
