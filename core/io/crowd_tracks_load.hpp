#pragma once
// Reading the track files a scenario's crowd_tracks name (format version 3) into their
// replays (CrowdTracks::replay): each file relative to the scenario's folder, cut to its
// window and placed by its transform.
#include <filesystem>
#include <string>
#include <vector>

#include "core/base/scenario.hpp"
#include "core/io/json_reader.hpp"

namespace sfgm {

// Every problem is returned at its entry's JSON pointer (the file that cannot be read, a
// window that holds none of its rows), so the scenario's loader reports it with the others.
std::vector<FileIssue> load_crowd_tracks(Scenario& scenario, const std::filesystem::path& folder,
                                         const std::string& scenario_file);

}  // namespace sfgm
