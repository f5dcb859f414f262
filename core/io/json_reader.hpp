#pragma once
// The one strict JSON reader behind every file format (scenario, recording, parameters, the
// policy header). Parsing refuses what a hand-written or damaged file can hide: duplicate
// keys, NUL bytes, nesting deeper than a limit, numbers that overflow a double (reported at
// their field, not as a parse failure). Reading collects every problem as a FileIssue
// carrying the file, the JSON pointer, the line and the column, so a user can go straight
// to the spot; FileError is the one exception type for refused files.
#include <cstdint>
#include <initializer_list>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "core/base/file_error.hpp"
#include "core/base/vec2.hpp"

namespace sfgm {

// Limits every reader applies (docs/SCENARIO.md, "Limits").
struct JsonLimits {
  std::size_t max_depth = 16;  // nesting of arrays and objects; the formats need at most 7
};

// Reads `file` whole, refusing more than `max_bytes` (so /dev/zero or a huge file cannot
// exhaust memory) and directories. Throws FileError naming the file.
std::string read_text_file(const std::string& file, std::size_t max_bytes);

class JsonReader {
 public:
  using Json = nlohmann::json;
  using Pointer = Json::json_pointer;

  // `first_line` is the line of the file the text starts on (JSON Lines files parse line by line).
  explicit JsonReader(std::string file, std::size_t first_line = 1, JsonLimits limits = {});

  // Parses strictly; nullopt (and the problem recorded) when the text is no JSON at all.
  std::optional<Json> parse(const std::string& text);

  // ---- problems --------------------------------------------------------------------------
  void error(const Pointer& at, const std::string& message);
  void error_at(const std::string& pointer, const std::string& message);  // pointer as text
  void mark_unreadable(const Pointer& at) { unreadable_.insert(at.to_string()); }
  std::size_t issue_count() const { return issues_.size(); }
  bool ok() const { return issues_.empty(); }
  const std::set<std::string>& unreadable() const { return unreadable_; }
  // Every problem, with the line and column of its pointer filled in from the parsed text
  // (extra issues, such as later checks of the same document, are located too).
  std::vector<FileIssue> take_issues(std::vector<FileIssue> extra = {});
  // Throws FileError with every problem when there is any.
  void throw_if_any();
  const std::string& file() const { return file_; }

  // ---- typed getters: nothing (and the field marked unreadable) when absent or wrong ----
  // An object with every required key and nothing else but the optional ones; false only
  // when `v` is no object.
  bool object(const Json& v, const Pointer& at, const std::vector<std::string_view>& required,
              const std::vector<std::string_view>& optional = {});
  const Json* member(const Json& obj, const Pointer& at, const char* key);
  std::optional<double> number(const Json& v, const Pointer& at);
  std::optional<double> number(const Json& obj, const Pointer& at, const char* key);
  // A number in [low, high].
  std::optional<double> number_in(const Json& obj, const Pointer& at, const char* key, double low, double high);
  // A number, or one of the strings "inf", "-inf", "nan" (recordings keep non-finite values).
  std::optional<double> recorded_number(const Json& v, const Pointer& at);
  std::optional<double> recorded_number(const Json& obj, const Pointer& at, const char* key);
  std::optional<Vec2> vec2(const Json& v, const Pointer& at);
  std::optional<Vec2> vec2(const Json& obj, const Pointer& at, const char* key);
  std::optional<Vec2> recorded_vec2(const Json& obj, const Pointer& at, const char* key);
  std::optional<std::vector<Vec2>> points(const Json& obj, const Pointer& at, const char* key);
  std::optional<std::string> string(const Json& v, const Pointer& at);
  std::optional<std::string> string(const Json& obj, const Pointer& at, const char* key);
  std::optional<bool> boolean(const Json& obj, const Pointer& at, const char* key);
  std::optional<bool> boolean(const Json& v, const Pointer& at);
  std::optional<std::uint64_t> unsigned_integer(const Json& obj, const Pointer& at, const char* key);
  // An integer in [low, high] (the message names the range).
  std::optional<std::int64_t> integer(const Json& v, const Pointer& at, std::int64_t low, std::int64_t high);
  std::optional<std::int64_t> integer(const Json& obj, const Pointer& at, const char* key, std::int64_t low,
                                      std::int64_t high);
  // An array (its size checked when `size` is given).
  const Json* array(const Json& obj, const Pointer& at, const char* key, std::optional<std::size_t> size = {});
  // One of `choices`, by index.
  std::optional<std::size_t> choice(const Json& obj, const Pointer& at, const char* key,
                                    std::initializer_list<std::string_view> choices);
  // An angle given as exactly one of <stem>_deg or <stem>_rad; returns radians.
  std::optional<double> angle(const Json& obj, const Pointer& at, const std::string& stem);

 private:
  std::string file_;
  std::size_t first_line_;
  JsonLimits limits_;
  std::string text_;                                   // as parsed (overflow literals masked)
  std::map<std::string, std::string> overflow_notes_;  // pointer -> "1e999 overflows a double"
  std::vector<FileIssue> issues_;
  std::set<std::string> unreadable_;
};

// "an array of 3", "string \"fast\"", "number 2" (short, control characters escaped).
std::string describe_json(const nlohmann::json& v);

}  // namespace sfgm
