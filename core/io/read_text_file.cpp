// Reading a file with a size cap (json_reader.hpp).
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstring>

#include "core/io/json_reader.hpp"

namespace sfgm {

std::string read_text_file(const std::string& file, std::size_t max_bytes) {
  // O_NONBLOCK: opening a FIFO nobody writes to returns at once (and then reads as empty)
  // instead of waiting forever; reads block again below.
  const int fd = ::open(file.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK);
  if (fd < 0) {
    if (errno == ENOENT) throw FileError(file, "no such file");
    throw FileError(file, std::string("cannot open file: ") + std::strerror(errno));
  }
  struct stat info {};
  if (::fstat(fd, &info) == 0 && S_ISDIR(info.st_mode)) {
    ::close(fd);
    throw FileError(file, "is a directory, not a file");
  }
  const std::string limit = "larger than the limit of " + std::to_string(max_bytes / (1024 * 1024)) + " MiB";
  if (S_ISREG(info.st_mode) && static_cast<std::uintmax_t>(info.st_size) > max_bytes) {
    ::close(fd);
    throw FileError(file, limit);
  }
  ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) & ~O_NONBLOCK);
  std::string text;
  char buffer[65536];
  for (;;) {
    const ssize_t n = ::read(fd, buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      const int error = errno;
      ::close(fd);
      throw FileError(file, std::string("cannot read file: ") + std::strerror(error));
    }
    if (n == 0) break;
    if (text.size() + static_cast<std::size_t>(n) > max_bytes) {
      ::close(fd);
      throw FileError(file, limit);
    }
    text.append(buffer, static_cast<std::size_t>(n));
  }
  ::close(fd);
  return text;
}

}  // namespace sfgm
