#include "app/studio/core/frame_jump.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace sfgm::studio {
namespace {

std::string trimmed(const std::string& s) {
  const auto first = s.find_first_not_of(" \t");
  if (first == std::string::npos) return "";
  return s.substr(first, s.find_last_not_of(" \t") - first + 1);
}

std::string range_text(const std::vector<double>& times) {
  char b[96];
  std::snprintf(b, sizeof b, "frames 0-%zu, 0-%.2f s", times.size() - 1, times.back());
  return b;
}

// The whole of `text` as a number (strtod), or none.
std::optional<double> number_of(const std::string& text) {
  if (text.empty()) return std::nullopt;
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (end != text.c_str() + text.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

}  // namespace

JumpResult resolve_jump(const std::string& typed, const std::vector<double>& frame_times) {
  const std::string text = trimmed(typed);
  if (frame_times.empty()) return {std::nullopt, "no frames to jump to"};
  const std::string range = range_text(frame_times);
  const std::string invalid =
      "'" + text + "' is neither a frame number (123) nor a time (12.5s); this episode has " + range;
  if (text.empty()) return {std::nullopt, "type a frame number (123) or a time (12.5s); this episode has " + range};
  const bool time = text.back() == 's' || text.back() == 'S';
  const std::optional<double> v = number_of(trimmed(time ? text.substr(0, text.size() - 1) : text));
  if (!v) return {std::nullopt, invalid};
  char b[128];
  if (time) {
    if (*v < 0.0 || *v > frame_times.back() + 1e-9) {
      std::snprintf(b, sizeof b, "%.2f s is outside this episode (%s)", *v, range.c_str());
      return {std::nullopt, b};
    }
    const auto it = std::lower_bound(frame_times.begin(), frame_times.end(), *v - 1e-9);
    const auto k = static_cast<std::size_t>(it - frame_times.begin());
    std::snprintf(b, sizeof b, "frame %zu (t = %.2f s)", k, frame_times[k]);
    return {k, b};
  }
  if (*v != std::floor(*v)) return {std::nullopt, invalid};
  if (*v < 0.0 || *v > static_cast<double>(frame_times.size() - 1)) {
    std::snprintf(b, sizeof b, "frame %.0f is outside this episode (%s)", *v, range.c_str());
    return {std::nullopt, b};
  }
  const auto k = static_cast<std::size_t>(*v);
  std::snprintf(b, sizeof b, "frame %zu (t = %.2f s)", k, frame_times[k]);
  return {k, b};
}

}  // namespace sfgm::studio
