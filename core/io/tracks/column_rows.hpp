#pragma once
// The row loop of the text formats with one row per person and frame (ETH/BIWI obsmat,
// TrajNet): a fixed number of fields, of which four are used.
#include <cstddef>
#include <string>

#include "core/io/tracks/track_set.hpp"

namespace sfgm {

struct ColumnLayout {
  std::size_t fields = 0;                       // every row has exactly this many
  std::string names;                            // the fields' names, for the error of a row with another count
  std::string format;                           // "an obsmat row", "a TrajNet row"
  std::size_t frame = 0, id = 1, x = 2, y = 3;  // the used fields, 0-based
};

// A row whose used fields hold an unknown value is skipped and counted; unknown values in the
// other fields do not matter. Any other problem is an error with its line.
TrackRows read_column_rows(const std::string& text, const std::string& file, const ColumnLayout& layout);

}  // namespace sfgm
