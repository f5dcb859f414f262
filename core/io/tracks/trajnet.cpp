// TrajNet text: `frame ped_id x y` per line, separated by spaces or tabs, metres. Test files
// hide the future positions as `?`: those rows are skipped and counted.
#include "core/io/tracks/column_rows.hpp"
#include "core/io/tracks/track_set.hpp"

namespace sfgm {

TrackRows read_trajnet(const std::string& text, const std::string& file) {
  return read_column_rows(text, file, {4, "frame ped_id x y", "a TrajNet row", 0, 1, 2, 3});
}

}  // namespace sfgm
