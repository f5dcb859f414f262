#pragma once
// Checks on an output path made before any work: it must not be one of the inputs (a run
// that overwrites its own scenario) and its directory must be writable (found now, not after
// an hour of training).
#include <string>
#include <vector>

namespace sfgm {

// Throws FileError naming `output` when it is (the same file as) one of `inputs`, or when
// the directory it goes into does not exist or cannot be written, or when it names a
// directory (an existing one, or a path ending in '/').
// Also refuses a symbolic link to nothing (refuse_dangling_link).
void check_output_path(const std::string& output, const std::vector<std::string>& inputs);

// Throws FileError when `output` is a symbolic link whose target does not exist: saving
// through it would have to create a file or directory somewhere else than named, or replace
// the link, so it is refused by what it is.
void refuse_dangling_link(const std::string& output);

}  // namespace sfgm
