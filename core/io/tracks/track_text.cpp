#include "core/io/tracks/track_text.hpp"

#include <charconv>
#include <cmath>

namespace sfgm::track_text {

namespace {
constexpr std::size_t kMaxIssues = 20;  // a wrong format gives one per line: the first few tell
}

std::vector<std::vector<std::string_view>> split_lines(std::string_view text) {
  std::vector<std::vector<std::string_view>> lines;
  for (std::size_t start = 0; start < text.size();) {
    std::size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    const std::string_view line = text.substr(start, end - start);
    std::vector<std::string_view> fields;
    for (std::size_t i = 0; i < line.size();) {
      while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r')) ++i;
      const std::size_t begin = i;
      while (i < line.size() && line[i] != ' ' && line[i] != '\t' && line[i] != '\r') ++i;
      if (i > begin) fields.push_back(line.substr(begin, i - begin));
    }
    lines.push_back(std::move(fields));
    start = end + 1;
  }
  return lines;
}

FieldKind read_field(std::string_view field, double& value) {
  if (field == "?" || field == "nan" || field == "NaN" || field == "NAN" || field == "-nan") return FieldKind::unknown;
  const char* first = field.data();
  if (!field.empty() && field.front() == '+') ++first;
  const auto [end, ec] = std::from_chars(first, field.data() + field.size(), value);
  if (ec != std::errc() || end != field.data() + field.size()) return FieldKind::bad;
  if (std::isnan(value)) return FieldKind::unknown;
  return std::isfinite(value) ? FieldKind::number : FieldKind::bad;
}

void LineErrors::add(std::size_t line, const std::string& message) {
  if (issues_.size() >= kMaxIssues) {
    ++dropped_;
    return;
  }
  issues_.push_back({file_, "", line, 0, message});
}

void LineErrors::throw_if_any() const {
  if (issues_.empty()) return;
  std::vector<FileIssue> all = issues_;
  if (dropped_ > 0) all.push_back({file_, "", 0, 0, "and " + std::to_string(dropped_) + " more problems like these"});
  throw FileError(std::move(all));
}

bool read_numbers(const std::vector<std::string_view>& fields, std::size_t line, LineErrors& errors,
                  std::vector<double>& out, bool& unknown) {
  out.assign(fields.size(), 0.0);
  unknown = false;
  for (std::size_t i = 0; i < fields.size(); ++i) {
    const FieldKind kind = read_field(fields[i], out[i]);
    if (kind == FieldKind::unknown) {
      unknown = true;
      out[i] = std::nan("");  // so a caller can tell which field it was
    }
    if (kind == FieldKind::bad) {
      errors.add(line, "field " + std::to_string(i + 1) + " is \"" + escape_control(fields[i]) +
                           "\", expected a finite number (or ? for an unknown value)");
      return false;
    }
  }
  return true;
}

bool whole(double v) { return std::isfinite(v) && v == std::floor(v) && std::abs(v) < 9.0e15; }

}  // namespace sfgm::track_text
