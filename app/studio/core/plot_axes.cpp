#include "app/studio/core/plot_axes.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace sfgm::studio {

double nice_step(double lo, double hi, int max_ticks) {
  const double span = std::abs(hi - lo);
  if (!(span > 0.0) || !std::isfinite(span)) return 1.0;
  const double raw = span / std::max(max_ticks - 1, 1);
  const double decade = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * decade >= raw * (1.0 - 1e-9)) return m * decade;
  return 10.0 * decade;
}

std::vector<double> nice_ticks(double lo, double hi, int max_ticks) {
  if (lo > hi) std::swap(lo, hi);
  if (!(hi > lo)) return {lo};
  const double step = nice_step(lo, hi, max_ticks);
  std::vector<double> ticks;
  const double first = std::ceil(lo / step - 1e-9);
  // Multiples of the step, not a running sum, so no error piles up along the axis.
  for (double k = first; k * step <= hi + step * 1e-9; k += 1.0) ticks.push_back(k == 0.0 ? 0.0 : k * step);
  return ticks;
}

std::string tick_label(double value, double step) {
  const int decimals = step >= 1.0 ? 0 : static_cast<int>(std::ceil(-std::log10(step) - 1e-9));
  char text[32];
  std::snprintf(text, sizeof text, "%.*f", std::clamp(decimals, 0, 6), value);
  return text;
}

std::vector<float> moving_average(const std::vector<float>& values, int window) {
  std::vector<float> out(values.size());
  const auto w = static_cast<std::size_t>(std::max(window, 1));
  double sum = 0.0;
  for (std::size_t i = 0; i < values.size(); ++i) {
    sum += values[i];
    if (i >= w) sum -= values[i - w];
    out[i] = static_cast<float>(sum / static_cast<double>(std::min(i + 1, w)));
  }
  return out;
}

std::array<double, 2> plot_y_range(const std::vector<float>& values, bool from_zero, bool unit_interval) {
  auto [lo_it, hi_it] = std::minmax_element(values.begin(), values.end());
  double lo = *lo_it, hi = *hi_it;
  if (from_zero) lo = std::min(lo, 0.0);
  if (unit_interval) {
    lo = -0.05;
    hi = 1.05;
  }
  if (hi - lo < 1e-9) {
    hi += 0.5 + std::abs(hi) * 0.05;
    lo -= from_zero ? 0.0 : 0.5 + std::abs(lo) * 0.05;
  } else if (!unit_interval) {
    hi += (hi - lo) * 0.05;
    if (!from_zero || lo < 0.0) lo -= (hi - lo) * 0.05;
  }
  return {lo, hi};
}

}  // namespace sfgm::studio
