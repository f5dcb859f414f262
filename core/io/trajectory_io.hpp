#pragma once
// The trajectory recording (`sfgm run --record OUT`, the studio's replay): JSON Lines,
// "format": "sfgm-trajectory", "version": 1, field by field in docs/RECORDING.md.
// Line 1 is a header (the full scenario, seed, decision period, head model), then one
// line per Frame with every field, then a footer {"end": {...}}. Doubles round-trip bit
// for bit, so trajectory_hash of a read-back trajectory equals the original's.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "core/base/scenario.hpp"
#include "core/io/json_reader.hpp"
#include "core/sim/trajectory.hpp"

namespace sfgm {

constexpr const char* kTrajectoryFormat = "sfgm-trajectory";
constexpr int kTrajectoryVersion = 1;

struct RecordedEpisode {
  Scenario scenario;
  Trajectory trajectory;
};

// A refused recording throws FileError, each issue with its line (and column and JSON
// pointer inside that line's object where there is one).

// Writes atomically (core/io/atomic_file.hpp): a reader never sees half a file.
void write_trajectory(const Trajectory& t, const Scenario& scenario, const std::filesystem::path& file);
// Throws FileError (unreadable file, format errors).
RecordedEpisode read_trajectory(const std::filesystem::path& file);

// The same, on text in memory; `source_name` stands for the file in error messages.
std::string trajectory_to_jsonl(const Trajectory& t, const Scenario& scenario);
RecordedEpisode parse_trajectory(const std::string& jsonl, const std::string& source_name);

// One frame line's object, and back (errors name JSON pointers inside the frame; `line` is
// the frame's line in the file).
nlohmann::json frame_to_json(const Frame& frame);
Frame frame_from_json(const nlohmann::json& j, const std::string& source_name, int line);

}  // namespace sfgm
