#pragma once
// The studio's file browser, without ImGui: the directory shown, its entries (directories
// first, then the files the filter lets through), the name typed and what Enter or OK means
// (a directory typed is entered, a file is chosen). Drawn by file_dialog.cpp; unit-tested
// headless (tests/studio).
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace sfgm::studio {

// One choice of the filter combo, e.g. {"Scenarios and recordings", {".json", ".jsonl"}}.
// No extensions: every file.
struct FileFilter {
  std::string label;
  std::vector<std::string> extensions;  // lower case, with the dot
};

struct FileEntry {
  std::string name;  // file name only
  bool directory = false;
  std::uintmax_t size_bytes = 0;
};

// True when `name` ends in one of `extensions` (case-insensitive); any name when empty.
bool matches_filter(const std::string& name, const std::vector<std::string>& extensions);

// The entries of `dir`: directories first, then files passing `extensions`, each group
// sorted by name (case-insensitive). Hidden entries (a leading dot) only when `show_hidden`.
// An unreadable directory gives no entries and sets `error`.
std::vector<FileEntry> list_directory(const std::filesystem::path& dir, const std::vector<std::string>& extensions,
                                      bool show_hidden, std::string& error);

// What the user typed, made absolute: "~/x" is under $HOME, a relative path is under `dir`;
// "." and ".." are resolved lexically.
std::filesystem::path resolve_typed_path(const std::filesystem::path& dir, const std::string& typed);

class FileBrowser {
 public:
  enum class Purpose { open, save };

  // Starts in `dir` (made absolute); `default_extension` (".json") is added to a saved name
  // typed without one.
  FileBrowser(std::filesystem::path dir, std::vector<FileFilter> filters, Purpose purpose,
              std::string default_extension = {});

  const std::filesystem::path& directory() const { return directory_; }
  const std::vector<FileEntry>& entries() const { return entries_; }
  const std::vector<FileFilter>& filters() const { return filters_; }
  std::size_t filter_index() const { return filter_; }
  const std::string& error() const { return error_; }
  Purpose purpose() const { return purpose_; }
  bool show_hidden() const { return show_hidden_; }

  std::string& typed() { return typed_; }  // the path field
  const std::string& typed() const { return typed_; }

  void set_filter(std::size_t index);
  void set_show_hidden(bool show);
  bool enter_directory(const std::filesystem::path& dir);  // false (and error()) if it is none
  void up();                                               // the parent directory
  void refresh();

  // A click on an entry: a directory is entered, a file's name goes into the path field.
  void select(const FileEntry& entry);
  // Enter or OK on the path field (or a double-click on a file): a directory typed is entered
  // (nullopt), an existing file or (for save) any new name is the choice. For open, a name
  // that does not exist is refused (nullopt, error()).
  std::optional<std::filesystem::path> accept();

 private:
  std::filesystem::path directory_;
  std::vector<FileFilter> filters_;
  std::size_t filter_ = 0;
  Purpose purpose_;
  std::string default_extension_;
  bool show_hidden_ = false;
  std::string typed_;
  std::vector<FileEntry> entries_;
  std::string error_;
};

}  // namespace sfgm::studio
