#pragma once
// Saving a scenario into another folder than the one it was read from: the files its
// crowd_tracks name (the track file, a ucy-vsp homography) are relative to the scenario's
// folder (docs/SCENARIO.md, "Recorded crowds"), so they are copied beside the new file, each
// atomically and before the scenario itself, or the save is refused. A scenario whose
// crowd_tracks file does not resolve is never written.
#include <filesystem>
#include <string>
#include <vector>

#include "core/base/scenario.hpp"

namespace sfgm {

// One file a save copies: from the old folder to the new one.
struct TrackFileCopy {
  std::filesystem::path from, to;
};

// What saving `scenario` as `file` needs copied, read from the folder `from_folder` it was
// loaded from (empty: unknown, as for a scenario never saved). A name already in the new folder
// with the same bytes needs no copy; an absolute name needs none. Throws FileError naming the
// scenario's JSON pointer and the file when a name cannot be made to resolve from the new
// folder: its source is missing, it leaves the folder (".."), or the new folder holds another
// file under that name (overwriting it could break the scenarios there that use it).
std::vector<TrackFileCopy> track_files_to_copy(const Scenario& scenario, const std::filesystem::path& file,
                                               const std::filesystem::path& from_folder);

// track_files_to_copy, the copies (each written atomically, subfolders made), then the
// scenario (atomically, last: a kill leaves at most a copied data file, never a scenario
// naming a file that is not there). Returns the files copied.
std::vector<TrackFileCopy> save_scenario_as(const Scenario& scenario, const std::filesystem::path& file,
                                            const std::filesystem::path& from_folder);

// The folder a scenario file is in, "." for a bare name, empty for no file (never saved).
std::filesystem::path scenario_folder(const std::string& scenario_file);
// " (copied a.txt, H.txt beside it)" for a notice, empty when nothing was copied.
std::string copied_note(const std::vector<TrackFileCopy>& copies);

}  // namespace sfgm
