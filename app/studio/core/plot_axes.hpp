#pragma once
// The arithmetic of the studio's plots, without ImGui (unit-tested in tests/studio): tick
// positions at 1-2-5 steps, their labels and a trailing moving average.
#include <array>
#include <cstddef>
#include <string>
#include <vector>

namespace sfgm::studio {

// What a plot drew (its labels and boxes), for --info.
struct PlotDrawn {
  std::size_t points = 0;
  std::array<double, 2> y_range{};  // the y axis's bottom and top
  std::array<float, 4> area_px{};   // the curves' rectangle: x0, y0, x1, y1
  std::array<float, 4> title_px{};  // the title line's box, above the curves
  std::vector<std::string> y_labels;
  std::vector<std::string> x_labels;
  // A plot of several curves: each one's name, points, last value, colour and legend entry.
  struct Series {
    std::string label;
    std::size_t points = 0;
    double last = 0.0;
    std::array<float, 3> colour{};
    std::array<float, 4> legend_px{};
  };
  std::vector<Series> series;
};

// Ticks at a 1, 2 or 5 x 10^k step covering [lo, hi] with at most `max_ticks` inside it; the
// first at or above lo, the last at or below hi. lo == hi gives that single value.
std::vector<double> nice_ticks(double lo, double hi, int max_ticks);
double nice_step(double lo, double hi, int max_ticks);
// A tick's label with no more digits than the step needs ("0.25", "1500", "2k" not used).
std::string tick_label(double value, double step);
// Element i is the mean of values[max(0, i - window + 1) .. i].
std::vector<float> moving_average(const std::vector<float>& values, int window);

// The y axis's bottom and top for `values` (not empty): their range with 5 % head room, from
// 0 when `from_zero` (unless below it), -0.05..1.05 when `unit_interval` (so a rate of 1.00 is
// not on the top border); a flat series gets half a unit either side.
std::array<double, 2> plot_y_range(const std::vector<float>& values, bool from_zero, bool unit_interval);

}  // namespace sfgm::studio
