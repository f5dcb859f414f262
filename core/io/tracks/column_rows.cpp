#include "core/io/tracks/column_rows.hpp"

#include <cmath>

#include "core/io/tracks/track_text.hpp"

namespace sfgm {

TrackRows read_column_rows(const std::string& text, const std::string& file, const ColumnLayout& layout) {
  using namespace track_text;
  LineErrors errors(file);
  TrackRows out;
  std::vector<double> v;
  const auto lines = split_lines(text);
  for (std::size_t l = 0; l < lines.size(); ++l) {
    const auto& fields = lines[l];
    if (fields.empty()) continue;
    if (fields.size() != layout.fields) {
      errors.add(l + 1, "has " + std::to_string(fields.size()) + " fields, " + layout.format + " has " +
                            std::to_string(layout.fields) + ": " + layout.names);
      continue;
    }
    bool unknown = false;
    if (!read_numbers(fields, l + 1, errors, v, unknown)) continue;
    const double frame = v[layout.frame], id = v[layout.id], x = v[layout.x], y = v[layout.y];
    if (unknown && (std::isnan(frame) || std::isnan(id) || std::isnan(x) || std::isnan(y))) {
      ++out.skipped;
      continue;
    }
    if (!whole(id)) {
      errors.add(l + 1, "the person id (field " + std::to_string(layout.id + 1) + ") must be a whole number, got " +
                            std::string(fields[layout.id]));
      continue;
    }
    out.rows.push_back({frame, static_cast<std::int64_t>(id), Vec2(x, y), l + 1});
  }
  errors.throw_if_any();
  return out;
}

}  // namespace sfgm
