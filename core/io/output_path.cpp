#include "core/io/output_path.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

#include "core/io/json_reader.hpp"

namespace sfgm {

void refuse_dangling_link(const std::string& output) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::is_symlink(output, ec) && !fs::exists(output, ec))
    throw FileError(output, "is a symbolic link to " + fs::read_symlink(output, ec).string() +
                                ", which does not exist: give an existing target or another path");
}

void check_output_path(const std::string& output, const std::vector<std::string>& inputs) {
  namespace fs = std::filesystem;
  std::error_code ec;
  refuse_dangling_link(output);
  for (const std::string& input : inputs) {
    const bool same = fs::exists(output, ec) ? fs::equivalent(output, input, ec)
                                             : fs::weakly_canonical(output, ec) == fs::weakly_canonical(input, ec);
    if (same) throw FileError(output, "is also an input (" + input + "); the output would replace it");
  }
  if (output.empty() || !fs::path(output).has_filename() || fs::is_directory(output, ec))
    throw FileError(output, "is a directory; give a file name to write");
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
