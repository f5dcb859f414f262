#include "editor/autosave_slot.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <string>

namespace sfgm::editor {
namespace {

std::filesystem::path slot_file(const std::filesystem::path& directory, int slot) {
  return directory / (slot == 1 ? std::string("autosave.json") : "autosave-" + std::to_string(slot) + ".json");
}

}  // namespace

AutosaveSlot::AutosaveSlot(const std::filesystem::path& directory, int max_slots) {
  std::error_code ec;
  std::filesystem::create_directories(directory, ec);
  for (int slot = 1; slot <= max_slots; ++slot) {
    const std::filesystem::path file = slot_file(directory, slot);
    const std::string lock = file.string() + ".lock";
    const int fd = ::open(lock.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd < 0) break;  // the directory cannot hold a lock file: no slot can be locked
    if (::flock(fd, LOCK_EX | LOCK_NB) == 0) {
      fd_ = fd;
      file_ = file;
      return;
    }
    ::close(fd);
  }
  file_ = directory / ("autosave-pid" + std::to_string(::getpid()) + ".json");
}

AutosaveSlot::~AutosaveSlot() {
  if (fd_ >= 0) ::close(fd_);  // releases the lock; the lock file itself stays, empty
}

}  // namespace sfgm::editor
