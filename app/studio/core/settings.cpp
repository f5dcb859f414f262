#include "app/studio/core/settings.hpp"

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

#include "core/io/atomic_file.hpp"

namespace sfgm::studio {
namespace {

constexpr std::size_t kMaxRecent = 8;

nlohmann::json layers_to_json(const SceneLayers& l) {
  nlohmann::json j = nlohmann::json::object();
  for (const SceneLayerField& f : scene_layer_fields()) j[f.settings_key] = l.*f.member;
  nlohmann::json terms = nlohmann::json::array();
  for (bool on : l.force_terms) terms.push_back(on);
  j["force_terms"] = terms;
  return j;
}

void layers_from_json(const nlohmann::json& j, SceneLayers& l) {
  for (const SceneLayerField& f : scene_layer_fields())
    if (j.contains(f.settings_key) && j[f.settings_key].is_boolean()) l.*f.member = j[f.settings_key].get<bool>();
  if (j.contains("force_terms") && j["force_terms"].is_array())
    for (std::size_t i = 0; i < std::min(j["force_terms"].size(), l.force_terms.size()); ++i)
      if (j["force_terms"][i].is_boolean()) l.force_terms[i] = j["force_terms"][i].get<bool>();
}

}  // namespace

void StudioSettings::add_recent(const std::string& path) {
  recent_files.erase(std::remove(recent_files.begin(), recent_files.end(), path), recent_files.end());
  recent_files.insert(recent_files.begin(), path);
  if (recent_files.size() > kMaxRecent) recent_files.resize(kMaxRecent);
}

std::filesystem::path settings_directory() {
  const char* xdg = std::getenv("XDG_CONFIG_HOME");
  if (xdg != nullptr && xdg[0] == '/') return std::filesystem::path(xdg) / "sfgm-studio";
  const char* home = std::getenv("HOME");
  if (home != nullptr && home[0] != '\0') return std::filesystem::path(home) / ".config" / "sfgm-studio";
  return std::filesystem::temp_directory_path() / "sfgm-studio";
}

std::filesystem::path settings_file() { return settings_directory() / "settings.json"; }

StudioSettings load_settings(const std::filesystem::path& file) {
  StudioSettings s;
  std::ifstream in(file);
  if (!in) return s;
  try {
    const nlohmann::json j = nlohmann::json::parse(in);
    s.window_width = std::clamp(j.value("window_width", s.window_width), 320, 16384);
    s.window_height = std::clamp(j.value("window_height", s.window_height), 240, 16384);
    s.show_left_panel = j.value("show_left_panel", s.show_left_panel);
    s.show_right_panel = j.value("show_right_panel", s.show_right_panel);
    s.show_timeline = j.value("show_timeline", s.show_timeline);
    s.show_legend = j.value("show_legend", s.show_legend);
    s.follow_robot = j.value("follow_robot", s.follow_robot);
    s.loop_playback = j.value("loop_playback", s.loop_playback);
    s.pause_on_collision = j.value("pause_on_collision", s.pause_on_collision);
    s.vsync = j.value("vsync", s.vsync);
    s.speed = std::clamp(j.value("speed", s.speed), 0.1, 64.0);
    s.force_scale_m_per_N = std::clamp(j.value("force_scale_m_per_N", s.force_scale_m_per_N), 1e-4, 1.0);
    s.force_log = j.value("force_log", s.force_log);
    s.drive_as_velocity = j.value("drive_as_velocity", s.drive_as_velocity);
    s.force_labels = j.value("force_labels", s.force_labels);
    s.agent_labels = j.value("agent_labels", s.agent_labels);
    if (j.contains("layers")) layers_from_json(j["layers"], s.layers);
    if (j.contains("recent_files") && j["recent_files"].is_array())
      for (const auto& r : j["recent_files"])
        if (r.is_string() && s.recent_files.size() < kMaxRecent) s.recent_files.push_back(r.get<std::string>());
  } catch (const std::exception& e) {
    std::cerr << "sfgm-studio: ignoring settings " << file << ": " << e.what() << "\n";
    return StudioSettings{};
  }
  return s;
}

std::string settings_text(const StudioSettings& s) {
  const nlohmann::json j = {{"format", "sfgm-studio-settings"},
                            {"version", 1},
                            {"window_width", s.window_width},
                            {"window_height", s.window_height},
                            {"show_left_panel", s.show_left_panel},
                            {"show_right_panel", s.show_right_panel},
                            {"show_timeline", s.show_timeline},
                            {"show_legend", s.show_legend},
                            {"follow_robot", s.follow_robot},
                            {"loop_playback", s.loop_playback},
                            {"pause_on_collision", s.pause_on_collision},
                            {"vsync", s.vsync},
                            {"speed", s.speed},
                            {"force_scale_m_per_N", s.force_scale_m_per_N},
                            {"force_log", s.force_log},
                            {"drive_as_velocity", s.drive_as_velocity},
                            {"force_labels", s.force_labels},
                            {"agent_labels", s.agent_labels},
                            {"layers", layers_to_json(s.layers)},
                            {"recent_files", s.recent_files}};
  return j.dump(2) + "\n";
}

void save_settings(const StudioSettings& s, const std::filesystem::path& file) {
  std::error_code ec;
  std::filesystem::create_directories(file.parent_path(), ec);
  try {
    write_file_atomically(file, settings_text(s));
  } catch (const std::exception& e) {
    std::cerr << "sfgm-studio: cannot save settings " << file << ": " << e.what() << "\n";
  }
}

}  // namespace sfgm::studio
