// ETH/BIWI obsmat.txt (seq_eth, seq_hotel): `frame id pos_x pos_z pos_y v_x v_z v_y` per line,
// metres; z is unused, and so are the velocities (headings come from the positions).
#include "core/io/tracks/column_rows.hpp"
#include "core/io/tracks/track_set.hpp"

namespace sfgm {

TrackRows read_eth_obsmat(const std::string& text, const std::string& file) {
  return read_column_rows(text, file, {8, "frame id pos_x pos_z pos_y v_x v_z v_y", "an obsmat row", 0, 1, 2, 4});
}

}  // namespace sfgm
