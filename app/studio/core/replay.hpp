#pragma once
// The session's finished episodes and the questions a replay asks of a trajectory: where
// the first collision is, where the heading changed most.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/io/trajectory_io.hpp"

namespace sfgm::studio {

struct SessionEpisode {
  std::string label;  // "live seed 3: success", "file run.jsonl"
  std::shared_ptr<const RecordedEpisode> recording;
};

std::optional<std::size_t> first_collision_frame(const Trajectory& t);
// The frame after which the robot's heading turned most in one decision (wrapped).
std::optional<std::size_t> largest_heading_change_frame(const Trajectory& t);

// A copy of frames [0, end) without their scans, for metrics of the episode so far.
Trajectory trajectory_prefix(const Trajectory& t, std::size_t end);

}  // namespace sfgm::studio
