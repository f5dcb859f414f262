#include "core/base/source_dir.hpp"

namespace sfgm {

std::filesystem::path source_dir() { return SFGM_SOURCE_DIR; }

}  // namespace sfgm
