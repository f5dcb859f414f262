#include "core/model/lrf.hpp"

#include <stdexcept>

namespace sfgm {

double LrfModel::beam_angle_rad(int i) const {
  if (beam_count <= 1) return 0.0;
  return -0.5 * field_of_view_rad + field_of_view_rad * i / (beam_count - 1);
}

LrfModel lrf_model(LrfPreset preset) {
  LrfModel m;
  switch (preset) {
    case LrfPreset::urg_04lx:
      m.name = "URG-04LX";
      m.field_of_view_rad = 240.0 * kPi / 180.0;
      m.beam_count = 683;
      m.min_range_m = 0.02;
      m.max_range_m = 5.6;
      m.rate_hz = 10.0;
      return m;
    case LrfPreset::utm_30lx:
      m.name = "UTM-30LX";
      m.field_of_view_rad = 270.0 * kPi / 180.0;
      m.beam_count = 1081;
      m.min_range_m = 0.1;
      m.max_range_m = 30.0;
      m.rate_hz = 40.0;
      return m;
  }
  throw std::invalid_argument("unknown LRF preset");
}

std::string_view lrf_preset_name(LrfPreset preset) { return lrf_model(preset).name; }

double LrfScan::beam_angle_rad(int i) const {
  const int n = static_cast<int>(ranges_m.size());
  if (n <= 1) return 0.0;
  return -0.5 * field_of_view_rad + field_of_view_rad * i / (n - 1);
}

Vec2 LrfScan::hit_point(int i) const {
  const double range = ranges_m[static_cast<std::size_t>(i)];
  return sensor.position + range * unit_from_angle(sensor.heading_rad + beam_angle_rad(i));
}

}  // namespace sfgm
