#pragma once
// Hokuyo laser range finder: presets and one scan's data. The ray casting itself lives in
// World (it needs the Box2D world); this header is plain data so the renderer and the
// state encoder can read scans without Box2D.
#include <cstdint>
#include <string_view>
#include <vector>

#include "core/base/scenario.hpp"
#include "core/base/vec2.hpp"

namespace sfgm {

struct LrfModel {
  std::string_view name;
  double field_of_view_rad = 0.0;
  int beam_count = 0;
  double min_range_m = 0.0;
  double max_range_m = 0.0;
  double rate_hz = 0.0;
  double mount_offset_m = 0.17;  // forward of the robot's centre, on the P3DX's front

  double beam_angle_rad(int i) const;  // relative to the robot heading, -fov/2 .. +fov/2
};

LrfModel lrf_model(LrfPreset preset);
std::string_view lrf_preset_name(LrfPreset preset);

enum class HitKind : std::uint8_t { none, obstacle, person, partner };

struct LrfScan {
  Pose sensor;                     // world pose of the sensor when scanned
  std::vector<float> ranges_m;     // max_range_m where nothing was hit
  std::vector<HitKind> hit_kinds;  // what each beam hit
  double max_range_m = 0.0;
  double field_of_view_rad = 0.0;

  Vec2 hit_point(int i) const;  // world frame
  double beam_angle_rad(int i) const;
};

}  // namespace sfgm
