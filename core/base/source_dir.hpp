#pragma once
// Where the shipped scenarios, policy and docs are. data_dir() is what binaries use:
//   1. $SFGM_DATA_DIR when set;
//   2. PREFIX/share/sfgm when the running binary is PREFIX/bin/<name> (an installed copy);
//   3. the source tree at build time (the development fallback, source_dir()).
// source_dir() is kept out of every other file's compile flags, so moving the tree (or building
// a second checkout of it) recompiles one file, not the whole core.
#include <filesystem>

namespace sfgm {

std::filesystem::path source_dir();
std::filesystem::path data_dir();

}  // namespace sfgm
