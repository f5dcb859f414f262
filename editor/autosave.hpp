#pragma once
// The working copy's autosave beside the studio's settings: written every `period_s` while
// there are unsaved changes, removed on a clean exit, offered back at the next start when
// it is still there (the studio crashed or was killed). Written atomically.
#include <filesystem>
#include <optional>
#include <string>

#include "core/base/scenario.hpp"

namespace sfgm::editor {

struct Recovered {
  Scenario scenario;
  std::string original_path;  // the file the working copy came from ("" for a new one)
  std::string saved_at;       // local time of the autosave, for the prompt
};

class Autosave {
 public:
  Autosave(std::filesystem::path file, double period_s);
  const std::filesystem::path& file() const { return file_; }
  double period_s() const { return period_s_; }
  // Writes when `dirty` and a period has passed since the last write (or since the first
  // call); true when it wrote.
  bool tick(double now_s, bool dirty, const Scenario& scenario, const std::string& original_path);
  void write(const Scenario& scenario, const std::string& original_path);
  void remove();  // clean exit, or the user discarded the recovery
  // What a previous session left; nullopt when there is none or it cannot be read.
  static std::optional<Recovered> find(const std::filesystem::path& file);

 private:
  std::filesystem::path file_;
  double period_s_;
  std::optional<double> last_s_;
};

}  // namespace sfgm::editor
