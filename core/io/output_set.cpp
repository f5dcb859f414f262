#include "core/io/output_set.hpp"

#include <fcntl.h>
#include <signal.h>
#include <stdio.h>  // renameat2
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstring>
#include <sstream>

#include "core/io/atomic_file.hpp"
#include "core/io/json_reader.hpp"
#include "core/io/output_path.hpp"

namespace sfgm {
namespace fs = std::filesystem;
namespace {

constexpr const char* kManifest = "MANIFEST";
constexpr const char* kSetList = ".sfgm-outputs";  // the files of an OutputDirectory's set

[[noreturn]] void fail(const fs::path& path, const std::string& what, int error) {
  throw FileError(path.string(), what + ": " + std::strerror(error));
}

// "out/" and "out/." name the folder "out": its parent is where the staging sibling goes.
fs::path folder_path(const fs::path& p) {
  fs::path a = fs::absolute(p).lexically_normal();
  if (!a.has_filename()) a = a.parent_path();
  return a;
}

void sync_directory(const fs::path& dir) {
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;
  ::fsync(fd);
  ::close(fd);
}

// A new staging directory "<target name>.set-tmp.<pid>.<n>" beside `target`.
fs::path make_stage(const fs::path& target) {
  static std::atomic<unsigned> counter{0};
  const fs::path stage = target.parent_path() /
                         (target.filename().string() + std::string(kStagingSuffix) +
                          std::to_string(static_cast<long>(::getpid())) + "." + std::to_string(counter.fetch_add(1)));
  if (::mkdir(stage.c_str(), 0755) != 0)
    fail(target,
         "cannot be written: cannot create " + stage.filename().string() + " in " + target.parent_path().string(),
         errno);
  return stage;
}

// Staging directories of `target` whose process is gone (killed mid-way).
std::vector<fs::path> stale_stages(const fs::path& target) {
  std::vector<fs::path> out;
  const std::string prefix = target.filename().string() + std::string(kStagingSuffix);
  std::error_code ec;
  for (const fs::directory_entry& e : fs::directory_iterator(target.parent_path(), ec)) {
    const std::string name = e.path().filename().string();
    if (name.compare(0, prefix.size(), prefix) != 0) continue;
    const long pid = std::strtol(name.c_str() + prefix.size(), nullptr, 10);
    if (pid > 0 && ::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH) out.push_back(e.path());
  }
  return out;
}

mode_t mode_of(const fs::path& file, mode_t fallback) {
  struct stat s {};
  return ::stat(file.c_str(), &s) == 0 ? (s.st_mode & 07777) : fallback;
}

// Saving through a symbolic link replaces the file it points to and keeps the link.
fs::path resolved(const fs::path& file) {
  std::error_code ec;
  if (!fs::is_symlink(file, ec)) return file;
  const fs::path real = fs::weakly_canonical(file, ec);
  return ec ? file : real;
}

// The manifest's lines: "put NAME" (a staged file to move into place) and "drop NAME" (a
// file of the set that this run did not write, such as the validation curve of an earlier
// training with validation: left beside the new policy it would describe another run).
constexpr std::string_view kPut = "put ", kDrop = "drop ";

// Moves every file the manifest of `stage` puts into the stage's folder, removes the ones it
// drops, then removes the stage.
void publish_staged_files(const fs::path& stage) {
  std::istringstream lines(read_file(stage / kManifest));
  for (std::string line; std::getline(lines, line);) {
    std::error_code ec;
    if (line.compare(0, kDrop.size(), kDrop) == 0) {
      fs::remove(resolved(stage.parent_path() / line.substr(kDrop.size())), ec);
      continue;
    }
    const std::string name = line.compare(0, kPut.size(), kPut) == 0 ? line.substr(kPut.size()) : line;
    const fs::path from = stage / name, to = resolved(stage.parent_path() / name);
    if (!fs::exists(from, ec)) continue;  // moved before a kill
    if (::rename(from.c_str(), to.c_str()) == 0) continue;
    if (errno != EXDEV) fail(to, "cannot replace file", errno);
    write_file_atomically(to, read_file(from));  // a link to another file system
    fs::remove(from, ec);
  }
  sync_directory(stage.parent_path());
  std::error_code ec;
  fs::remove_all(stage, ec);
}

// Writes `file` in `stage`, a failure named by the file the user asked for, not the temporary.
void write_staged(const fs::path& stage, const std::string& name, const fs::path& shown, std::string_view content) {
  try {
    write_file_atomically(stage / name, content);
  } catch (const std::runtime_error&) {
    const int error = errno;
    fail(shown, "cannot be written", error);
  }
}

// An existing output directory is swapped with the new set by a rename and then deleted
// with the old set in it: refused now, before any work, when either cannot happen.
void check_replaceable(const fs::path& dir) {
  if (is_mount_point(dir))
    throw FileError(dir.string(),
                    "is a mount point: the new set replaces the whole directory by a rename, which a "
                    "mount point refuses; give a directory inside it, e.g. " +
                        (dir / "report").string());
  const fs::path probe = dir / (".sfgm-probe." + std::to_string(static_cast<long>(::getpid())));
  const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0600);
  if (fd < 0) fail(dir, "cannot be written: the directory is not writable", errno);
  ::close(fd);
  ::unlink(probe.c_str());
}

}  // namespace

OutputDirectory::OutputDirectory(fs::path dir, std::string marker)
    : dir_(resolved(folder_path(dir))), marker_(std::move(marker)) {
  std::error_code ec;
  check_not_dangling(dir_);
  if (fs::exists(dir_, ec)) {
    if (!fs::is_directory(dir_, ec)) throw FileError(dir_.string(), "exists and is not a directory");
    if (!fs::is_empty(dir_, ec) && !fs::exists(dir_ / marker_, ec) && !fs::exists(dir_ / kSetList, ec))
      throw FileError(dir_.string(), "exists, is not empty and holds no " + marker_ +
                                         " of an earlier run; the whole directory is replaced, so give a new or "
                                         "empty one");
    check_replaceable(dir_);
  }
  fs::create_directories(dir_.parent_path(), ec);
  if (!fs::is_directory(dir_.parent_path()))
    throw FileError(dir_.string(), "cannot be written: cannot create directory " + dir_.parent_path().string() +
                                       (ec ? " (" + ec.message() + ")" : std::string()));
  for (const fs::path& stale : stale_stages(dir_)) fs::remove_all(stale, ec);
  stage_ = make_stage(dir_);
}

OutputDirectory::~OutputDirectory() {
  std::error_code ec;
  if (!committed_) fs::remove_all(stage_, ec);
}

void OutputDirectory::write(const std::string& name, std::string_view content) {
  write_staged(stage_, name, dir_ / name, content);
  written_.push_back(name);
}

void OutputDirectory::commit() {
  std::error_code ec;
  const bool replace = fs::exists(dir_, ec);
  std::string manifest;
  for (const std::string& name : written_) manifest += name + "\n";
  write_staged(stage_, kSetList, dir_ / kSetList, manifest);
  if (replace) {
    // Carried over: what the user put in DIR, not the files of the earlier set (an old
    // figure of a scenario no longer evaluated).
    std::vector<std::string> old_set{kSetList};
    if (fs::exists(dir_ / kSetList, ec)) {
      std::istringstream names(read_file(dir_ / kSetList));
      for (std::string name; std::getline(names, name);) old_set.push_back(name);
    }
    for (const fs::directory_entry& e : fs::directory_iterator(dir_)) {
      const std::string name = e.path().filename().string();
      if (std::find(written_.begin(), written_.end(), name) != written_.end()) continue;
      if (std::find(old_set.begin(), old_set.end(), name) != old_set.end()) continue;
      fs::create_hard_link(e.path(), stage_ / name, ec);
      if (ec) fs::copy(e.path(), stage_ / name, fs::copy_options::recursive | fs::copy_options::copy_symlinks);
    }
  }
  sync_directory(stage_);
  if (replace) {
    if (::renameat2(AT_FDCWD, stage_.c_str(), AT_FDCWD, dir_.c_str(), RENAME_EXCHANGE) != 0) {
      if (errno != EINVAL && errno != ENOSYS) fail(dir_, "cannot replace directory", errno);
      // A file system without the exchange: two renames, the old set kept until the new is in place.
      const fs::path old = dir_.string() + std::string(kStagingSuffix) + "old." + std::to_string(::getpid());
      if (::rename(dir_.c_str(), old.c_str()) != 0) fail(dir_, "cannot replace directory", errno);
      if (::rename(stage_.c_str(), dir_.c_str()) != 0) {
        const int error = errno;
        ::rename(old.c_str(), dir_.c_str());
        fail(dir_, "cannot replace directory", error);
      }
      stage_ = old;
    }
  } else if (::rename(stage_.c_str(), dir_.c_str()) != 0) {
    fail(dir_, "cannot create directory", errno);
  }
  committed_ = true;
  sync_directory(dir_.parent_path());
  if (replace) fs::remove_all(stage_, ec);  // now the old set
}

OutputFiles::OutputFiles(std::vector<fs::path> files) : files_(std::move(files)) {
  for (fs::path& f : files_) f = fs::absolute(f).lexically_normal();
  recover_output_files(files_.front());
  stage_ = make_stage(files_.front());
}

OutputFiles::~OutputFiles() {
  std::error_code ec;
  if (!committed_) fs::remove_all(stage_, ec);
}

void OutputFiles::write(const fs::path& file, std::string_view content) {
  const fs::path target = fs::absolute(file).lexically_normal();
  const std::string name = target.filename().string();
  write_staged(stage_, name, target, content);
  ::chmod((stage_ / name).c_str(), mode_of(resolved(target), 0644));  // the old file's mode
  written_.push_back(name);
}

void OutputFiles::commit() {
  std::string manifest;
  for (const std::string& name : written_) manifest += std::string(kPut) + name + "\n";
  for (const fs::path& f : files_) {
    const std::string name = f.filename().string();
    if (std::find(written_.begin(), written_.end(), name) == written_.end())
      manifest += std::string(kDrop) + name + "\n";
  }
  write_file_atomically(stage_ / kManifest, manifest);
  sync_directory(stage_);
  committed_ = true;  // from here the staged set is the new one: a failure leaves it to recover
  publish_staged_files(stage_);
}

void recover_output_files(const fs::path& first_file) {
  const fs::path target = fs::absolute(first_file).lexically_normal();
  std::error_code ec;
  for (const fs::path& stale : stale_stages(target)) {
    if (fs::exists(stale / kManifest, ec))
      publish_staged_files(stale);
    else
      fs::remove_all(stale, ec);
  }
}

}  // namespace sfgm
