// Main menu bar, the Open / Save as / Export path prompts, help and about.
#include <imgui.h>

#include <array>
#include <cfloat>
#include <cstring>
#include <filesystem>

#include "app/studio/panels.hpp"

namespace sfgm::studio {
namespace {

using Prompt = PathPrompt::Kind;

FileKind file_kind(Prompt p) {
  switch (p) {
    case Prompt::open:
      return FileKind::scenario_or_recording;
    case Prompt::save_as:
      return FileKind::scenario;
    case Prompt::export_png:
      return FileKind::png;
    case Prompt::export_gif:
      return FileKind::replay_video;
    case Prompt::export_csv:
      return FileKind::csv;
    case Prompt::load_policy:
    case Prompt::save_policy:
      return FileKind::policy;
    case Prompt::none:
      break;
  }
  return FileKind::scenario_or_recording;
}

const char* prompt_title(Prompt p) {
  switch (p) {
    case Prompt::open:
      return "Open scenario or recording";
    case Prompt::save_as:
      return "Save scenario as";
    case Prompt::export_png:
      return "Export screenshot (PNG)";
    case Prompt::export_gif:
      return "Export replay (GIF, or MP4 for a .mp4 name)";
    case Prompt::export_csv:
      return "Export trajectory (CSV, or a .jsonl recording)";
    case Prompt::load_policy:
      return "Load policy";
    case Prompt::save_policy:
      return "Save policy";
    case Prompt::none:
      break;
  }
  return "";
}

void deliver(Prompt p, const std::string& path, Actions& actions) {
  switch (p) {
    case Prompt::open:
      actions.open_path = path;
      break;
    case Prompt::save_as:
      actions.save_path = path;
      break;
    case Prompt::export_png:
      actions.export_png = path;
      break;
    case Prompt::export_gif:
      actions.export_gif = path;
      break;
    case Prompt::export_csv:
      actions.export_csv = path;
      break;
    case Prompt::load_policy:
      actions.load_policy = path;
      break;
    case Prompt::save_policy:
      actions.save_policy = path;
      break;
    case Prompt::none:
      break;
  }
}

}  // namespace

void open_path_prompt(PathPrompt& prompt, PathPrompt::Kind kind, const char* initial) {
  const bool reading = kind == Prompt::open || kind == Prompt::load_policy;
  std::filesystem::path dir = prompt.directory;
  std::string name = initial;
  // An initial path with a directory (a policy under assets/) opens that directory.
  if (const std::filesystem::path p(initial); p.has_parent_path()) {
    std::error_code ec;
    const std::filesystem::path parent =
        resolve_typed_path(std::filesystem::current_path(ec), p.parent_path().string());
    if (std::filesystem::is_directory(parent, ec)) {
      dir = parent;
      name = p.filename().string();
    }
  }
  prompt.prompt = kind;
  prompt.dialog = make_file_dialog(file_kind(kind), reading ? FileBrowser::Purpose::open : FileBrowser::Purpose::save,
                                   prompt_title(kind), dir, name);
}

void draw_path_prompt(PathPrompt& prompt, Actions& actions, const std::vector<std::string>& recent) {
  if (prompt.prompt == Prompt::none || !prompt.dialog) return;
  bool closed = false;
  const std::optional<std::filesystem::path> chosen = draw_file_dialog(*prompt.dialog, recent, closed);
  if (chosen) deliver(prompt.prompt, chosen->string(), actions);
  if (closed) {
    prompt.directory = chosen ? chosen->parent_path() : prompt.dialog->browser.directory();
    prompt.prompt = Prompt::none;
    prompt.dialog.reset();
  }
}

void draw_help_windows(Actions& actions, const std::vector<HelpRow>& rows, bool edit_mode) {
  if (actions.show_help) {
    ImGui::SetNextWindowSize(ImVec2(520, 0), ImGuiCond_Appearing);
    ImGui::SetNextWindowPos(ImGui::GetMainViewport()->GetCenter(), ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
    const float max_h = ImGui::GetIO().DisplaySize.y * 0.85f;
    ImGui::SetNextWindowSizeConstraints(ImVec2(0, 0), ImVec2(FLT_MAX, max_h));
    if (ImGui::Begin("Keyboard shortcuts", &actions.show_help, ImGuiWindowFlags_NoCollapse)) {
      ImGui::TextDisabled(edit_mode ? "Edit mode (E: back to simulate)" : "Simulate mode (E: edit the scenario)");
      if (ImGui::BeginTable("keys", 2, ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingFixedFit)) {
        ImGui::TableSetupColumn("key", ImGuiTableColumnFlags_WidthFixed);
        ImGui::TableSetupColumn("what", ImGuiTableColumnFlags_WidthStretch);
        for (const HelpRow& row : rows) {
          ImGui::TableNextRow();
          ImGui::TableNextColumn();
          ImGui::TextUnformatted(row.keys.c_str());
          ImGui::TableNextColumn();
          ImGui::TextWrapped("%s", row.what.c_str());
        }
        ImGui::EndTable();
      }
    }
    ImGui::End();
  }
  if (actions.show_about) {
    ImGui::SetNextWindowPos(ImGui::GetMainViewport()->GetCenter(), ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
    if (ImGui::Begin("About SFGM Studio", &actions.show_about, ImGuiWindowFlags_AlwaysAutoResize)) {
      ImGui::TextUnformatted("SFGM Studio 0.1");
      ImGui::TextUnformatted("A socially aware guide robot: the Social Force Guiding Model");
      ImGui::TextUnformatted("with Q-learning of its parameters (QL-SFGM).");
      ImGui::TextUnformatted("Dear ImGui " IMGUI_VERSION ", GLFW, OpenGL 3.3, Box2D.");
    }
    ImGui::End();
  }
}

}  // namespace sfgm::studio
