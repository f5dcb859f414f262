// Writing the scenario file (docs/SCENARIO.md): the same keys the reader wants, in a fixed
// order, numbers in their shortest exact form, so load -> save -> load is lossless.
#include <cmath>
#include <cstdint>
#include <cstring>
#include <optional>
#include <string>

#include "core/io/atomic_file.hpp"
#include "core/io/scenario_io.hpp"
#include "core/io/scenario_io_detail.hpp"

namespace sfgm {
namespace scenario_detail {

// + 0.0: never "-0.0" in a file (a heading of -0 is 0).
std::string format_number(double value) { return nlohmann::json(value + 0.0).dump(); }

}  // namespace scenario_detail

namespace {

using scenario_detail::degrees_to_radians;
using scenario_detail::radians_to_degrees;

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// Degrees are what people write; they are used whenever a degree value reads back as the very
// same radians (a short decimal first: 90 rather than 90.00000000000001). Otherwise the
// angle is written in radians, which is always exact.
std::optional<double> exact_degrees(double rad) {
  const double deg = radians_to_degrees(rad);
  const double rounded = std::round(deg * 1e9) / 1e9;
  for (const double candidate : {rounded, deg})
    if (std::isfinite(candidate) && same_bits(degrees_to_radians(candidate), rad)) return candidate;
  return std::nullopt;
}

template <class J>
J point(const Vec2& v) {
  return J::array({v.x() + 0.0, v.y() + 0.0});  // + 0.0: -0 is written as 0
}

template <class J>
J points(const std::vector<Vec2>& list) {
  J out = J::array();
  for (const Vec2& v : list) out.push_back(point<J>(v));
  return out;
}

template <class J>
void put_angle(J& object, const std::string& stem, double rad) {
  if (const std::optional<double> deg = exact_degrees(rad))
    object[stem + "_deg"] = *deg + 0.0;
  else
    object[stem + "_rad"] = rad + 0.0;
}

template <class J>
J obstacle_json(const Obstacle& obstacle) {
  J o;
  if (const auto* wall = std::get_if<WallObstacle>(&obstacle)) {
    o["type"] = "wall";
    o["points"] = points<J>(wall->points);
    o["closed"] = wall->closed;
  } else if (const auto* box = std::get_if<BoxObstacle>(&obstacle)) {
    o["type"] = "box";
    o["center"] = point<J>(box->center);
    o["half_extents_m"] = point<J>(box->half_extents_m);
    put_angle(o, "angle", box->angle_rad);
  } else if (const auto* polygon = std::get_if<PolygonObstacle>(&obstacle)) {
    o["type"] = "polygon";
    o["vertices"] = points<J>(polygon->vertices);
  } else {
    const auto& circle = std::get<CircleObstacle>(obstacle);
    o["type"] = "circle";
    o["center"] = point<J>(circle.center);
    o["radius_m"] = circle.radius_m;
  }
  return o;
}

const char* kind_name(PersonKind kind) {
  switch (kind) {
    case PersonKind::static_person:
      return "static";
    case PersonKind::route:
      return "route";
    default:
      return "free";
  }
}

// Version 2 only when a version-2 field differs from what version 1 means, so files made
// before it are written back byte for byte.
bool needs_version_2(const Scenario& s) {
  if (s.partner.arrival_m != PartnerSpec{}.arrival_m) return true;
  for (const PersonSpec& p : s.people)
    if (p.start_delay_s != 0.0 || p.leave_at_end || p.region) return true;
  return false;
}

bool default_behaviour(const PartnerBehaviourSpec& b) {
  const PartnerBehaviourSpec d{};
  return b.min_speed_mps == d.min_speed_mps && b.pause_every_min_s == d.pause_every_min_s &&
         b.pause_every_max_s == d.pause_every_max_s && b.pause_duration_min_s == d.pause_duration_min_s &&
         b.pause_duration_max_s == d.pause_duration_max_s && b.right_of_way == d.right_of_way;
}

// Version 3 likewise only when a version-3 field is not its default.
bool needs_version_3(const Scenario& s) {
  if (!s.tier.empty() || !default_behaviour(s.partner.behaviour) || !s.crowd_tracks.empty()) return true;
  for (const PersonSpec& p : s.people)
    if (!p.reacts_to_robot || !p.gives_way) return true;
  return false;
}

template <class J>
J behaviour_json(const PartnerBehaviourSpec& b) {
  J o;
  if (b.min_speed_mps != 0.0) o["min_speed_mps"] = b.min_speed_mps;
  if (b.pause_every_min_s != 0.0 || b.pause_every_max_s != 0.0 || b.pause_duration_min_s != 0.0 ||
      b.pause_duration_max_s != 0.0) {
    o["pause_every_s"] = J::array({b.pause_every_min_s, b.pause_every_max_s});
    o["pause_duration_s"] = J::array({b.pause_duration_min_s, b.pause_duration_max_s});
  }
  o["right_of_way"] = b.right_of_way;
  return o;
}

// Version 3 (recorded crowds), in the order of docs/SCENARIO.md.
template <class J>
J crowd_tracks_json(const std::vector<CrowdTracks>& list) {
  static const char* kFormats[] = {"eth-obsmat", "trajnet", "ucy-vsp"};
  J out = J::array();
  for (const CrowdTracks& c : list) {
    J entry;
    entry["file"] = c.file;
    entry["format"] = kFormats[static_cast<int>(c.format)];
    entry["frame_rate_hz"] = c.frame_rate_hz;
    entry["window_s"] = point<J>(Vec2(c.window_start_s, c.window_end_s));
    entry["transform"]["translate"] = point<J>(c.transform.translate);
    entry["transform"]["rotate_deg"] = c.transform.rotate_deg + 0.0;
    entry["transform"]["swap_xy"] = c.transform.swap_xy;
    entry["transform"]["flip_x"] = c.transform.flip_x;
    entry["transform"]["flip_y"] = c.transform.flip_y;
    entry["radius_m"] = c.radius_m;
    if (!c.homography.empty()) entry["homography"] = c.homography;
    if (c.pause_on_collide) entry["pause_on_collide"] = true;
    out.push_back(std::move(entry));
  }
  return out;
}

template <class J>
J to_json(const Scenario& s) {
  J root;
  const bool v3 = needs_version_3(s);
  const bool v2 = v3 || needs_version_2(s);
  root["format"] = "sfgm-scenario";
  root["version"] = std::uint64_t{v3 ? 3u : v2 ? 2u : 1u};
  root["name"] = s.name;
  if (!s.tier.empty()) root["tier"] = s.tier;
  root["description"] = s.description;
  root["bounds"]["min"] = point<J>(s.bounds.min);
  root["bounds"]["max"] = point<J>(s.bounds.max);
  root["obstacles"] = J::array();
  for (const Obstacle& obstacle : s.obstacles) root["obstacles"].push_back(obstacle_json<J>(obstacle));
  root["robot"]["start"] = point<J>(s.robot_start.position);
  put_angle(root["robot"], "heading", s.robot_start.heading_rad);
  root["goal"]["position"] = point<J>(s.goal.position);
  root["goal"]["radius_m"] = s.goal.radius_m;
  root["partner"]["start"] = point<J>(s.partner.start);
  root["partner"]["radius_m"] = s.partner.radius_m;
  root["partner"]["max_speed_mps"] = s.partner.max_speed_mps;
  if (v2) root["partner"]["arrival_m"] = s.partner.arrival_m;
  if (!default_behaviour(s.partner.behaviour)) root["partner"]["behaviour"] = behaviour_json<J>(s.partner.behaviour);
  root["people"] = J::array();
  for (const PersonSpec& p : s.people) {
    J person;
    person["name"] = p.name;
    person["kind"] = kind_name(p.kind);
    person["start"] = point<J>(p.start);
    person["waypoints"] = points<J>(p.waypoints);
    person["speed_mps"] = p.speed_mps;
    person["loop"] = p.loop;
    person["radius_m"] = p.radius_m;
    if (p.start_delay_s != 0.0) person["start_delay_s"] = p.start_delay_s;
    if (p.leave_at_end) person["leave_at_end"] = true;
    if (p.region) {
      person["region"]["min"] = point<J>(p.region->min);
      person["region"]["max"] = point<J>(p.region->max);
    }
    if (!p.reacts_to_robot) person["reacts_to_robot"] = false;
    if (!p.gives_way) person["gives_way"] = false;
    root["people"].push_back(std::move(person));
  }
  root["lrf"]["preset"] = s.lrf.preset == LrfPreset::urg_04lx ? "URG-04LX" : "UTM-30LX";
  root["lrf"]["noise_stddev_m"] = s.lrf.noise_stddev_m;
  root["time_limit_s"] = s.time_limit_s;
  root["seed"] = s.seed;
  if (!s.crowd_tracks.empty()) root["crowd_tracks"] = crowd_tracks_json<J>(s.crowd_tracks);
  return root;
}

// Pretty printing with two-space indents, but points and short lists of points on one line.
using Ordered = nlohmann::ordered_json;

std::string dump_scalar(const Ordered& v) { return v.dump(-1, ' ', false, Ordered::error_handler_t::replace); }

bool is_flat(const Ordered& v, int depth) {
  if (v.is_object()) return false;
  if (!v.is_array()) return true;
  if (depth == 0) return false;
  for (const Ordered& element : v)
    if (!is_flat(element, depth - 1)) return false;
  return true;
}

void print(const Ordered& v, int indent, std::string& out) {
  const std::string pad(static_cast<std::size_t>(indent) + 2, ' ');
  if (v.is_object() && !v.empty()) {
    out += "{\n";
    bool first = true;
    for (const auto& item : v.items()) {
      out += (first ? "" : ",\n") + pad + dump_scalar(Ordered(item.key())) + ": ";
      print(item.value(), indent + 2, out);
      first = false;
    }
    out += "\n" + std::string(static_cast<std::size_t>(indent), ' ') + "}";
    return;
  }
  if (v.is_array() && !v.empty()) {
    std::string inline_text;
    if (is_flat(v, 2)) {
      for (const Ordered& element : v) {
        inline_text += inline_text.empty() ? "[" : ", ";
        print(element, indent, inline_text);
      }
      inline_text += "]";
    }
    if (!inline_text.empty() && inline_text.size() + static_cast<std::size_t>(indent) <= 90) {
      out += inline_text;
      return;
    }
    out += "[\n";
    bool first = true;
    for (const Ordered& element : v) {
      out += (first ? "" : ",\n") + pad;
      print(element, indent + 2, out);
      first = false;
    }
    out += "\n" + std::string(static_cast<std::size_t>(indent), ' ') + "]";
    return;
  }
  out += dump_scalar(v);
}

}  // namespace

nlohmann::json scenario_to_json(const Scenario& scenario) { return to_json<nlohmann::json>(scenario); }

std::string scenario_text(const Scenario& scenario) {
  std::string text;
  print(to_json<Ordered>(scenario), 0, text);
  text += "\n";
  return text;
}

void save_scenario(const Scenario& scenario, const std::filesystem::path& file) {
  write_file_atomically(file, scenario_text(scenario));
}

}  // namespace sfgm
