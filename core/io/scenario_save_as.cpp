#include "core/io/scenario_save_as.hpp"

#include <system_error>

#include "core/base/file_error.hpp"
#include "core/io/atomic_file.hpp"
#include "core/io/scenario_io.hpp"

namespace sfgm {
namespace {

namespace fs = std::filesystem;

bool same_folder(const fs::path& a, const fs::path& b) {
  std::error_code ec;
  if (fs::exists(a, ec) && fs::exists(b, ec) && fs::equivalent(a, b, ec)) return true;
  return fs::weakly_canonical(a, ec) == fs::weakly_canonical(b, ec);
}

bool leaves_folder(const fs::path& name) {
  for (const fs::path& part : name)
    if (part == "..") return true;
  return false;
}

// The copy one crowd_tracks name needs (none: an empty `from`), or the reason it cannot resolve.
void add_copy(std::vector<TrackFileCopy>& copies, const std::string& name, const fs::path& file,
              const fs::path& from_folder, const std::string& pointer) {
  const fs::path relative(name);
  if (name.empty() || relative.is_absolute()) return;  // nothing to resolve, or resolves anywhere
  const fs::path to = file.parent_path() / relative;
  auto refuse = [&](const std::string& why) {
    throw FileError({{file.string(), pointer, 0, 0,
                      "\"" + name + "\" " + why + "; nothing was saved: save the scenario in " +
                          (from_folder.empty() ? std::string("the track file's folder") : from_folder.string()) +
                          ", or copy the file there yourself"}});
  };
  if (leaves_folder(relative)) refuse("lies outside the scenario's folder, so it cannot be copied beside it");
  std::error_code ec;
  const fs::path from = from_folder / relative;
  const bool have_source = !from_folder.empty() && fs::is_regular_file(from, ec);
  if (fs::is_directory(to, ec)) refuse("is a folder in " + to.parent_path().string());
  if (fs::exists(to, ec)) {
    if (have_source && read_file(to) == read_file(from)) return;  // the very file is there already
    if (!have_source) return;  // the new folder has its own: it resolves (the loader reads it)
    refuse("is in " + to.parent_path().string() + " already, another file than " + from.string() +
           " (replacing it could break the scenarios there)");
  }
  if (!have_source)
    refuse(from_folder.empty() ? std::string("cannot be found: the scenario's folder is not known")
                               : "cannot be found in " + from_folder.string());
  for (const TrackFileCopy& c : copies)
    if (c.to == to) return;  // two entries naming one file
  copies.push_back({from, to});
}

}  // namespace

std::vector<TrackFileCopy> track_files_to_copy(const Scenario& scenario, const fs::path& file,
                                               const fs::path& from_folder) {
  std::vector<TrackFileCopy> copies;
  const fs::path to_folder = file.parent_path().empty() ? fs::path(".") : file.parent_path();
  if (scenario.crowd_tracks.empty() || (!from_folder.empty() && same_folder(from_folder, to_folder))) return copies;
  const fs::path target = file.parent_path().empty() ? fs::path(".") / file : file;
  for (std::size_t i = 0; i < scenario.crowd_tracks.size(); ++i) {
    const CrowdTracks& c = scenario.crowd_tracks[i];
    const std::string at = "/crowd_tracks/" + std::to_string(i);
    add_copy(copies, c.file, target, from_folder, at + "/file");
    add_copy(copies, c.homography, target, from_folder, at + "/homography");
  }
  return copies;
}

fs::path scenario_folder(const std::string& scenario_file) {
  if (scenario_file.empty()) return {};
  const fs::path folder = fs::path(scenario_file).parent_path();
  return folder.empty() ? fs::path(".") : folder;
}

std::string copied_note(const std::vector<TrackFileCopy>& copies) {
  if (copies.empty()) return "";
  std::string names;
  for (const TrackFileCopy& c : copies) names += (names.empty() ? "" : ", ") + c.to.filename().string();
  return " (copied " + names + " beside it)";
}

std::vector<TrackFileCopy> save_scenario_as(const Scenario& scenario, const fs::path& file,
                                            const fs::path& from_folder) {
  const std::vector<TrackFileCopy> copies = track_files_to_copy(scenario, file, from_folder);
  for (const TrackFileCopy& c : copies) {
    std::error_code ec;
    fs::create_directories(c.to.parent_path(), ec);
    write_file_atomically(c.to, read_file(c.from));
  }
  save_scenario(scenario, file);
  return copies;
}

}  // namespace sfgm
