// Reading the scenario file (docs/SCENARIO.md): JSON syntax, then structure and types,
// then the geometric checks of scenario_check.cpp. Every problem is collected, none stops
// the reading early except a wrong "format" or "version".
#include "core/io/scenario_io.hpp"

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <string_view>
#include <utility>

#include "core/io/atomic_file.hpp"
#include "core/io/scenario_io_detail.hpp"

namespace sfgm {

std::string ScenarioIssue::str() const {
  return location.empty() ? file + ": " + message : file + ": " + location + ": " + message;
}

namespace {

std::string join_issues(const std::vector<ScenarioIssue>& issues) {
  std::string text;
  for (const ScenarioIssue& issue : issues) text += (text.empty() ? "" : "\n") + issue.str();
  return text.empty() ? "invalid scenario" : text;
}

}  // namespace

ScenarioError::ScenarioError(std::vector<ScenarioIssue> issues)
    : std::runtime_error(join_issues(issues)), issues_(std::move(issues)) {}

namespace {

using Json = nlohmann::json;
using Pointer = Json::json_pointer;

constexpr const char* kFormatName = "sfgm-scenario";
constexpr std::uint64_t kFormatVersion = 2;  // reads 1 and 2

// ---- positions in the text ------------------------------------------------------------

// Line and column (both from 1; columns count UTF-8 characters) of a byte offset.
std::string line_and_column(const std::string& text, std::size_t offset) {
  offset = std::min(offset, text.size());
  std::size_t line = 1, column = 1;
  for (std::size_t i = 0; i < offset; ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c == '\n') {
      ++line;
      column = 1;
    } else if ((c & 0xC0u) != 0x80u) {
      ++column;
    }
  }
  return "line " + std::to_string(line) + ", column " + std::to_string(column);
}

// nlohmann refuses a number literal that overflows a double (1e999) with an exception that
// carries no position and ends the parse. Such literals are found first and replaced, in
// place, by a same-length marker string (so every later offset is unchanged); the parse
// callback turns each marker back into +inf and remembers where it was, and the reader then
// reports "not finite" at the field's JSON pointer with the literal's line and column.
constexpr char kMarkerChar = '\x7f';  // DEL: legal inside a JSON string, never typed by hand

struct OverflowLiteral {
  std::string literal;
  std::string position;  // "line L, column C"
};

std::vector<OverflowLiteral> mask_overflowing_numbers(std::string& text) {
  std::vector<OverflowLiteral> found;
  std::size_t i = 0;
  const std::size_t n = text.size();
  while (i < n) {
    const char c = text[i];
    if (c == '"') {  // skip a string literal, escapes included
      ++i;
      while (i < n && text[i] != '"') i += text[i] == '\\' ? 2 : 1;
      ++i;
      continue;
    }
    if (c != '-' && (c < '0' || c > '9')) {
      ++i;
      continue;
    }
    std::size_t end = i;
    while (end < n && (std::strchr("0123456789+-.eE", text[end]) != nullptr) && text[end] != '\0') ++end;
    const std::string literal = text.substr(i, end - i);
    char* parsed_end = nullptr;
    const double value = std::strtod(literal.c_str(), &parsed_end);
    if (literal.size() >= 3 && parsed_end == literal.c_str() + literal.size() && !std::isfinite(value)) {
      found.push_back({literal, line_and_column(text, i)});
      text[i] = '"';
      for (std::size_t k = i + 1; k + 1 < end; ++k) text[k] = kMarkerChar;
      text[end - 1] = '"';
    }
    i = end;
  }
  return found;
}

bool is_marker(const std::string& s) {
  return !s.empty() && s.find_first_not_of(kMarkerChar) == std::string::npos;
}

// ---- the parse callback: JSON pointers while parsing, duplicate keys, overflow markers ---

class ParseTracker {
 public:
  ParseTracker(std::string file, std::vector<OverflowLiteral> overflows, std::vector<ScenarioIssue>& issues)
      : file_(std::move(file)), overflows_(std::move(overflows)), issues_(issues) {}

  bool operator()(int /*depth*/, Json::parse_event_t event, Json& parsed) {
    using Event = Json::parse_event_t;
    switch (event) {
      case Event::object_start:
      case Event::array_start:
        begin_element();
        frames_.push_back(Frame{event == Event::array_start, 0, {}, {}});
        break;
      case Event::object_end:
      case Event::array_end:
        if (!frames_.empty()) frames_.pop_back();
        break;
      case Event::key: {
        std::string key = parsed.get<std::string>();
        if (is_marker(key)) {
          const OverflowLiteral literal = next_overflow();
          issues_.push_back({file_, literal.position, "object key must be a string, got number " + literal.literal});
        } else if (!frames_.empty()) {
          Frame& top = frames_.back();
          if (!top.keys.insert(key).second)
            issues_.push_back({file_, (pointer() / key).to_string(),
                               "duplicate key \"" + key + "\" (each key may appear once)"});
        }
        if (!frames_.empty()) frames_.back().key = std::move(key);
        break;
      }
      case Event::value:
        begin_element();
        if (parsed.is_string() && is_marker(parsed.get_ref<const std::string&>())) {
          const OverflowLiteral literal = next_overflow();
          overflow_notes[element_pointer().to_string()] =
              literal.literal + " at " + literal.position + " overflows a double";
          parsed = std::numeric_limits<double>::infinity();
        }
        break;
    }
    return true;
  }

  std::map<std::string, std::string> overflow_notes;  // JSON pointer -> what was written there

 private:
  struct Frame {
    bool is_array;
    std::size_t elements;  // arrays: elements begun so far
    std::string key;       // objects: the current key
    std::set<std::string> keys;
  };

  void begin_element() {
    if (!frames_.empty() && frames_.back().is_array) ++frames_.back().elements;
  }
  // Pointer to the innermost open container.
  Pointer pointer() const {
    Pointer p;
    for (std::size_t i = 0; i + 1 < frames_.size(); ++i) p = child(p, frames_[i]);
    return p;
  }
  // Pointer to the element being parsed now (inside the innermost open container).
  Pointer element_pointer() const { return frames_.empty() ? Pointer{} : child(pointer(), frames_.back()); }
  static Pointer child(const Pointer& p, const Frame& frame) {
    return frame.is_array ? p / (frame.elements == 0 ? 0 : frame.elements - 1) : p / frame.key;
  }
  OverflowLiteral next_overflow() {
    return next_overflow_ < overflows_.size() ? overflows_[next_overflow_++] : OverflowLiteral{"(number)", "?"};
  }

  std::string file_;
  std::vector<OverflowLiteral> overflows_;
  std::size_t next_overflow_ = 0;
  std::vector<ScenarioIssue>& issues_;
  std::vector<Frame> frames_;
};

// "[json.exception.parse_error.101] parse error at line 1, column 2: syntax error ..." ->
// "syntax error ..." (the position is computed from the byte offset instead).
std::string parse_error_message(const Json::parse_error& e) {
  std::string what = e.what();
  const std::size_t bracket = what.find("] ");
  if (bracket != std::string::npos) what = what.substr(bracket + 2);
  if (what.rfind("parse error", 0) == 0) {
    const std::size_t colon = what.find(": ");
    if (colon != std::string::npos) what = what.substr(colon + 2);
  }
  return what;
}

// ---- the reader: structure and types ----------------------------------------------------

std::string describe_value(const Json& v) {
  switch (v.type()) {
    case Json::value_t::null:
      return "null (JSON has no NaN or infinity; writers often put null in their place)";
    case Json::value_t::object:
      return "an object";
    case Json::value_t::array:
      return "an array of " + std::to_string(v.size());
    case Json::value_t::string: {
      std::string s = v.get<std::string>();
      if (s.size() > 40) s = s.substr(0, 37) + "...";
      return "string " + Json(s).dump(-1, ' ', false, Json::error_handler_t::replace);
    }
    case Json::value_t::boolean:
      return "boolean " + v.dump();
    default:
      return "number " + v.dump();
  }
}

std::string quoted_list(std::initializer_list<std::string_view> names) {
  std::string out;
  for (std::string_view name : names) out += (out.empty() ? "" : ", ") + std::string(name);
  return out;
}

class Reader {
 public:
  Reader(std::string file, const std::map<std::string, std::string>& overflow_notes,
         std::vector<ScenarioIssue>& issues, std::set<std::string>& unreadable)
      : file_(std::move(file)), overflow_notes_(overflow_notes), issues_(issues), unreadable_(unreadable) {}

  void error(const Pointer& at, const std::string& message) {
    issues_.push_back({file_, at.to_string(), message});
    unreadable_.insert(at.to_string());
  }
  std::size_t issue_count() const { return issues_.size(); }
  void mark_unreadable(const Pointer& at) { unreadable_.insert(at.to_string()); }

  // Checks that `v` is an object holding every required key and nothing outside
  // required + optional. Reports each problem; returns false only if `v` is no object.
  bool object(const Json& v, const Pointer& at, std::initializer_list<std::string_view> required,
              std::initializer_list<std::string_view> optional = {}) {
    if (!v.is_object()) {
      error(at, "expected an object, got " + describe_value(v));
      return false;
    }
    for (std::string_view key : required)
      if (!v.contains(key)) error(at / std::string(key), "missing required key \"" + std::string(key) + "\"");
    for (const auto& item : v.items()) {
      const std::string& key = item.key();
      const auto listed = [&key](std::initializer_list<std::string_view> names) {
        for (std::string_view name : names)
          if (name == key) return true;
        return false;
      };
      if (!listed(required) && !listed(optional)) {
        std::string allowed = quoted_list(required);
        if (optional.size() > 0) allowed += ", " + quoted_list(optional);
        error(at / key, "unknown key \"" + key + "\" (allowed here: " + allowed + ")");
      }
    }
    return true;
  }

  // Each getter returns nothing (and marks the field unreadable) when the key is absent,
  // which object() has already reported, or when the value is wrong, which it reports.
  const Json* member(const Json& obj, const Pointer& at, const char* key) {
    if (!obj.is_object() || !obj.contains(key)) {
      mark_unreadable(at / key);
      return nullptr;
    }
    return &obj.at(key);
  }

  std::optional<double> number(const Json& v, const Pointer& at) {
    if (!v.is_number()) {
      error(at, "expected a number, got " + describe_value(v));
      return std::nullopt;
    }
    const double value = v.get<double>();
    if (!std::isfinite(value)) {
      const auto note = overflow_notes_.find(at.to_string());
      error(at, "number is not finite" + (note == overflow_notes_.end() ? std::string() : " (" + note->second + ")"));
      return std::nullopt;
    }
    return value;
  }
  std::optional<double> number(const Json& obj, const Pointer& at, const char* key) {
    const Json* v = member(obj, at, key);
    return v ? number(*v, at / key) : std::nullopt;
  }

  std::optional<Vec2> vec2(const Json& v, const Pointer& at) {
    if (!v.is_array() || v.size() != 2) {
      error(at, "expected a point [x, y] (an array of 2 numbers), got " + describe_value(v));
      return std::nullopt;
    }
    const std::optional<double> x = number(v[0], at / 0), y = number(v[1], at / 1);
    if (!x || !y) return std::nullopt;
    return Vec2(*x, *y);
  }
  std::optional<Vec2> vec2(const Json& obj, const Pointer& at, const char* key) {
    const Json* v = member(obj, at, key);
    return v ? vec2(*v, at / key) : std::nullopt;
  }

  std::optional<std::vector<Vec2>> points(const Json& obj, const Pointer& at, const char* key) {
    const Json* v = member(obj, at, key);
    if (!v) return std::nullopt;
    if (!v->is_array()) {
      error(at / key, "expected an array of points [[x, y], ...], got " + describe_value(*v));
      return std::nullopt;
    }
    std::vector<Vec2> out;
    bool all_read = true;
    for (std::size_t i = 0; i < v->size(); ++i) {
      const std::optional<Vec2> p = vec2((*v)[i], at / key / i);
      if (p) out.push_back(*p);
      all_read = all_read && p.has_value();
    }
    if (!all_read) return std::nullopt;
    return out;
  }

  std::optional<std::string> string(const Json& obj, const Pointer& at, const char* key) {
    const Json* v = member(obj, at, key);
    if (!v) return std::nullopt;
    if (!v->is_string()) {
      error(at / key, "expected a string, got " + describe_value(*v));
      return std::nullopt;
    }
    return v->get<std::string>();
  }

  std::optional<bool> boolean(const Json& obj, const Pointer& at, const char* key) {
    const Json* v = member(obj, at, key);
    if (!v) return std::nullopt;
    if (!v->is_boolean()) {
      error(at / key, "expected true or false, got " + describe_value(*v));
      return std::nullopt;
    }
    return v->get<bool>();
  }

  std::optional<std::uint64_t> unsigned_integer(const Json& obj, const Pointer& at, const char* key) {
    const Json* v = member(obj, at, key);
    if (!v) return std::nullopt;
    if (!v->is_number_unsigned()) {
      const char* why = v->is_number_integer() ? "a non-negative integer"
                        : v->is_number()       ? "an integer without a decimal point or exponent"
                                               : "an integer";
      error(at / key, std::string("expected ") + why + ", got " + describe_value(*v));
      return std::nullopt;
    }
    return v->get<std::uint64_t>();
  }

  // One of `choices`, by index.
  std::optional<std::size_t> choice(const Json& obj, const Pointer& at, const char* key,
                                    std::initializer_list<std::string_view> choices) {
    const std::optional<std::string> s = string(obj, at, key);
    if (!s) return std::nullopt;
    std::size_t index = 0;
    for (std::string_view c : choices) {
      if (c == *s) return index;
      ++index;
    }
    std::string list;
    for (std::string_view c : choices) list += (list.empty() ? "\"" : ", \"") + std::string(c) + "\"";
    error(at / key, "unknown " + std::string(key) + " \"" + *s + "\" (expected one of " + list + ")");
    return std::nullopt;
  }

  // An angle given as exactly one of <stem>_deg or <stem>_rad (both listed as optional keys
  // of the object); returns radians.
  std::optional<double> angle(const Json& obj, const Pointer& at, const std::string& stem) {
    const std::string deg_key = stem + "_deg", rad_key = stem + "_rad";
    const bool has_deg = obj.contains(deg_key), has_rad = obj.contains(rad_key);
    if (has_deg && has_rad) {
      error(at / rad_key, "give only one of \"" + deg_key + "\" and \"" + rad_key + "\"");
      mark_unreadable(at / deg_key);
      return std::nullopt;
    }
    if (!has_deg && !has_rad) {
      error(at / deg_key, "missing required key \"" + deg_key + "\" (or \"" + rad_key + "\")");
      mark_unreadable(at / rad_key);
      return std::nullopt;
    }
    if (has_deg) {
      const std::optional<double> deg = number(obj, at, deg_key.c_str());
      mark_unreadable_if(!deg, at / rad_key);
      return deg ? std::optional<double>(scenario_detail::degrees_to_radians(*deg)) : std::nullopt;
    }
    const std::optional<double> rad = number(obj, at, rad_key.c_str());
    mark_unreadable_if(!rad, at / deg_key);
    return rad;
  }

 private:
  // The checker reports angles under <stem>_rad; keep both spellings out of its way.
  void mark_unreadable_if(bool condition, const Pointer& at) {
    if (condition) mark_unreadable(at);
  }

  std::string file_;
  const std::map<std::string, std::string>& overflow_notes_;
  std::vector<ScenarioIssue>& issues_;
  std::set<std::string>& unreadable_;
};

// ---- the scenario's parts ----------------------------------------------------------------

Obstacle read_obstacle(Reader& r, const Json& v, const Pointer& at) {
  if (!v.is_object()) {
    r.error(at, "expected an obstacle object {\"type\": ...}, got " + describe_value(v));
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

PersonSpec read_person(Reader& r, const Json& v, const Pointer& at, std::uint64_t version) {
  PersonSpec person;
  const bool read = version >= 2 ? r.object(v, at, {"name", "kind", "start", "waypoints", "speed_mps", "loop", "radius_m"},
                                            {"start_delay_s", "leave_at_end", "region"})
                                 : r.object(v, at, {"name", "kind", "start", "waypoints", "speed_mps", "loop", "radius_m"});
  if (!read) return person;
  if (auto s = r.string(v, at, "name")) person.name = *s;
  if (auto k = r.choice(v, at, "kind", {"static", "route", "free"}))
    person.kind = *k == 0 ? PersonKind::static_person : *k == 1 ? PersonKind::route : PersonKind::free;
  if (auto p = r.vec2(v, at, "start")) person.start = *p;
  if (auto w = r.points(v, at, "waypoints")) person.waypoints = *w;
  if (auto s = r.number(v, at, "speed_mps")) person.speed_mps = *s;
  if (auto l = r.boolean(v, at, "loop")) person.loop = *l;
  if (auto radius = r.number(v, at, "radius_m")) person.radius_m = *radius;
  // Version 2.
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
  return person;
}

// Reads every part it can; returns false when the file is no sfgm-scenario version 1 at all.
bool read_scenario(Reader& r, const Json& root, Scenario& s) {
  const Pointer at;
  if (!root.is_object()) {
    r.error(at, "expected the scenario object {\"format\": \"sfgm-scenario\", ...}, got " + describe_value(root));
    return false;
  }
  bool recognised = true;
  if (!root.contains("format")) {
    r.error(at / "format", std::string("missing required key \"format\" (must be \"") + kFormatName + "\")");
    recognised = false;
  } else if (!root.at("format").is_string() || root.at("format").get<std::string>() != kFormatName) {
    r.error(at / "format", std::string("not a scenario file: expected \"") + kFormatName + "\", got " +
                               describe_value(root.at("format")));
    recognised = false;
  }
  if (!root.contains("version")) {
    r.error(at / "version", "missing required key \"version\" (must be 1)");
    recognised = false;
  } else if (!root.at("version").is_number_unsigned() || root.at("version").get<std::uint64_t>() < 1 ||
             root.at("version").get<std::uint64_t>() > kFormatVersion) {
    r.error(at / "version", "unsupported version " + root.at("version").dump() + " (this build reads versions 1 and 2)");
    recognised = false;
  }
  if (!recognised) return false;
  const std::uint64_t version = root.at("version").get<std::uint64_t>();

  r.object(root, at,
           {"format", "version", "name", "description", "bounds", "obstacles", "robot", "goal", "partner", "people",
            "lrf", "time_limit_s", "seed"});
  if (auto v = r.string(root, at, "name")) s.name = *v;
  if (auto v = r.string(root, at, "description")) s.description = *v;

  if (const Json* b = r.member(root, at, "bounds"); b && r.object(*b, at / "bounds", {"min", "max"})) {
    if (auto v = r.vec2(*b, at / "bounds", "min")) s.bounds.min = *v;
    if (auto v = r.vec2(*b, at / "bounds", "max")) s.bounds.max = *v;
  }

  // An array of items, each read on its own; an item with problems is marked unreadable so
  // later checks that depend on it are skipped instead of piling up knock-on errors.
  auto read_list = [&](const char* key, const char* what, auto read_item, auto& out) {
    const Json* list = r.member(root, at, key);
    if (!list) return;
    if (!list->is_array()) {
      r.error(at / key, std::string("expected an array of ") + what + ", got " + describe_value(*list));
      return;
    }
    for (std::size_t i = 0; i < list->size(); ++i) {
      const std::size_t before = r.issue_count();
      out.push_back(read_item(r, (*list)[i], at / key / i));
      if (r.issue_count() != before) r.mark_unreadable(at / key / i);
    }
  };
  read_list("obstacles", "obstacles", read_obstacle, s.obstacles);

  if (const Json* robot = r.member(root, at, "robot");
      robot && r.object(*robot, at / "robot", {"start"}, {"heading_deg", "heading_rad"})) {
    if (auto v = r.vec2(*robot, at / "robot", "start")) s.robot_start.position = *v;
    if (auto v = r.angle(*robot, at / "robot", "heading")) s.robot_start.heading_rad = *v;
  }
  if (const Json* goal = r.member(root, at, "goal"); goal && r.object(*goal, at / "goal", {"position", "radius_m"})) {
    if (auto v = r.vec2(*goal, at / "goal", "position")) s.goal.position = *v;
    if (auto v = r.number(*goal, at / "goal", "radius_m")) s.goal.radius_m = *v;
  }
  if (const Json* partner = r.member(root, at, "partner");
      partner && (version >= 2 ? r.object(*partner, at / "partner", {"start", "radius_m", "max_speed_mps"}, {"arrival_m"})
                               : r.object(*partner, at / "partner", {"start", "radius_m", "max_speed_mps"}))) {
    if (auto v = r.vec2(*partner, at / "partner", "start")) s.partner.start = *v;
    if (auto v = r.number(*partner, at / "partner", "radius_m")) s.partner.radius_m = *v;
    if (auto v = r.number(*partner, at / "partner", "max_speed_mps")) s.partner.max_speed_mps = *v;
    if (partner->contains("arrival_m"))
      if (auto v = r.number(*partner, at / "partner", "arrival_m")) s.partner.arrival_m = *v;
  }

  read_list(
      "people", "people", [version](Reader& rr, const Json& v, const Pointer& p) { return read_person(rr, v, p, version); },
      s.people);

  if (const Json* lrf = r.member(root, at, "lrf"); lrf && r.object(*lrf, at / "lrf", {"preset", "noise_stddev_m"})) {
    if (auto v = r.choice(*lrf, at / "lrf", "preset", {"URG-04LX", "UTM-30LX"}))
      s.lrf.preset = *v == 0 ? LrfPreset::urg_04lx : LrfPreset::utm_30lx;
    if (auto v = r.number(*lrf, at / "lrf", "noise_stddev_m")) s.lrf.noise_stddev_m = *v;
  }
  if (auto v = r.number(root, at, "time_limit_s")) s.time_limit_s = *v;
  if (auto v = r.unsigned_integer(root, at, "seed")) s.seed = *v;
  return true;
}

}  // namespace

namespace {

// Parses the text and reads it into `scenario`; syntax and reading problems go to `issues`.
// False when the geometric checks cannot run (a syntax error or an unreadable root).
bool read_scenario_text(const std::string& json_text, const std::string& source_name, Scenario& scenario,
                        std::vector<ScenarioIssue>& issues, std::set<std::string>& unreadable) {
  std::string text = json_text;
  std::vector<OverflowLiteral> overflows = mask_overflowing_numbers(text);
  ParseTracker tracker(source_name, std::move(overflows), issues);
  Json root;
  try {
    root = Json::parse(text, std::ref(tracker), /*allow_exceptions=*/true, /*ignore_comments=*/false);
  } catch (const Json::parse_error& e) {
    // e.byte counts the characters read, the offending one included.
    issues.push_back({source_name, line_and_column(text, e.byte == 0 ? 0 : e.byte - 1), parse_error_message(e)});
    return false;
  } catch (const Json::exception& e) {
    issues.push_back({source_name, "", e.what()});
    return false;
  }
  Reader reader(source_name, tracker.overflow_notes, issues, unreadable);
  return read_scenario(reader, root, scenario);
}

std::string read_scenario_file(const std::filesystem::path& file) {
  const std::string name = file.string();
  std::error_code ec;
  if (std::filesystem::is_directory(file, ec))
    throw ScenarioError({{name, "", "is a directory, not a scenario file"}});
  if (!std::filesystem::exists(file, ec)) throw ScenarioError({{name, "", "no such file"}});
  try {
    return read_file(file);
  } catch (const std::runtime_error& e) {
    std::string what = e.what();  // "<file>: cannot open file: <reason>"
    if (what.rfind(name + ": ", 0) == 0) what = what.substr(name.size() + 2);
    throw ScenarioError({{name, "", what}});
  }
}

}  // namespace

Scenario parse_scenario(const std::string& json_text, const std::string& source_name) {
  std::vector<ScenarioIssue> geometric;
  Scenario scenario = parse_scenario_for_editing(json_text, source_name, geometric);
  if (!geometric.empty()) throw ScenarioError(std::move(geometric));
  return scenario;
}

Scenario load_scenario(const std::filesystem::path& file) {
  return parse_scenario(read_scenario_file(file), file.string());
}

Scenario parse_scenario_for_editing(const std::string& json_text, const std::string& source_name,
                                    std::vector<ScenarioIssue>& geometric_issues) {
  // Only reading problems are fatal here; geometric ones are handed back to the editor.
  Scenario scenario;
  std::vector<ScenarioIssue> issues;
  std::set<std::string> unreadable;
  const bool readable = read_scenario_text(json_text, source_name, scenario, issues, unreadable);
  std::vector<ScenarioIssue> geometric;
  if (readable) geometric = scenario_detail::check_scenario_except(scenario, source_name, unreadable);
  if (!readable || !issues.empty()) {  // the same report as parse_scenario
    issues.insert(issues.end(), geometric.begin(), geometric.end());
    throw ScenarioError(std::move(issues));
  }
  geometric_issues = std::move(geometric);
  return scenario;
}

Scenario load_scenario_for_editing(const std::filesystem::path& file, std::vector<ScenarioIssue>& geometric_issues) {
  return parse_scenario_for_editing(read_scenario_file(file), file.string(), geometric_issues);
}

}  // namespace sfgm
