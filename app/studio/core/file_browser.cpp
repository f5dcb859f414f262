#include "app/studio/core/file_browser.hpp"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <system_error>

namespace sfgm::studio {
namespace fs = std::filesystem;
namespace {

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

bool name_less(const FileEntry& a, const FileEntry& b) {
  const std::string la = lower(a.name), lb = lower(b.name);
  return la != lb ? la < lb : a.name < b.name;
}

}  // namespace

bool matches_filter(const std::string& name, const std::vector<std::string>& extensions) {
  if (extensions.empty()) return true;
  const std::string n = lower(name);
  // ".jsonl" must not pass as ".json": compare whole suffixes, not prefixes of them.
  return std::any_of(extensions.begin(), extensions.end(), [&](const std::string& ext) {
    return n.size() > ext.size() && n.compare(n.size() - ext.size(), ext.size(), ext) == 0;
  });
}

std::vector<FileEntry> list_directory(const fs::path& dir, const std::vector<std::string>& extensions, bool show_hidden,
                                      std::string& error) {
  error.clear();
  std::vector<FileEntry> dirs, files;
  std::error_code ec;
  fs::directory_iterator it(dir, fs::directory_options::skip_permission_denied, ec);
  if (ec) {
    error = "cannot list " + dir.string() + ": " + ec.message();
    return {};
  }
  for (const fs::directory_entry& e : it) {
    FileEntry entry;
    entry.name = e.path().filename().string();
    if (!show_hidden && !entry.name.empty() && entry.name[0] == '.') continue;
    std::error_code type_ec;
    entry.directory = e.is_directory(type_ec);  // follows symbolic links
    if (entry.directory) {
      dirs.push_back(std::move(entry));
      continue;
    }
    if (!matches_filter(entry.name, extensions)) continue;
    entry.size_bytes = e.is_regular_file(type_ec) ? e.file_size(type_ec) : 0;
    if (type_ec) entry.size_bytes = 0;
    files.push_back(std::move(entry));
  }
  std::sort(dirs.begin(), dirs.end(), name_less);
  std::sort(files.begin(), files.end(), name_less);
  dirs.insert(dirs.end(), files.begin(), files.end());
  return dirs;
}

fs::path resolve_typed_path(const fs::path& dir, const std::string& typed) {
  fs::path p;
  if (typed == "~" || typed.rfind("~/", 0) == 0) {
    const char* home = std::getenv("HOME");
    p = fs::path(home != nullptr ? home : "/") / typed.substr(typed.size() > 1 ? 2 : 1);
  } else {
    p = fs::path(typed);
  }
  if (p.is_relative()) p = dir / p;
  p = p.lexically_normal();
  // "dir/" normalises to "dir/" with an empty file name; keep the directory itself.
  if (!p.has_filename() && p.has_parent_path() && p != p.root_path()) p = p.parent_path();
  return p;
}

FileBrowser::FileBrowser(fs::path dir, std::vector<FileFilter> filters, Purpose purpose, std::string default_extension)
    : filters_(std::move(filters)), purpose_(purpose), default_extension_(std::move(default_extension)) {
  if (filters_.empty()) filters_.push_back({"All files", {}});
  std::error_code ec;
  if (dir.empty()) dir = fs::current_path(ec);
  directory_ = resolve_typed_path(fs::current_path(ec), dir.string());
  if (!fs::is_directory(directory_, ec)) directory_ = fs::current_path(ec);
  refresh();
}

void FileBrowser::refresh() {
  entries_ = list_directory(directory_, filters_[filter_].extensions, show_hidden_, error_);
}

void FileBrowser::set_filter(std::size_t index) {
  filter_ = std::min(index, filters_.size() - 1);
  refresh();
}

void FileBrowser::set_show_hidden(bool show) {
  show_hidden_ = show;
  refresh();
}

bool FileBrowser::enter_directory(const fs::path& dir) {
  const fs::path target = resolve_typed_path(directory_, dir.string());
  std::error_code ec;
  if (!fs::is_directory(target, ec)) {
    error_ = target.string() + " is not a directory";
    return false;
  }
  directory_ = target;
  refresh();
  return true;
}

void FileBrowser::up() {
  if (directory_.has_parent_path() && directory_ != directory_.root_path()) enter_directory(directory_.parent_path());
}

void FileBrowser::select(const FileEntry& entry) {
  if (entry.directory) {
    enter_directory(directory_ / entry.name);
    return;
  }
  typed_ = entry.name;
  error_.clear();
}

std::optional<fs::path> FileBrowser::accept() {
  if (typed_.empty()) {
    error_ = "type a name or pick a file";
    return std::nullopt;
  }
  fs::path target = resolve_typed_path(directory_, typed_);
  std::error_code ec;
  if (fs::is_directory(target, ec)) {
    enter_directory(target);
    typed_.clear();
    return std::nullopt;
  }
  if (purpose_ == Purpose::open) {
    if (!fs::exists(target, ec)) {
      error_ = "no such file: " + target.string();
      return std::nullopt;
    }
    return target;
  }
  if (!default_extension_.empty() && !target.has_extension()) target += default_extension_;
  if (!fs::is_directory(target.parent_path(), ec)) {
    error_ = "no such directory: " + target.parent_path().string();
    return std::nullopt;
  }
  return target;
}

}  // namespace sfgm::studio
