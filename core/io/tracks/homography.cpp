#include "core/io/tracks/homography.hpp"

#include <cmath>

#include "core/io/json_reader.hpp"
#include "core/io/tracks/track_text.hpp"

namespace sfgm {

std::optional<Vec2> Homography::apply(const Vec2& pixel) const {
  const double u = pixel.x(), v = pixel.y();
  const double x = h[0] * u + h[1] * v + h[2];
  const double y = h[3] * u + h[4] * v + h[5];
  const double w = h[6] * u + h[7] * v + h[8];
  if (!(std::abs(w) > 1e-12)) return std::nullopt;
  return Vec2(x / w, y / w);
}

Homography parse_homography(const std::string& text, const std::string& file) {
  track_text::LineErrors errors(file);
  Homography out;
  std::size_t count = 0;
  const auto lines = track_text::split_lines(text);
  for (std::size_t l = 0; l < lines.size(); ++l) {
    for (const std::string_view field : lines[l]) {
      double v = 0.0;
      if (track_text::read_field(field, v) != track_text::FieldKind::number) {
        errors.add(l + 1, "\"" + escape_control(field) + "\" is no finite number");
      } else if (count < 9) {
        out.h[count] = v;
      }
      ++count;
    }
  }
  errors.throw_if_any();
  if (count != 9)
    throw FileError(file, "a homography has 9 numbers (3 rows of 3), this file has " + std::to_string(count));
  return out;
}

Homography load_homography(const std::filesystem::path& file) {
  return parse_homography(read_text_file(file.string(), 1u << 16), file.string());
}

}  // namespace sfgm
