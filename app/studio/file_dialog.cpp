#include "app/studio/file_dialog.hpp"

#include <imgui.h>

#include <array>
#include <cfloat>
#include <cstdio>
#include <cstdlib>
#include <nlohmann/json.hpp>

#include "core/base/source_dir.hpp"

namespace sfgm::studio {
namespace fs = std::filesystem;
namespace {

std::vector<FileFilter> filters_of(FileKind kind) {
  const FileFilter all{"All files", {}};
  switch (kind) {
    case FileKind::scenario_or_recording:
      return {{"Scenarios and recordings (*.json, *.jsonl)", {".json", ".jsonl"}},
              {"Scenarios (*.json)", {".json"}},
              {"Recordings (*.jsonl)", {".jsonl"}},
              all};
    case FileKind::scenario:
      return {{"Scenarios (*.json)", {".json"}}, all};
    case FileKind::png:
      return {{"PNG images (*.png)", {".png"}}, all};
    case FileKind::replay_video:
      return {{"GIF or MP4 (*.gif, *.mp4)", {".gif", ".mp4"}}, all};
    case FileKind::csv:
      return {{"CSV (*.csv)", {".csv"}}, {"Recordings (*.jsonl)", {".jsonl"}}, all};
    case FileKind::policy:
      return {{"Policies (*.policy)", {".policy"}}, all};
  }
  return {all};
}

std::string default_extension(FileKind kind) {
  switch (kind) {
    case FileKind::scenario_or_recording:
    case FileKind::scenario:
      return ".json";
    case FileKind::png:
      return ".png";
    case FileKind::replay_video:
      return ".gif";
    case FileKind::csv:
      return ".csv";
    case FileKind::policy:
      return ".policy";
  }
  return {};
}

std::string size_text(std::uintmax_t bytes) {
  char text[32];
  if (bytes < 10000)
    std::snprintf(text, sizeof text, "%ju B", bytes);
  else if (bytes < 10000000)
    std::snprintf(text, sizeof text, "%.1f kB", static_cast<double>(bytes) / 1e3);
  else
    std::snprintf(text, sizeof text, "%.1f MB", static_cast<double>(bytes) / 1e6);
  return text;
}

void places(FileBrowser& b) {
  std::error_code ec;
  if (ImGui::Button("Up")) b.up();
  ImGui::SameLine();
  if (ImGui::Button("Working dir")) b.enter_directory(fs::current_path(ec));
  ImGui::SameLine();
  if (ImGui::Button("Scenarios")) b.enter_directory(sfgm::data_dir() / "scenarios");
  ImGui::SameLine();
  if (const char* home = std::getenv("HOME"); home != nullptr && ImGui::Button("Home")) b.enter_directory(home);
  ImGui::SameLine();
  if (ImGui::Button("Refresh")) b.refresh();
}

// The recent files the filter lets through; returns one double-clicked.
std::optional<fs::path> recent_list(FileBrowser& b, const std::vector<std::string>& recent, float height) {
  std::optional<fs::path> chosen;
  ImGui::BeginChild("recent", ImVec2(ImGui::GetFontSize() * 13.0f, height), true);
  ImGui::TextDisabled("Recent");
  for (const std::string& path : recent) {
    if (!matches_filter(path, b.filters()[b.filter_index()].extensions)) continue;
    const std::string name = fs::path(path).filename().string();
    if (ImGui::Selectable((name + "##" + path).c_str(), b.typed() == path, ImGuiSelectableFlags_AllowDoubleClick)) {
      b.typed() = path;
      if (ImGui::IsMouseDoubleClicked(0)) chosen = b.accept();
    }
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", path.c_str());
  }
  ImGui::EndChild();
  return chosen;
}

// The directory's entries; returns a file double-clicked.
std::optional<fs::path> entry_list(FileBrowser& b, float height) {
  std::optional<fs::path> chosen;
  ImGui::BeginChild("entries", ImVec2(0, height), true);
  std::optional<FileEntry> clicked;
  bool double_clicked = false;
  for (const FileEntry& e : b.entries()) {
    const std::string label = e.directory ? e.name + "/" : e.name;
    if (ImGui::Selectable(label.c_str(), !e.directory && b.typed() == e.name,
                          ImGuiSelectableFlags_AllowDoubleClick | ImGuiSelectableFlags_SpanAllColumns)) {
      clicked = e;
      double_clicked = ImGui::IsMouseDoubleClicked(0);
    }
    if (!e.directory) {
      ImGui::SameLine(ImGui::GetContentRegionAvail().x + ImGui::GetCursorStartPos().x - ImGui::GetFontSize() * 5.0f);
      ImGui::TextDisabled("%s", size_text(e.size_bytes).c_str());
    }
  }
  if (b.entries().empty()) ImGui::TextDisabled(b.error().empty() ? "(no matching files)" : "(cannot be listed)");
  ImGui::EndChild();
  // Acted on after the loop: entering a directory replaces the entries being drawn.
  if (clicked) {
    b.select(*clicked);
    if (!clicked->directory && double_clicked) chosen = b.accept();
  }
  return chosen;
}

}  // namespace

FileDialog make_file_dialog(FileKind kind, FileBrowser::Purpose purpose, std::string title, const fs::path& directory,
                            const std::string& initial_name) {
  FileDialog d{std::move(title), purpose == FileBrowser::Purpose::open ? "Open" : "Save",
               FileBrowser(directory, filters_of(kind), purpose, default_extension(kind)), true};
  d.browser.typed() = initial_name;
  return d;
}

std::optional<fs::path> draw_file_dialog(FileDialog& dialog, const std::vector<std::string>& recent, bool& closed) {
  closed = false;
  FileBrowser& b = dialog.browser;
  const char* id = dialog.title.c_str();
  if (dialog.just_opened) {
    ImGui::OpenPopup(id);
    dialog.just_opened = false;
  }
  const ImGuiIO& io = ImGui::GetIO();
  const float font = ImGui::GetFontSize();
  const ImVec2 size(std::min(font * 50.0f, io.DisplaySize.x - 20.0f), std::min(font * 30.0f, io.DisplaySize.y - 20.0f));
  ImGui::SetNextWindowPos(ImGui::GetMainViewport()->GetCenter(), ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
  ImGui::SetNextWindowSize(size, ImGuiCond_Appearing);
  bool open = true;
  if (!ImGui::BeginPopupModal(id, &open)) {
    if (!open)
      closed = true;
    else
      dialog.just_opened = true;  // a menu closing on this frame took the popup away: open it again next frame
    return std::nullopt;
  }
  places(b);
  ImGui::TextUnformatted("in");
  ImGui::SameLine();
  ImGui::TextColored(ImVec4(0.75f, 0.9f, 1.0f, 1.0f), "%s", b.directory().c_str());
  // Lists take the height left above the path field, the filter and the buttons.
  const float below = ImGui::GetFrameHeightWithSpacing() * 3.0f + ImGui::GetTextLineHeightWithSpacing();
  const float list_h = std::max(ImGui::GetContentRegionAvail().y - below, font * 4.0f);
  std::optional<fs::path> chosen = recent_list(b, recent, list_h);
  ImGui::SameLine();
  if (std::optional<fs::path> picked = entry_list(b, list_h)) chosen = picked;

  std::array<char, 1024> buffer{};
  std::snprintf(buffer.data(), buffer.size(), "%s", b.typed().c_str());
  // Opened, the proposed name is selected, so typing replaces it (each time it opens, not only
  // the first); after Enter opened a directory the field just takes the keyboard again.
  const bool appearing = ImGui::IsWindowAppearing();
  if (appearing || dialog.refocus) ImGui::SetKeyboardFocusHere();
  dialog.refocus = false;
  ImGui::SetNextItemWidth(-font * 4.0f);
  const bool enter =
      ImGui::InputText("path", buffer.data(), buffer.size(),
                       ImGuiInputTextFlags_EnterReturnsTrue | (appearing ? ImGuiInputTextFlags_AutoSelectAll : 0));
  b.typed() = buffer.data();
  ImGui::SetNextItemWidth(font * 22.0f);
  if (ImGui::BeginCombo("filter", b.filters()[b.filter_index()].label.c_str())) {
    for (std::size_t i = 0; i < b.filters().size(); ++i)
      if (ImGui::Selectable(b.filters()[i].label.c_str(), i == b.filter_index())) b.set_filter(i);
    ImGui::EndCombo();
  }
  ImGui::SameLine();
  bool hidden = b.show_hidden();
  if (ImGui::Checkbox("hidden files", &hidden)) b.set_show_hidden(hidden);
  if (!b.error().empty())
    ImGui::TextColored(ImVec4(1.0f, 0.55f, 0.4f, 1.0f), "%s", b.error().c_str());
  else
    ImGui::TextDisabled("Enter: a directory typed is opened, a file is %s.",
                        b.purpose() == FileBrowser::Purpose::open ? "opened" : "written");
  if (ImGui::Button(dialog.ok_label.c_str(), ImVec2(font * 7.0f, 0)) || enter) {
    if (std::optional<fs::path> accepted = b.accept()) chosen = accepted;
    dialog.refocus = enter;  // keep typing after Enter opened a directory
  }
  ImGui::SameLine();
  // Esc cancels, as the Cancel button does.
  const bool cancel = ImGui::Button("Cancel", ImVec2(font * 7.0f, 0)) ||
                      ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape), false);
  if (chosen || cancel) {
    closed = true;
    ImGui::CloseCurrentPopup();
  }
  ImGui::EndPopup();
  return chosen;
}

nlohmann::json file_dialog_info(const FileDialog& dialog) {
  nlohmann::json entries = nlohmann::json::array();
  for (const FileEntry& e : dialog.browser.entries()) entries.push_back(e.directory ? e.name + "/" : e.name);
  return {{"title", dialog.title},
          {"directory", dialog.browser.directory().string()},
          {"entries", entries},
          {"typed", dialog.browser.typed()},
          {"filter", dialog.browser.filters()[dialog.browser.filter_index()].label},
          {"error", dialog.browser.error()}};
}

}  // namespace sfgm::studio
