// ETH/BIWI obsmat.txt (seq_eth, seq_hotel): `frame id pos_x pos_z pos_y v_x v_z v_y` per line,
// metres; z is unused, and so are the velocities (headings come from the positions).
#include <cmath>

#include "core/io/tracks/track_set.hpp"
#include "core/io/tracks/track_text.hpp"

namespace sfgm {

TrackRows read_eth_obsmat(const std::string& text, const std::string& file) {
  using namespace track_text;
  LineErrors errors(file);
  TrackRows out;
  std::vector<double> v;
  const auto lines = split_lines(text);
  for (std::size_t l = 0; l < lines.size(); ++l) {
    const auto& fields = lines[l];
    if (fields.empty()) continue;
    if (fields.size() != 8) {
      errors.add(l + 1, "has " + std::to_string(fields.size()) +
                            " fields, an obsmat row has 8: frame id pos_x pos_z pos_y v_x v_z v_y");
      continue;
    }
    bool unknown = false;
    if (!read_numbers(fields, l + 1, errors, v, unknown)) continue;
    // Only the fields used decide whether the row is known: frame, id, pos_x and pos_y.
    const bool known = !unknown || (!std::isnan(v[0]) && !std::isnan(v[1]) && !std::isnan(v[2]) && !std::isnan(v[4]));
    if (!known) {
      ++out.skipped;
      continue;
    }
    const double used[4] = {v[0], v[1], v[2], v[4]};
    if (!whole(used[1])) {
      errors.add(l + 1, "the person id (field 2) must be a whole number, got " + std::string(fields[1]));
      continue;
    }
    out.rows.push_back({used[0], static_cast<std::int64_t>(used[1]), Vec2(used[2], used[3]), l + 1});
  }
  errors.throw_if_any();
  return out;
}

}  // namespace sfgm
