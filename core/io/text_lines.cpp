#include "core/io/text_lines.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstring>

#include "core/base/file_error.hpp"

namespace sfgm {
namespace {

constexpr std::size_t kBlockBytes = 1 << 20;

std::string mib(std::size_t bytes) { return std::to_string(bytes / (1024 * 1024)) + " MiB"; }

}  // namespace

TextLines::TextLines(std::string file, std::size_t max_bytes, std::size_t max_line_bytes)
    : file_(std::move(file)), max_bytes_(max_bytes), max_line_bytes_(max_line_bytes) {
  // O_NONBLOCK: opening a FIFO nobody writes to returns at once (and then reads as empty)
  // instead of waiting forever; reads block again below.
  fd_ = ::open(file_.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK);
  if (fd_ < 0) {
    if (errno == ENOENT) throw FileError(file_, "no such file");
    throw FileError(file_, std::string("cannot open file: ") + std::strerror(errno));
  }
  struct stat info {};
  const bool stated = ::fstat(fd_, &info) == 0;
  if (stated && S_ISDIR(info.st_mode)) {
    ::close(fd_);
    throw FileError(file_, "is a directory, not a file");
  }
  if (stated && S_ISREG(info.st_mode) && static_cast<std::uintmax_t>(info.st_size) > max_bytes_) {
    ::close(fd_);
    throw FileError(file_, "larger than the limit of " + mib(max_bytes_));
  }
  ::fcntl(fd_, F_SETFL, ::fcntl(fd_, F_GETFL) & ~O_NONBLOCK);
}

TextLines::~TextLines() {
  if (fd_ >= 0) ::close(fd_);
}

bool TextLines::fill() {
  buffer_.resize(kBlockBytes);
  for (;;) {
    const ssize_t n = ::read(fd_, buffer_.data(), buffer_.size());
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw FileError(file_, std::string("cannot read file: ") + std::strerror(errno));
    buffer_.resize(static_cast<std::size_t>(n));
    at_ = 0;
    read_ += static_cast<std::size_t>(n);
    if (read_ > max_bytes_) throw FileError(file_, "larger than the limit of " + mib(max_bytes_));
    return n > 0;
  }
}

bool TextLines::next(std::string& line) {
  line.clear();
  if (ended_) return false;
  bool any = false;
  for (;;) {
    if (at_ >= buffer_.size() && !fill()) {
      ended_ = true;
      if (!any) return false;
      break;  // a last line without "\n"
    }
    any = true;
    const char* begin = buffer_.data() + at_;
    const std::size_t left = buffer_.size() - at_;
    const void* newline = std::memchr(begin, '\n', left);
    const std::size_t take = newline ? static_cast<std::size_t>(static_cast<const char*>(newline) - begin) : left;
    if (const void* nul = std::memchr(begin, '\0', take))
      throw FileError(
          {{file_, "", line_ + 1, line.size() + static_cast<std::size_t>(static_cast<const char*>(nul) - begin) + 1,
            "a NUL byte: this is not a JSON text (binary data, or a file filled with zeros?)"}});
    if (line.size() + take > max_line_bytes_)
      throw FileError({{file_, "", line_ + 1, 1, "line longer than the limit of " + mib(max_line_bytes_)}});
    line.append(begin, take);
    at_ += take + (newline ? 1 : 0);
    if (newline) break;
  }
  if (!line.empty() && line.back() == '\r') line.pop_back();
  ++line_;
  return true;
}

}  // namespace sfgm
