// Reading the scenario's fields (docs/SCENARIO.md) with the strict JSON reader: structure
// and types, each problem at its JSON pointer. The geometric checks are in scenario_check.cpp.
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/base/tier_names.hpp"
#include "core/io/json_reader.hpp"
#include "core/io/scenario_io_detail.hpp"

namespace sfgm {

using Json = nlohmann::json;
using Pointer = Json::json_pointer;

namespace {

// ---- the scenario's parts ----------------------------------------------------------------

Obstacle read_obstacle(JsonReader& r, const Json& v, const Pointer& at) {
  if (!v.is_object()) {
    r.error(at, "expected an obstacle object {\"type\": ...}, got " + describe_json(v));
    return CircleObstacle{};
  }
  const std::optional<std::size_t> type = r.choice(v, at, "type", {"wall", "box", "polygon", "circle"});
  if (!v.contains("type")) r.error(at / "type", "missing required key \"type\"");
  if (!type) {
    r.mark_unreadable(at);
    return CircleObstacle{};
  }
  switch (*type) {
    case 0: {
      WallObstacle wall;
      r.object(v, at, {"type", "points"}, {"closed"});
      if (auto p = r.points(v, at, "points")) wall.points = *p;
      if (v.contains("closed")) {
        if (auto c = r.boolean(v, at, "closed")) wall.closed = *c;
      }
      return wall;
    }
    case 1: {
      BoxObstacle box;
      r.object(v, at, {"type", "center", "half_extents_m"}, {"angle_deg", "angle_rad"});
      if (auto c = r.vec2(v, at, "center")) box.center = *c;
      if (auto h = r.vec2(v, at, "half_extents_m")) box.half_extents_m = *h;
      if (auto a = r.angle(v, at, "angle")) box.angle_rad = *a;
      return box;
    }
    case 2: {
      PolygonObstacle polygon;
      r.object(v, at, {"type", "vertices"});
      if (auto p = r.points(v, at, "vertices")) polygon.vertices = *p;
      return polygon;
    }
    default: {
      CircleObstacle circle;
      r.object(v, at, {"type", "center", "radius_m"});
      if (auto c = r.vec2(v, at, "center")) circle.center = *c;
      if (auto radius = r.number(v, at, "radius_m")) circle.radius_m = *radius;
      return circle;
    }
  }
}

PersonSpec read_person(JsonReader& r, const Json& v, const Pointer& at, std::uint64_t version) {
  PersonSpec person;
  const std::vector<std::string_view> required{"name", "kind", "start", "waypoints", "speed_mps", "loop", "radius_m"};
  const bool read = version >= 3   ? r.object(v, at, required,
                                              {"start_delay_s", "leave_at_end", "region", "reacts_to_robot", "gives_way"})
                    : version >= 2 ? r.object(v, at, required, {"start_delay_s", "leave_at_end", "region"})
                                   : r.object(v, at, required);
  if (!read) return person;
  if (auto s = r.string(v, at, "name")) person.name = *s;
  if (auto k = r.choice(v, at, "kind", {"static", "route", "free"}))
    person.kind = *k == 0 ? PersonKind::static_person : *k == 1 ? PersonKind::route : PersonKind::free;
  if (auto p = r.vec2(v, at, "start")) person.start = *p;
  if (auto w = r.points(v, at, "waypoints")) person.waypoints = *w;
  if (auto s = r.number(v, at, "speed_mps")) person.speed_mps = *s;
  if (auto l = r.boolean(v, at, "loop")) person.loop = *l;
  if (auto radius = r.number(v, at, "radius_m")) person.radius_m = *radius;
  // Version 2 (version 1 files have none of these: object() above reports them as unknown).
  if (v.contains("start_delay_s"))
    if (auto d = r.number(v, at, "start_delay_s")) person.start_delay_s = *d;
  if (v.contains("leave_at_end"))
    if (auto l = r.boolean(v, at, "leave_at_end")) person.leave_at_end = *l;
  if (const Json* region = v.contains("region") ? r.member(v, at, "region") : nullptr;
      region && r.object(*region, at / "region", {"min", "max"})) {
    Bounds b;
    if (auto lo = r.vec2(*region, at / "region", "min")) b.min = *lo;
    if (auto hi = r.vec2(*region, at / "region", "max")) b.max = *hi;
    person.region = b;
  }
  // Version 3 (older files have none of these: object() above reports them as unknown).
  if (v.contains("reacts_to_robot"))
    if (auto b = r.boolean(v, at, "reacts_to_robot")) person.reacts_to_robot = *b;
  if (v.contains("gives_way"))
    if (auto b = r.boolean(v, at, "gives_way")) person.gives_way = *b;
  return person;
}

// The partner's "behaviour" object (version 3): every key optional, defaults the paper's partner.
void read_partner_behaviour(JsonReader& r, const Json& v, const Pointer& at, PartnerBehaviourSpec& b) {
  if (!r.object(v, at, {}, {"min_speed_mps", "pause_every_s", "pause_duration_s", "right_of_way"})) return;
  if (v.contains("min_speed_mps"))
    if (auto x = r.number(v, at, "min_speed_mps")) b.min_speed_mps = *x;
  if (v.contains("pause_every_s") != v.contains("pause_duration_s"))
    r.error(at / (v.contains("pause_every_s") ? "pause_duration_s" : "pause_every_s"),
            "pauses need both \"pause_every_s\" and \"pause_duration_s\" ([min, max] seconds each)");
  if (v.contains("pause_every_s"))
    if (auto x = r.vec2(v, at, "pause_every_s")) {
      b.pause_every_min_s = x->x();
      b.pause_every_max_s = x->y();
    }
  if (v.contains("pause_duration_s"))
    if (auto x = r.vec2(v, at, "pause_duration_s")) {
      b.pause_duration_min_s = x->x();
      b.pause_duration_max_s = x->y();
    }
  if (v.contains("right_of_way"))
    if (auto x = r.boolean(v, at, "right_of_way")) b.right_of_way = *x;
}

// Version 3: one entry of "crowd_tracks" (docs/SCENARIO.md, "Recorded crowds"). The file
// itself is read when the scenario is loaded from its folder (crowd_tracks_load.cpp).
CrowdTracks read_crowd_track(JsonReader& r, const Json& v, const Pointer& at) {
  CrowdTracks c;
  if (!r.object(v, at, {"file", "format", "frame_rate_hz", "window_s"},
                {"transform", "radius_m", "homography", "pause_on_collide"}))
    return c;
  if (auto f = r.string(v, at, "file")) c.file = *f;
  if (auto f = r.choice(v, at, "format", {"eth-obsmat", "trajnet", "ucy-vsp"})) c.format = static_cast<TrackFormat>(*f);
  if (auto h = r.number(v, at, "frame_rate_hz")) c.frame_rate_hz = *h;
  if (auto w = r.vec2(v, at, "window_s")) {
    c.window_start_s = w->x();
    c.window_end_s = w->y();
  }
  if (const Json* t = v.contains("transform") ? r.member(v, at, "transform") : nullptr;
      t && r.object(*t, at / "transform", {}, {"translate", "rotate_deg", "swap_xy", "flip_x", "flip_y"})) {
    const Pointer tat = at / "transform";
    if (t->contains("translate"))
      if (auto p = r.vec2(*t, tat, "translate")) c.transform.translate = *p;
    if (t->contains("rotate_deg"))
      if (auto d = r.number(*t, tat, "rotate_deg")) c.transform.rotate_deg = *d;
    for (const auto& [key, flag] : {std::pair<const char*, bool*>{"swap_xy", &c.transform.swap_xy},
                                    {"flip_x", &c.transform.flip_x},
                                    {"flip_y", &c.transform.flip_y}})
      if (t->contains(key))
        if (auto b = r.boolean(*t, tat, key)) *flag = *b;
  }
  if (v.contains("radius_m"))
    if (auto radius = r.number(v, at, "radius_m")) c.radius_m = *radius;
  if (v.contains("homography"))
    if (auto h = r.string(v, at, "homography")) c.homography = *h;
  if (v.contains("pause_on_collide"))
    if (auto p = r.boolean(v, at, "pause_on_collide")) c.pause_on_collide = *p;
  return c;
}

// The format and version keys; the version, or nothing when the file is no sfgm-scenario
// version 1, 2 or 3 at all (then nothing else is read).
std::optional<std::uint64_t> read_format_version(JsonReader& r, const Json& root, const Pointer& at) {
  bool recognised = true;
  if (!root.contains("format")) {
    r.error(at / "format",
            std::string("missing required key \"format\" (must be \"") + scenario_detail::kFormatName + "\")");
    recognised = false;
  } else if (!root.at("format").is_string() || root.at("format").get<std::string>() != scenario_detail::kFormatName) {
    r.error(at / "format", std::string("not a scenario file: expected \"") + scenario_detail::kFormatName + "\", got " +
                               describe_json(root.at("format")));
    recognised = false;
  }
  if (!root.contains("version")) {
    r.error(at / "version", "missing required key \"version\" (must be 1)");
    recognised = false;
  } else if (!root.at("version").is_number_unsigned() || root.at("version").get<std::uint64_t>() < 1 ||
             root.at("version").get<std::uint64_t>() > scenario_detail::kFormatVersion) {
    r.error(at / "version",
            "unsupported version " +
                (root.at("version").is_primitive() ? root.at("version").dump() : describe_json(root.at("version"))) +
                " (this build reads versions 1, 2 and 3)");
    recognised = false;
  }
  if (!recognised) return std::nullopt;
  return root.at("version").get<std::uint64_t>();
}

// An array of items, each read on its own; an item with problems is marked unreadable so
// later checks that depend on it are skipped instead of piling up knock-on errors.
template <class ReadItem, class Out>
void read_list(JsonReader& r, const Json& root, const Pointer& at, const char* key, const char* what,
               const ReadItem& read_item, Out& out) {
  const Json* list = r.member(root, at, key);
  if (!list) return;
  if (!list->is_array()) {
    r.error(at / key, std::string("expected an array of ") + what + ", got " + describe_json(*list));
    return;
  }
  for (std::size_t i = 0; i < list->size(); ++i) {
    const std::size_t before = r.issue_count();
    out.push_back(read_item(r, (*list)[i], at / key / i));
    if (r.issue_count() != before) r.mark_unreadable(at / key / i);
  }
}

void read_robot_and_goal(JsonReader& r, const Json& root, const Pointer& at, Scenario& s) {
  if (const Json* robot = r.member(root, at, "robot");
      robot && r.object(*robot, at / "robot", {"start"}, {"heading_deg", "heading_rad"})) {
    if (auto v = r.vec2(*robot, at / "robot", "start")) s.robot_start.position = *v;
    if (auto v = r.angle(*robot, at / "robot", "heading")) s.robot_start.heading_rad = *v;
  }
  if (const Json* goal = r.member(root, at, "goal"); goal && r.object(*goal, at / "goal", {"position", "radius_m"})) {
    if (auto v = r.vec2(*goal, at / "goal", "position")) s.goal.position = *v;
    if (auto v = r.number(*goal, at / "goal", "radius_m")) s.goal.radius_m = *v;
  }
}

// The partner's keys by version: arrival_m from 2, behaviour from 3.
void read_partner(JsonReader& r, const Json& root, const Pointer& at, std::uint64_t version, Scenario& s) {
  if (const Json* partner = r.member(root, at, "partner");
      partner &&
      (version >= 3
           ? r.object(*partner, at / "partner", {"start", "radius_m", "max_speed_mps"}, {"arrival_m", "behaviour"})
       : version >= 2 ? r.object(*partner, at / "partner", {"start", "radius_m", "max_speed_mps"}, {"arrival_m"})
                      : r.object(*partner, at / "partner", {"start", "radius_m", "max_speed_mps"}))) {
    if (auto v = r.vec2(*partner, at / "partner", "start")) s.partner.start = *v;
    if (auto v = r.number(*partner, at / "partner", "radius_m")) s.partner.radius_m = *v;
    if (auto v = r.number(*partner, at / "partner", "max_speed_mps")) s.partner.max_speed_mps = *v;
    if (partner->contains("arrival_m"))
      if (auto v = r.number(*partner, at / "partner", "arrival_m")) s.partner.arrival_m = *v;
    if (partner->contains("behaviour") && version >= 3)
      if (const Json* b = r.member(*partner, at / "partner", "behaviour"))
        read_partner_behaviour(r, *b, at / "partner" / "behaviour", s.partner.behaviour);
  }
}

void read_lrf(JsonReader& r, const Json& root, const Pointer& at, Scenario& s) {
  if (const Json* lrf = r.member(root, at, "lrf"); lrf && r.object(*lrf, at / "lrf", {"preset", "noise_stddev_m"})) {
    if (auto v = r.choice(*lrf, at / "lrf", "preset", {"URG-04LX", "UTM-30LX"}))
      s.lrf.preset = *v == 0 ? LrfPreset::urg_04lx : LrfPreset::utm_30lx;
    if (auto v = r.number(*lrf, at / "lrf", "noise_stddev_m")) s.lrf.noise_stddev_m = *v;
  }
}

}  // namespace

namespace scenario_detail {

// Reads every part it can; returns false when the file is no sfgm-scenario version 1, 2 or 3 at all.
bool read_scenario_value(JsonReader& r, const Json& root, const Pointer& at, Scenario& s) {
  if (!root.is_object()) {
    r.error(at, "expected the scenario object {\"format\": \"sfgm-scenario\", ...}, got " + describe_json(root));
    return false;
  }
  const std::optional<std::uint64_t> format_version = read_format_version(r, root, at);
  if (!format_version) return false;
  const std::uint64_t version = *format_version;

  r.object(root, at,
           {"format", "version", "name", "description", "bounds", "obstacles", "robot", "goal", "partner", "people",
            "lrf", "time_limit_s", "seed"},
           version >= 3 ? std::vector<std::string_view>{"tier", "crowd_tracks"} : std::vector<std::string_view>{});
  if (auto v = r.string(root, at, "name")) s.name = *v;
  if (root.contains("tier") && version >= 3) {
    if (auto v = r.choice(root, at, "tier", {kTierNames[0], kTierNames[1], kTierNames[2], kTierNames[3]}))
      s.tier = kTierNames[*v];
  }
  if (auto v = r.string(root, at, "description")) s.description = *v;

  if (const Json* b = r.member(root, at, "bounds"); b && r.object(*b, at / "bounds", {"min", "max"})) {
    if (auto v = r.vec2(*b, at / "bounds", "min")) s.bounds.min = *v;
    if (auto v = r.vec2(*b, at / "bounds", "max")) s.bounds.max = *v;
  }
  read_list(r, root, at, "obstacles", "obstacles", read_obstacle, s.obstacles);
  read_robot_and_goal(r, root, at, s);
  read_partner(r, root, at, version, s);
  read_list(
      r, root, at, "people", "people",
      [version](JsonReader& rr, const Json& v, const Pointer& p) { return read_person(rr, v, p, version); }, s.people);
  read_lrf(r, root, at, s);
  if (auto v = r.number(root, at, "time_limit_s")) s.time_limit_s = *v;
  if (auto v = r.unsigned_integer(root, at, "seed")) s.seed = *v;
  if (version >= 3 && root.contains("crowd_tracks"))
    read_list(r, root, at, "crowd_tracks", "crowd track entries", read_crowd_track, s.crowd_tracks);
  return true;
}

}  // namespace scenario_detail
}  // namespace sfgm
