#pragma once
// Which autosave file this studio instance owns. Two studios running at once must not
// overwrite each other's working copies, yet a restarted studio must find what a crashed one
// left: each instance takes the first slot (autosave.json, autosave-2.json, ...) whose lock
// file it can lock. The lock (flock) dies with the process, so after a crash the slot is free
// again and the next studio finds the autosave in it; a slot held by a running studio is
// skipped.
#include <filesystem>

namespace sfgm::editor {

class AutosaveSlot {
 public:
  // Locks the first free slot in `directory` (created if missing); up to `max_slots`. When
  // none can be locked (or locking is impossible), falls back to an unlocked slot named after
  // the process id, so autosave still works but recovery will not look there.
  explicit AutosaveSlot(const std::filesystem::path& directory, int max_slots = 16);
  ~AutosaveSlot();
  AutosaveSlot(const AutosaveSlot&) = delete;
  AutosaveSlot& operator=(const AutosaveSlot&) = delete;

  const std::filesystem::path& file() const { return file_; }
  bool locked() const { return fd_ >= 0; }

 private:
  std::filesystem::path file_;
  int fd_ = -1;  // the lock file, held open for the lifetime of the slot
};

}  // namespace sfgm::editor
