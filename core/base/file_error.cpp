// FileIssue and FileError (file_error.hpp).
#include "core/base/file_error.hpp"

#include <cstdint>
#include <cstdio>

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

}  // namespace sfgm
