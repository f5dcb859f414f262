#include "app/cli/progress_line.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <utility>

namespace sfgm::cli {

std::string clock_text(double seconds) {
  const long long s = std::llround(std::max(0.0, seconds));
  char text[32];
  if (s >= 3600)
    std::snprintf(text, sizeof text, "%lld:%02lld:%02lld", s / 3600, s / 60 % 60, s % 60);
  else
    std::snprintf(text, sizeof text, "%lld:%02lld", s / 60, s % 60);
  return text;
}

ProgressLine::ProgressLine(std::string what, bool forced, std::string unit)
    : what_(std::move(what)),
      unit_(std::move(unit)),
      terminal_(isatty(STDERR_FILENO) != 0),
      start_(std::chrono::steady_clock::now()),
      last_draw_(start_) {
  shown_ = terminal_ || forced;
}

ProgressLine::~ProgressLine() {
  if (shown_ && terminal_ && drawn_) std::cerr << "\n";
}

void ProgressLine::update(std::size_t done, std::size_t total) {
  if (!shown_ || total == 0) return;
  const auto now = std::chrono::steady_clock::now();
  const std::size_t step = done * 20 / total;  // 5 % steps
  if (terminal_) {
    if (done < total && now - last_draw_ < std::chrono::milliseconds(200)) return;
  } else if (step == last_step_ && done < total) {
    return;
  }
  last_draw_ = now;
  last_step_ = step;
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const double left = done > 0 ? elapsed / static_cast<double>(done) * static_cast<double>(total - done) : 0.0;
  const std::string line = what_ + ": " + std::to_string(done) + "/" + std::to_string(total) + " " + unit_ +
                           "  elapsed " + clock_text(elapsed) + "  ETA " +
                           (done > 0 ? clock_text(left) : std::string("-"));
  if (terminal_)
    std::cerr << "\r" << line << "\x1b[K" << std::flush;  // clear what a longer line left
  else
    std::cerr << line << "\n";
  drawn_ = true;
}

}  // namespace sfgm::cli
