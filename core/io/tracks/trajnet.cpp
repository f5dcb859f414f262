// TrajNet text: `frame ped_id x y` per line, separated by spaces or tabs, metres. Test files
// hide the future positions as `?`: those rows are skipped and counted.
#include "core/io/tracks/track_set.hpp"
#include "core/io/tracks/track_text.hpp"

namespace sfgm {

TrackRows read_trajnet(const std::string& text, const std::string& file) {
  using namespace track_text;
  LineErrors errors(file);
  TrackRows out;
  std::vector<double> v;
  const auto lines = split_lines(text);
  for (std::size_t l = 0; l < lines.size(); ++l) {
    const auto& fields = lines[l];
    if (fields.empty()) continue;
    if (fields.size() != 4) {
      errors.add(l + 1, "has " + std::to_string(fields.size()) + " fields, a TrajNet row has 4: frame ped_id x y");
      continue;
    }
    bool unknown = false;
    if (!read_numbers(fields, l + 1, errors, v, unknown)) continue;
    if (unknown) {
      ++out.skipped;
      continue;
    }
    if (!whole(v[1])) {
      errors.add(l + 1, "the person id (field 2) must be a whole number, got " + std::string(fields[1]));
      continue;
    }
    out.rows.push_back({v[0], static_cast<std::int64_t>(v[1]), Vec2(v[2], v[3]), l + 1});
  }
  errors.throw_if_any();
  return out;
}

}  // namespace sfgm
