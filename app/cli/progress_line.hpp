#pragma once
// A progress line on stderr during long work (an evaluation's trials, an episode's simulated
// seconds): done / total, elapsed time and the
// time left at the pace so far. On a terminal the line is redrawn in place (at most 5 times a
// second); with --progress and stderr not a terminal (a log), one line per 5 % instead. Wall
// times go to stderr only, never into an output file (those stay deterministic).
#include <chrono>
#include <cstddef>
#include <string>

namespace sfgm::cli {

class ProgressLine {
 public:
  // Shown when stderr is a terminal or when `forced` (--progress); `unit` names what is counted.
  ProgressLine(std::string what, bool forced, std::string unit = "trials");
  ProgressLine(const ProgressLine&) = delete;
  ProgressLine& operator=(const ProgressLine&) = delete;
  ~ProgressLine();  // ends the terminal's line

  bool shown() const { return shown_; }
  void update(std::size_t done, std::size_t total);

 private:
  std::string what_, unit_;
  bool shown_ = false, terminal_ = false, drawn_ = false;
  std::chrono::steady_clock::time_point start_, last_draw_;
  std::size_t last_step_ = 0;
};

// "1:02" or "1:02:03" (hours:)minutes:seconds, whole seconds.
std::string clock_text(double seconds);

}  // namespace sfgm::cli
