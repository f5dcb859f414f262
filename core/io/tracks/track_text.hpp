#pragma once
// The line and number handling the three track readers share.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/io/json_reader.hpp"

namespace sfgm::track_text {

// The text's lines, each split at spaces, tabs and carriage returns; empty lines kept as no
// fields (so indices stay line numbers - 1).
std::vector<std::vector<std::string_view>> split_lines(std::string_view text);

// A field that reads as a number; nothing for an unknown value ("?", "nan", "NaN").
enum class FieldKind { number, unknown, bad };
FieldKind read_field(std::string_view field, double& value);

// Problems of one file, each with its line; at most a screenful is kept.
class LineErrors {
 public:
  explicit LineErrors(std::string file) : file_(std::move(file)) {}
  void add(std::size_t line, const std::string& message);
  // Throws FileError with every problem when there is any.
  void throw_if_any() const;
  const std::string& file() const { return file_; }

 private:
  std::string file_;
  std::vector<FileIssue> issues_;
  std::size_t dropped_ = 0;
};

// The fields of one row as numbers: false (and the problem added) if one is no number;
// `unknown` is set if one is an unknown value (its number is then NaN).
bool read_numbers(const std::vector<std::string_view>& fields, std::size_t line, LineErrors& errors,
                  std::vector<double>& out, bool& unknown);

// A person id or frame written as a number ("1.0000000e+00" in obsmat files): an integer.
bool whole(double v);

}  // namespace sfgm::track_text
