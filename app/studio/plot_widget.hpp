#pragma once
// A line plot with axes: y ticks and values at 1-2-5 steps with a faint grid, x ticks in the
// caller's units (episodes, frames), the series, an optional moving average drawn over it,
// an optional marker (the frame shown) and a hover readout. ImGui 1.86 has only PlotLines,
// which has neither axes nor values.
#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "app/studio/core/plot_axes.hpp"
#include "core/draw/debug_draw.hpp"

namespace sfgm::studio {

struct PlotStyle {
  std::string title;   // drawn on a line of its own above the curves
  std::string x_unit;  // "episode", "frame"
  std::string value_format = "%.2f";
  float height_px = 80.0f;
  double x_first = 1.0;          // x of element 0 (episodes count from 1)
  double x_step = 1.0;           // x per element
  bool y_from_zero = false;      // the y axis starts at 0 (magnitudes)
  bool y_unit_interval = false;  // the y axis is 0..1 (rates)
  int moving_average = 0;        // window; 0: none
  long marker = -1;              // element marked by a vertical line; -1: none
  Color colour{0.55f, 0.75f, 1.0f, 1.0f};
};

// What was drawn (PlotDrawn, core/plot_axes.hpp), for --info and tests.
PlotDrawn draw_plot(const char* id, const std::vector<float>& values, const PlotStyle& style);

// One curve of a plot of several.
struct PlotSeries {
  std::string label;  // named in the legend, in its colour, with its last value
  std::vector<float> values;
  Color colour;
};
// Several curves on the same axes (style.colour unused), each in its own colour, with a legend
// on the title line: "title  easy 0.71  hard 0.29 ..."; every series has the same x (element i
// of each at x_first + i x_step).
PlotDrawn draw_plot(const char* id, const std::vector<PlotSeries>& series, const PlotStyle& style);

}  // namespace sfgm::studio
