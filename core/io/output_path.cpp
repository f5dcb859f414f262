#include "core/io/output_path.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

#include "core/io/json_reader.hpp"

namespace sfgm {

bool is_mount_point(const std::filesystem::path& path) {
  struct statx x {};
  if (::statx(AT_FDCWD, path.c_str(), AT_SYMLINK_NOFOLLOW, STATX_INO, &x) != 0) return false;
  if ((x.stx_attributes_mask & STATX_ATTR_MOUNT_ROOT) != 0) return (x.stx_attributes & STATX_ATTR_MOUNT_ROOT) != 0;
  // A kernel older than 5.8: another device than its folder's (a bind mount of the same
  // file system is then not seen), or its own parent (/).
  struct stat self {
  }, parent{};
  const std::filesystem::path up = std::filesystem::absolute(path).lexically_normal().parent_path();
  if (::lstat(path.c_str(), &self) != 0 || ::stat(up.c_str(), &parent) != 0) return false;
  return self.st_dev != parent.st_dev || self.st_ino == parent.st_ino;
}

void check_not_dangling(const std::filesystem::path& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::is_symlink(path, ec) || fs::exists(path, ec)) return;
  const fs::path target = fs::read_symlink(path, ec);
  throw FileError(path.string(), "is a symbolic link to " + target.string() +
                                     ", which does not exist (or is a loop of links); create the target or give "
                                     "another path");
}

void check_output_path(const std::string& output, const std::vector<std::string>& inputs) {
  namespace fs = std::filesystem;
  std::error_code ec;
  for (const std::string& input : inputs) {
    const bool same = fs::exists(output, ec) ? fs::equivalent(output, input, ec)
                                             : fs::weakly_canonical(output, ec) == fs::weakly_canonical(input, ec);
    if (same) throw FileError(output, "is also an input (" + input + "); the output would replace it");
  }
  if (output.empty() || !fs::path(output).has_filename() || fs::is_directory(output, ec))
    throw FileError(output, "is a directory; give a file name to write");
  check_not_dangling(output);
  if (fs::exists(output, ec) && is_mount_point(output))
    throw FileError(output, "is a mount point: it cannot be replaced by a rename, as every save is; give another path");
  fs::path dir = fs::path(output).parent_path();
  if (dir.empty()) dir = ".";
  if (!fs::is_directory(dir, ec)) throw FileError(output, "cannot be written: no directory " + dir.string());
  // A file actually created and removed: access(W_OK) says yes to root on /proc and the like,
  // where the save after the work would then fail.
  const fs::path probe = dir / (".sfgm-probe." + std::to_string(static_cast<long>(::getpid())));
  const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0600);
  if (fd < 0)
    throw FileError(output,
                    "cannot be written: directory " + dir.string() + " is not writable (" + std::strerror(errno) + ")");
  ::close(fd);
  ::unlink(probe.c_str());
  if (fs::exists(output, ec) && ::access(output.c_str(), W_OK) != 0 && !fs::is_symlink(output, ec))
    throw FileError(output, "cannot be written: the file is read-only");
}

}  // namespace sfgm
