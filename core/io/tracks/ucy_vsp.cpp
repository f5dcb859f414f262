// UCY .vsp splines (zara, students): a first line with the number of splines, then per spline
// a line "N - Num of control points" and N lines `x y frame gaze`, in pixels with the origin
// at the image centre. The homography (H.txt) maps the pixels to metres; the person id is the
// spline's place in the file, from 1.
#include <cmath>

#include "core/io/tracks/track_set.hpp"
#include "core/io/tracks/track_text.hpp"

namespace sfgm {
namespace {

// The count at the start of a header line ("148 - Num of splines"), or nothing.
std::optional<std::size_t> count_of(const std::vector<std::string_view>& fields) {
  double v = 0.0;
  if (fields.empty() || track_text::read_field(fields[0], v) != track_text::FieldKind::number) return std::nullopt;
  if (!track_text::whole(v) || v < 0.0 || v > 1e7) return std::nullopt;
  return static_cast<std::size_t>(v);
}

}  // namespace

TrackRows read_ucy_vsp(const std::string& text, const std::string& file, const Homography& homography) {
  using namespace track_text;
  LineErrors errors(file);
  TrackRows out;
  const auto lines = split_lines(text);
  std::size_t l = 0;
  auto next_line = [&]() {
    while (l < lines.size() && lines[l].empty()) ++l;
    return l < lines.size();
  };
  if (!next_line()) throw FileError(file, "is empty: a .vsp file starts with the number of splines");
  const std::optional<std::size_t> splines = count_of(lines[l]);
  if (!splines) throw FileError({{file, "", l + 1, 0, "expected the number of splines (a whole number) first"}});
  ++l;
  std::vector<double> v;
  for (std::size_t s = 0; s < *splines; ++s) {
    if (!next_line()) {
      errors.add(lines.size(), "the file ends after " + std::to_string(s) + " of the " + std::to_string(*splines) +
                                   " splines its first line announces");
      break;
    }
    const std::optional<std::size_t> points = count_of(lines[l]);
    if (!points) {
      errors.add(l + 1, "expected spline " + std::to_string(s + 1) + "'s \"N - Num of control points\"");
      break;
    }
    ++l;
    for (std::size_t p = 0; p < *points; ++p, ++l) {
      if (l >= lines.size()) {
        errors.add(lines.size(), "spline " + std::to_string(s + 1) + " ends after " + std::to_string(p) + " of its " +
                                     std::to_string(*points) + " control points");
        break;
      }
      const auto& fields = lines[l];
      if (fields.size() != 4) {
        errors.add(l + 1, "has " + std::to_string(fields.size()) + " fields, a control point has 4: x y frame gaze");
        continue;
      }
      bool unknown = false;
      if (!read_numbers(fields, l + 1, errors, v, unknown)) continue;
      if (std::isnan(v[0]) || std::isnan(v[1]) || std::isnan(v[2])) {  // the gaze is not used
        ++out.skipped;
        continue;
      }
      const std::optional<Vec2> metres = homography.apply(Vec2(v[0], v[1]));
      if (!metres) {
        errors.add(l + 1, "the homography maps this point to infinity");
        continue;
      }
      out.rows.push_back({v[2], static_cast<std::int64_t>(s + 1), *metres, l + 1});
    }
  }
  if (next_line())
    errors.add(l + 1, "more lines than the " + std::to_string(*splines) + " splines the first line announces");
  errors.throw_if_any();
  return out;
}

}  // namespace sfgm
