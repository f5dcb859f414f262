#pragma once
// Numbers as text with a fixed count of decimals ("%.*f"), for tables, reports and SVG:
// one formatter, so the CLI metrics, report.md and its significance section round alike.
#include <cstdio>
#include <string>

namespace sfgm {

inline std::string fixed_decimals(double value, int decimals = 2) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
  return buffer;
}

}  // namespace sfgm
