#include "core/base/source_dir.hpp"

#include <cstdlib>
#include <system_error>

namespace sfgm {

std::filesystem::path source_dir() { return SFGM_SOURCE_DIR; }

std::filesystem::path data_dir() {
  namespace fs = std::filesystem;
  if (const char* env = std::getenv("SFGM_DATA_DIR"); env && *env) return env;
  std::error_code error;
  const fs::path exe = fs::read_symlink("/proc/self/exe", error);
  if (!error) {
    const fs::path installed = exe.parent_path().parent_path() / "share" / "sfgm";
    if (fs::is_directory(installed / "scenarios", error)) return installed;
  }
  return source_dir();
}

}  // namespace sfgm
