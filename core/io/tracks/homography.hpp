#pragma once
// A 3x3 planar homography (the data sets' H.txt): image pixels (u, v) to metres,
// [x y w]^T = H [u v 1]^T, then (x / w, y / w).
#include <array>
#include <filesystem>
#include <optional>
#include <string>

#include "core/base/vec2.hpp"

namespace sfgm {

struct Homography {
  std::array<double, 9> h{1, 0, 0, 0, 1, 0, 0, 0, 1};  // row-major
  // Nothing where the point maps to infinity (w = 0).
  std::optional<Vec2> apply(const Vec2& pixel) const;
};

// Nine numbers, three per line as the data sets write them (any whitespace is accepted).
Homography parse_homography(const std::string& text, const std::string& file);  // throws FileError
Homography load_homography(const std::filesystem::path& file);

}  // namespace sfgm
