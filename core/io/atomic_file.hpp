#pragma once
// Saves that never lose the old file: write a temporary beside the target, flush it to
// disk, then rename over the target (rename is atomic on POSIX file systems).
#include <filesystem>
#include <string_view>

namespace sfgm {

void write_file_atomically(const std::filesystem::path& target, std::string_view content);
std::string read_file(const std::filesystem::path& file);  // throws std::runtime_error naming the file

}  // namespace sfgm
