// FileIssue, FileError and reading a file with a size cap (json_reader.hpp).
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>

#include "core/io/json_reader.hpp"

namespace sfgm {

namespace {

// The length of the well-formed UTF-8 sequence at text[i] (RFC 3629: no overlong forms, no
// surrogates, at most U+10FFFF) and its code point; 0 if the bytes there are not one.
std::size_t utf8_sequence(std::string_view text, std::size_t i, char32_t& code_point) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
  const unsigned char lead = byte(i);
  std::size_t n = 0;
  char32_t min = 0;
  if (lead >= 0xc2 && lead <= 0xdf) {
    n = 2, min = 0x80, code_point = lead & 0x1f;
  } else if (lead >= 0xe0 && lead <= 0xef) {
    n = 3, min = 0x800, code_point = lead & 0x0f;
  } else if (lead >= 0xf0 && lead <= 0xf4) {
    n = 4, min = 0x10000, code_point = lead & 0x07;
  } else {
    return 0;
  }
  if (i + n > text.size()) return 0;
  for (std::size_t k = 1; k < n; ++k) {
    if ((byte(i + k) & 0xc0) != 0x80) return 0;
    code_point = (code_point << 6) | (byte(i + k) & 0x3f);
  }
  if (code_point < min || code_point > 0x10ffff || (code_point >= 0xd800 && code_point <= 0xdfff)) return 0;
  return n;
}

// Code points that change how a terminal shows what follows: C1 controls and the
// bidirectional overrides and isolates (a name could otherwise print right-to-left).
bool reorders_or_controls(char32_t c) {
  return (c >= 0x80 && c <= 0x9f) || (c >= 0x202a && c <= 0x202e) || (c >= 0x2066 && c <= 0x2069) || c == 0x200e ||
         c == 0x200f || c == 0x061c;
}

}  // namespace

std::string escape_control(std::string_view text) {
  static const char* kHex = "0123456789abcdef";
  const auto hex_byte = [&](unsigned char c) { return std::string("\\x") + kHex[c >> 4] + kHex[c & 15]; };
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size();) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c < 0x80) {
      if (c == '\n')
        out += "\\n";
      else if (c == '\t')
        out += "\\t";
      else if (c == '\r')
        out += "\\r";
      else if (c < 0x20 || c == 0x7f)
        out += hex_byte(c);
      else
        out += text[i];
      ++i;
      continue;
    }
    char32_t code_point = 0;
    const std::size_t n = utf8_sequence(text, i, code_point);
    if (n == 0) {  // not UTF-8: shown as the byte it is
      out += hex_byte(c);
      ++i;
    } else if (reorders_or_controls(code_point)) {
      char buffer[16];
      std::snprintf(buffer, sizeof buffer, "\\u%04x", static_cast<unsigned>(code_point));
      out += buffer;
      i += n;
    } else {
      out.append(text.substr(i, n));
      i += n;
    }
  }
  return out;
}

std::string FileIssue::location() const {
  std::string at = line == 0 ? "" : "line " + std::to_string(line);
  if (line != 0 && column != 0) at += ", column " + std::to_string(column);
  if (!pointer.empty()) at += (at.empty() ? "" : ": ") + pointer;
  return at;
}

std::string FileIssue::str() const {
  const std::string at = location();
  return escape_control(at.empty() ? file + ": " + message : file + ": " + at + ": " + message);
}

namespace {

std::string join_issues(const std::vector<FileIssue>& issues) {
  std::string text;
  for (const FileIssue& issue : issues) text += (text.empty() ? "" : "\n") + issue.str();
  return text.empty() ? "invalid file" : text;
}

}  // namespace

FileError::FileError(std::vector<FileIssue> issues)
    : std::runtime_error(join_issues(issues)), issues_(std::move(issues)) {}

FileError::FileError(std::string file, std::string message)
    : FileError(std::vector<FileIssue>{{std::move(file), "", 0, 0, std::move(message)}}) {}

const std::string& FileError::file() const {
  static const std::string none;
  return issues_.empty() ? none : issues_.front().file;
}

std::size_t FileError::line() const { return issues_.empty() ? 0 : issues_.front().line; }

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
