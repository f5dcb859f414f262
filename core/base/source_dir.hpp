#pragma once
// Where the source tree was at build time: the development fallback for finding the shipped
// scenarios, policy and docs. Kept out of every other file's compile flags, so moving the
// tree (or a second worktree) recompiles one file, not the whole core.
#include <filesystem>

namespace sfgm {

std::filesystem::path source_dir();

}  // namespace sfgm
