#include "core/io/text_escape.hpp"

#include <algorithm>

namespace sfgm {
namespace {

// U+0085, U+2028 and U+2029 in UTF-8: line breaks to many readers (CSV, editors, JSON).
std::size_t unicode_break_at(std::string_view text, std::size_t i) {
  if (text.compare(i, 2, "\xC2\x85") == 0) return 2;
  if (text.compare(i, 3, "\xE2\x80\xA8") == 0 || text.compare(i, 3, "\xE2\x80\xA9") == 0) return 3;
  return 0;
}

bool is_control(char c) { return static_cast<unsigned char>(c) < 0x20 || c == 0x7f; }

}  // namespace

std::string csv_field(std::string_view text) {
  const bool formula = !text.empty() && std::string_view("=+-@\t\r").find(text.front()) != std::string_view::npos;
  bool quote = !text.empty() && (text.front() == ' ' || text.back() == ' ');
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    quote = quote || c == ',' || c == '"' || c == '\n' || c == '\r' || unicode_break_at(text, i) != 0;
  }
  std::string body = formula ? "'" : "";
  body += text;
  if (!quote) return body;
  std::string out = "\"";
  for (const char c : body) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + '"';
}

std::string xml_text(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    const auto u = static_cast<unsigned char>(c);
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      default:
        if (u < 0x20 && c != '\t' && c != '\n' && c != '\r')
          out += "\xEF\xBF\xBD";  // U+FFFD: XML 1.0 has no way to write these characters
        else
          out += c;
    }
  }
  return out;
}

std::string markdown_cell(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (const std::size_t n = unicode_break_at(text, i)) {
      out += ' ';
      i += n - 1;
    } else if (c == '|' || c == '\\' || c == '[' || c == ']' || c == '`') {
      out += '\\';
      out += c;
    } else if (c == '<') {
      out += "&lt;";
    } else if (c == '>') {
      out += "&gt;";
    } else if (c == '&') {
      out += "&amp;";
    } else if (is_control(c)) {
      out += ' ';
    } else {
      out += c;
    }
  }
  return out;
}

std::string markdown_code(std::string_view text) {
  std::string body;
  std::size_t run = 0, longest = 0;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    run = c == '`' ? run + 1 : 0;
    longest = std::max(longest, run);
    if (const std::size_t n = unicode_break_at(text, i)) {
      body += ' ';
      i += n - 1;
    } else {
      body += is_control(c) ? ' ' : c;
    }
  }
  // A span that starts or ends with a backtick needs a space inside the fence (CommonMark).
  const bool pad = !body.empty() && (body.front() == '`' || body.back() == '`');
  const std::string fence(longest + 1, '`');
  return fence + (pad ? " " : "") + body + (pad ? " " : "") + fence;
}

std::string markdown_link_target(std::string_view file) {
  static const char* const kHex = "0123456789ABCDEF";
  std::string out;
  for (const char c : file) {
    const auto u = static_cast<unsigned char>(c);
    const bool plain = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                       std::string_view("-._~/").find(c) != std::string_view::npos;
    if (plain) {
      out += c;
    } else {
      out += '%';
      out += kHex[u >> 4];
      out += kHex[u & 15];
    }
  }
  return out;
}

}  // namespace sfgm
