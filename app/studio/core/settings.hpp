#pragma once
// What the studio remembers between sessions (window, panels, layers, speed, recent
// files), saved as JSON under $XDG_CONFIG_HOME/sfgm-studio (or ~/.config/sfgm-studio).
// Transient UI state (camera, cursor, popups) is not saved.
#include <filesystem>
#include <string>
#include <vector>

#include "app/studio/core/scene_layer_names.hpp"
#include "core/draw/scene_draw.hpp"

namespace sfgm::studio {

// The settings as the file holds them (settings_text), and when they were compared last:
// they are saved as soon as they change, checked once a second.
struct SettingsSaved {
  std::string text;
  double checked_s = 0.0;
};

struct StudioSettings {
  int window_width = 1280, window_height = 720;
  bool show_left_panel = true;
  bool show_right_panel = true;
  bool show_timeline = true;
  bool show_legend = true;
  bool follow_robot = false;        // the camera keeps the shown robot at the viewport's centre (V)
  bool loop_playback = false;       // at an episode's last frame playing goes on from its first (O)
  bool pause_on_collision = false;  // playing stops at a frame with a collision (Shift+C)
  bool vsync = true;
  double speed = 1.0;                  // multiple of real time
  double force_scale_m_per_N = 0.005;  // 1 m per 200 N (F^g_max of Table II), linear lengths
  bool force_log = true;               // arrow length log10(1 + F / 1 N) x 0.6 m
  bool drive_as_velocity = true;       // F_g and F_guide drawn as F tau / m in m/s
  bool force_labels = true;            // name and newtons at each arrow's tip
  bool agent_labels = false;           // names always, not only on hover
  SceneLayers layers;
  std::vector<std::string> recent_files;  // newest first

  void add_recent(const std::string& path);
};

std::filesystem::path settings_directory();  // XDG config dir / sfgm-studio
std::filesystem::path settings_file();
// Missing or unreadable files give the defaults (a broken file is reported on stderr).
StudioSettings load_settings(const std::filesystem::path& file);
// The file's contents; the studio compares them to know when something changed.
std::string settings_text(const StudioSettings& settings);
// Atomic (temporary file + rename): a crash mid-save keeps the previous settings.
void save_settings(const StudioSettings& settings, const std::filesystem::path& file);

}  // namespace sfgm::studio
