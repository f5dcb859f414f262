// The strict JSON reader (json_reader.hpp): parsing with json_text.cpp's checks, and the
// typed getters every file format reads its fields with.
#include "core/io/json_reader.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/io/json_text.hpp"
#include "core/io/scenario_limits.hpp"

namespace sfgm {

std::string describe_json(const nlohmann::json& v) {
  using Json = nlohmann::json;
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
      return std::string("boolean ") + (v.get<bool>() ? "true" : "false");
    default:
      // "-0" reads as a signed integer zero, which dump() shows as "0": say what the file holds.
      if (v.is_number_integer() && !v.is_number_unsigned() && v.get<std::int64_t>() == 0)
        return "number -0 (a negative zero)";
      return "number " + v.dump();
  }
}

JsonReader::JsonReader(std::string file, std::size_t first_line, JsonLimits limits)
    : file_(std::move(file)), first_line_(first_line), limits_(limits) {}

namespace {

// "[json.exception.parse_error.101] parse error at line 1, column 2: syntax error ..." ->
// "syntax error ..." (the position is computed from the byte offset instead).
std::string parse_error_message(const nlohmann::json::parse_error& e) {
  std::string what = e.what();
  const std::size_t bracket = what.find("] ");
  if (bracket != std::string::npos) what = what.substr(bracket + 2);
  if (what.rfind("parse error", 0) == 0) {
    const std::size_t colon = what.find(": ");
    if (colon != std::string::npos) what = what.substr(colon + 2);
  }
  return what;
}

}  // namespace

std::optional<JsonReader::Json> JsonReader::parse(const std::string& text) {
  text_ = text;
  const std::size_t before = issues_.size();
  json_text::Prescan scan = json_text::prescan(text_, file_, first_line_, limits_, issues_);
  if (issues_.size() != before) return std::nullopt;
  json_text::ParseTracker tracker(file_, std::move(scan), issues_);
  Json root;
  try {
    root = Json::parse(text_, std::ref(tracker), /*allow_exceptions=*/true, /*ignore_comments=*/false);
  } catch (const Json::parse_error& e) {
    // e.byte counts the characters read, the offending one included.
    const json_text::Position p = json_text::position_of(text_, e.byte == 0 ? 0 : e.byte - 1, first_line_);
    issues_.push_back({file_, "", p.line, p.column, parse_error_message(e)});
    return std::nullopt;
  } catch (const Json::exception& e) {
    issues_.push_back({file_, "", 0, 0, e.what()});
    return std::nullopt;
  }
  overflow_notes_ = std::move(tracker.overflow_notes);
  return root;
}

void JsonReader::error(const Pointer& at, const std::string& message) { error_at(at.to_string(), message); }

void JsonReader::error_at(const std::string& pointer, const std::string& message) {
  issues_.push_back({file_, pointer, 0, 0, message});
  unreadable_.insert(pointer);
}

std::vector<FileIssue> JsonReader::take_issues(std::vector<FileIssue> extra) {
  std::vector<FileIssue> all = std::move(issues_);
  issues_.clear();
  all.insert(all.end(), std::make_move_iterator(extra.begin()), std::make_move_iterator(extra.end()));
  std::set<std::string> wanted;
  for (const FileIssue& issue : all)
    if (issue.line == 0) wanted.insert(issue.pointer);
  if (wanted.empty() || text_.empty()) return all;
  const std::map<std::string, std::size_t> offsets = json_text::locate_pointers(text_, wanted);
  // The value itself, or (for a missing key) the nearest enclosing value that exists.
  std::vector<std::pair<std::size_t, FileIssue*>> located;
  for (FileIssue& issue : all) {
    if (issue.line != 0) continue;
    std::string p = issue.pointer;
    for (;;) {
      const auto it = offsets.find(p);
      if (it != offsets.end()) {
        located.emplace_back(std::min(it->second, text_.size()), &issue);
        break;
      }
      const std::size_t slash = p.rfind('/');
      if (slash == std::string::npos) break;
      p.resize(slash);
    }
  }
  // Lines and columns in one pass over the text, in the order of the offsets: thousands of
  // problems in a large file cost one reading of it, not one each.
  std::stable_sort(located.begin(), located.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  json_text::Position pos{first_line_, 1};
  std::size_t at = 0;
  for (const auto& [offset, issue] : located) {
    for (; at < offset; ++at) {
      const auto c = static_cast<unsigned char>(text_[at]);
      if (c == '\n') {
        ++pos.line;
        pos.column = 1;
      } else if ((c & 0xC0u) != 0x80u) {
        ++pos.column;
      }
    }
    issue->line = pos.line;
    issue->column = pos.column;
  }
  return all;
}

void JsonReader::throw_if_any() {
  if (!issues_.empty()) throw FileError(take_issues());
}

// ---- typed getters -------------------------------------------------------------------------

bool JsonReader::object(const Json& v, const Pointer& at, const std::vector<std::string_view>& required,
                        const std::vector<std::string_view>& optional) {
  if (!v.is_object()) {
    error(at, "expected an object, got " + describe_json(v));
    return false;
  }
  for (std::string_view key : required)
    if (!v.contains(key)) error(at / std::string(key), "missing required key \"" + std::string(key) + "\"");
  const auto listed = [](const std::vector<std::string_view>& names, const std::string& key) {
    for (std::string_view name : names)
      if (name == key) return true;
    return false;
  };
  for (const auto& item : v.items()) {
    const std::string& key = item.key();
    if (listed(required, key) || listed(optional, key)) continue;
    std::string allowed;
    for (std::string_view name : required) allowed += (allowed.empty() ? "" : ", ") + std::string(name);
    for (std::string_view name : optional) allowed += (allowed.empty() ? "" : ", ") + std::string(name);
    if (allowed.size() > 300) allowed = allowed.substr(0, 297) + "...";
    error(at / key, "unknown key \"" + key + "\" (allowed here: " + allowed + ")");
  }
  return true;
}

const JsonReader::Json* JsonReader::member(const Json& obj, const Pointer& at, const char* key) {
  if (!obj.is_object() || !obj.contains(key)) {
    mark_unreadable(at / key);
    return nullptr;
  }
  return &obj.at(key);
}

std::optional<double> JsonReader::number(const Json& v, const Pointer& at) {
  if (!v.is_number()) {
    error(at, "expected a number, got " + describe_json(v));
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

std::optional<double> JsonReader::number(const Json& obj, const Pointer& at, const char* key) {
  const Json* v = member(obj, at, key);
  return v ? number(*v, at / key) : std::nullopt;
}

std::optional<double> JsonReader::number_in(const Json& obj, const Pointer& at, const char* key, double low,
                                            double high) {
  const std::optional<double> v = number(obj, at, key);
  if (v && (*v < low || *v > high)) {
    error(at / key, "must lie in [" + Json(low).dump() + ", " + Json(high).dump() + "], got " + Json(*v).dump());
    return std::nullopt;
  }
  return v;
}

std::optional<double> JsonReader::recorded_number(const Json& v, const Pointer& at) {
  if (v.is_string()) {
    const auto& s = v.get_ref<const std::string&>();
    if (s == "inf") return std::numeric_limits<double>::infinity();
    if (s == "-inf") return -std::numeric_limits<double>::infinity();
    if (s == "nan") return std::numeric_limits<double>::quiet_NaN();
  }
  if (!v.is_number()) {
    error(at, "expected a number (or \"inf\", \"-inf\", \"nan\"), got " + describe_json(v));
    return std::nullopt;
  }
  return number(v, at);
}

std::optional<double> JsonReader::recorded_number(const Json& obj, const Pointer& at, const char* key) {
  const Json* v = member(obj, at, key);
  return v ? recorded_number(*v, at / key) : std::nullopt;
}

std::optional<Vec2> JsonReader::vec2(const Json& v, const Pointer& at) {
  if (!v.is_array() || v.size() != 2) {
    error(at, "expected a point [x, y] (an array of 2 numbers), got " + describe_json(v));
    return std::nullopt;
  }
  const std::optional<double> x = number(v[0], at / 0), y = number(v[1], at / 1);
  if (!x || !y) return std::nullopt;
  return Vec2(*x, *y);
}

std::optional<Vec2> JsonReader::vec2(const Json& obj, const Pointer& at, const char* key) {
  const Json* v = member(obj, at, key);
  return v ? vec2(*v, at / key) : std::nullopt;
}

std::optional<Vec2> JsonReader::recorded_vec2(const Json& obj, const Pointer& at, const char* key) {
  const Json* v = member(obj, at, key);
  if (!v) return std::nullopt;
  if (!v->is_array() || v->size() != 2) {
    error(at / key, "expected [x, y], got " + describe_json(*v));
    return std::nullopt;
  }
  const std::optional<double> x = recorded_number((*v)[0], at / key / 0), y = recorded_number((*v)[1], at / key / 1);
  if (!x || !y) return std::nullopt;
  return Vec2(*x, *y);
}

std::optional<std::vector<Vec2>> JsonReader::points(const Json& obj, const Pointer& at, const char* key) {
  const Json* v = member(obj, at, key);
  if (!v) return std::nullopt;
  if (!v->is_array()) {
    error(at / key, "expected an array of points [[x, y], ...], got " + describe_json(*v));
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

std::optional<std::string> JsonReader::string(const Json& v, const Pointer& at) {
  if (!v.is_string()) {
    error(at, "expected a string, got " + describe_json(v));
    return std::nullopt;
  }
  return v.get<std::string>();
}

std::optional<std::string> JsonReader::string(const Json& obj, const Pointer& at, const char* key) {
  const Json* v = member(obj, at, key);
  return v ? string(*v, at / key) : std::nullopt;
}

std::optional<bool> JsonReader::boolean(const Json& v, const Pointer& at) {
  if (!v.is_boolean()) {
    error(at, "expected true or false, got " + describe_json(v));
    return std::nullopt;
  }
  return v.get<bool>();
}

std::optional<bool> JsonReader::boolean(const Json& obj, const Pointer& at, const char* key) {
  const Json* v = member(obj, at, key);
  return v ? boolean(*v, at / key) : std::nullopt;
}

std::optional<std::uint64_t> JsonReader::unsigned_integer(const Json& obj, const Pointer& at, const char* key) {
  const Json* v = member(obj, at, key);
  if (!v) return std::nullopt;
  if (!v->is_number_unsigned()) {
    const char* why = v->is_number_integer() ? "a non-negative integer"
                      : v->is_number()       ? "an integer without a decimal point or exponent"
                                             : "an integer";
    error(at / key, std::string("expected ") + why + ", got " + describe_json(*v));
    return std::nullopt;
  }
  return v->get<std::uint64_t>();
}

std::optional<std::int64_t> JsonReader::integer(const Json& v, const Pointer& at, std::int64_t low, std::int64_t high) {
  const std::string range = " in " + std::to_string(low) + ".." + std::to_string(high);
  if (!v.is_number_integer()) {
    error(at, "expected an integer" + range + ", got " + describe_json(v));
    return std::nullopt;
  }
  // nlohmann reads every non-negative integer as unsigned: check both bounds there too (a level
  // of 0 passed as unsigned and crashed the --params reader; found by fuzzing).
  const bool unsigned_out =
      v.is_number_unsigned() && (v.get<std::uint64_t>() > static_cast<std::uint64_t>(high) ||
                                 (low > 0 && v.get<std::uint64_t>() < static_cast<std::uint64_t>(low)));
  if (unsigned_out || (!v.is_number_unsigned() && (v.get<std::int64_t>() < low || v.get<std::int64_t>() > high))) {
    error(at, "expected an integer" + range + ", got " + describe_json(v));
    return std::nullopt;
  }
  return v.get<std::int64_t>();
}

std::optional<std::int64_t> JsonReader::integer(const Json& obj, const Pointer& at, const char* key, std::int64_t low,
                                                std::int64_t high) {
  const Json* v = member(obj, at, key);
  return v ? integer(*v, at / key, low, high) : std::nullopt;
}

const JsonReader::Json* JsonReader::array(const Json& obj, const Pointer& at, const char* key,
                                          std::optional<std::size_t> size) {
  const Json* v = member(obj, at, key);
  if (!v) return nullptr;
  if (!v->is_array() || (size && v->size() != *size)) {
    error(at / key,
          "expected an array" + (size ? " of " + std::to_string(*size) : std::string()) + ", got " + describe_json(*v));
    return nullptr;
  }
  return v;
}

std::optional<std::size_t> JsonReader::choice(const Json& obj, const Pointer& at, const char* key,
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
  error(at / key, "unknown " + std::string(key) + " " + Json(*s).dump(-1, ' ', false, Json::error_handler_t::replace) +
                      " (expected one of " + list + ")");
  return std::nullopt;
}

std::optional<double> JsonReader::angle(const Json& obj, const Pointer& at, const std::string& stem) {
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
  // The checker reports angles under <stem>_rad; keep both spellings out of its way.
  // Bounded, so that the float Box2D rotates by is finite and still an angle (docs/SCENARIO.md,
  // "Limits"): 1e300 degrees is finite in double but no angle in float.
  const auto bounded = [&](std::optional<double> v, const std::string& key, double limit, const char* unit) {
    if (v && !(std::abs(*v) <= limit)) {
      const auto text = [](double x) { return nlohmann::json(x).dump(); };
      error(at / key, "must be within +-" + text(limit) + " " + unit + " (ten turns), got " + text(*v) +
                          "; give it reduced modulo one turn");
      v.reset();
    }
    if (!v) mark_unreadable(at / (key == deg_key ? rad_key : deg_key));
    return v;
  };
  if (has_deg) {
    const std::optional<double> deg = bounded(number(obj, at, deg_key.c_str()), deg_key, kMaxAngle_deg, "degrees");
    return deg ? std::optional<double>(*deg * (kPi / 180.0)) : std::nullopt;
  }
  return bounded(number(obj, at, rad_key.c_str()), rad_key, kMaxAngle_deg * (kPi / 180.0), "radians");
}

}  // namespace sfgm
