#pragma once
// Saves that never lose the old file: write a temporary beside the target, flush it to
// disk, then rename over the target (rename is atomic on POSIX file systems).
#include <filesystem>
#include <string_view>
#include <vector>

namespace sfgm {

// Also removes the temporaries "<target>.tmp.<pid>.<n>" of killed saves of the target (their
// process is gone); no other name is touched.
void write_file_atomically(const std::filesystem::path& target, std::string_view content);
// The same for several targets, one pass over each folder (an output set's files).
void remove_stale_temporaries(const std::vector<std::filesystem::path>& targets);
std::string read_file(const std::filesystem::path& file);  // throws std::runtime_error naming the file

}  // namespace sfgm
