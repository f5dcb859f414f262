#pragma once
// The file browser drawn as an ImGui modal (ImGui 1.86 has none of its own): the current
// directory with Up and shortcuts (working directory, the project's scenarios, home), the
// entries (directories first; click a directory to enter it, a file to pick it, double-click
// a file to choose it), the recent files, a filter combo and the path field, where a typed
// path (relative to the directory shown, absolute, or ~/...) still works.
#include <filesystem>
#include <nlohmann/json_fwd.hpp>
#include <optional>
#include <string>
#include <vector>

#include "app/studio/core/file_browser.hpp"

namespace sfgm::studio {

struct FileDialog {
  std::string title;  // the popup's id and title
  std::string ok_label = "Open";
  FileBrowser browser;
  bool just_opened = true;
  bool refocus = false;  // the path field takes the keyboard again next frame
};

// The filters and default extension of each kind of file the studio reads or writes.
enum class FileKind { scenario_or_recording, scenario, png, replay_video, csv, policy };
FileDialog make_file_dialog(FileKind kind, FileBrowser::Purpose purpose, std::string title,
                            const std::filesystem::path& directory, const std::string& initial_name);

// Draws `dialog` (opening its popup the first time); returns the path chosen on the frame the
// user confirms. `closed` becomes true when the dialog ends (chosen or cancelled).
std::optional<std::filesystem::path> draw_file_dialog(FileDialog& dialog, const std::vector<std::string>& recent,
                                                      bool& closed);

// The dialog's state for --info: directory, entries, typed name, error.
nlohmann::json file_dialog_info(const FileDialog& dialog);

}  // namespace sfgm::studio
