// Edit mode's part of --info: what the editor holds, for the GUI tests (tests/gui).
#include <nlohmann/json.hpp>

#include "app/studio/edit_mode.hpp"

namespace sfgm::studio {

nlohmann::json EditMode::info() const {
  const Scenario& s = session_.scenario();
  nlohmann::json people = nlohmann::json::array();
  for (const PersonSpec& p : s.people)
    people.push_back({{"name", p.name}, {"start", {p.start.x(), p.start.y()}}, {"waypoints", p.waypoints.size()}});
  nlohmann::json issues = nlohmann::json::array();
  for (const editor::EditIssue& i : session_.validation().issues)
    issues.push_back({{"pointer", i.location}, {"message", i.message}});
  nlohmann::json warnings = nlohmann::json::array();
  for (const editor::EditIssue& w : session_.validation().warnings)
    warnings.push_back({{"pointer", w.location}, {"message", w.message}});
  const std::optional<Path>& path = session_.validation().path;
  nlohmann::json tracks = nlohmann::json::array();
  for (const CrowdTracks& c : s.crowd_tracks)
    tracks.push_back({{"file", c.file}, {"replayed", c.replay ? c.replay->size() : 0}});
  return {{"name", s.name},
          {"warnings", warnings},
          {"people_on_path", session_.validation().people_on_path},
          {"path_length_m", path ? nlohmann::json(path->length_m()) : nlohmann::json(nullptr)},
          {"description", s.description},
          {"people", people},
          {"robot_start", {s.robot_start.position.x(), s.robot_start.position.y()}},
          {"goal", {s.goal.position.x(), s.goal.position.y()}},
          {"crowd_tracks", tracks},
          {"issues", issues},
          {"goal_reachable", session_.validation().goal_reachable},
          {"can_undo", session_.can_undo()},
          {"dirty", session_.dirty()},
          {"save_as", save_as_ ? file_dialog_info(*save_as_) : nlohmann::json(nullptr)}};
}

}  // namespace sfgm::studio
