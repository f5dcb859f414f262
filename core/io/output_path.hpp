#pragma once
// Checks on an output path made before any work: it must not be one of the inputs (a run
// that overwrites its own scenario) and its directory must be writable (found now, not after
// an hour of training).
#include <filesystem>
#include <string>
#include <vector>

namespace sfgm {

// Throws FileError naming `output` when it is (the same file as) one of `inputs`, or when
// the directory it goes into does not exist or cannot be written, or when it names a
// directory (an existing one, or a path ending in '/'), a mount point or a dangling link.
void check_output_path(const std::string& output, const std::vector<std::string>& inputs);

// True when `path` is the root of a mounted file system (bind mounts included): rename()
// refuses to replace or move it (EBUSY), so a save that ends in a rename can never land there.
bool is_mount_point(const std::filesystem::path& path);

// Throws FileError naming `path` when it is a symbolic link to nothing (its target missing,
// or a loop of links): a save would replace the link itself, or fail only at the end.
void check_not_dangling(const std::filesystem::path& path);

}  // namespace sfgm
