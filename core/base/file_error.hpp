#pragma once
// FileError, the one exception type for a refused file (scenario, recording, parameters,
// policy): every problem as a FileIssue carrying the file, the JSON pointer, the line and the
// column, so a user can go straight to the spot. Plain data in base, so that every layer can
// refuse a file with it; the readers are in core/io.
#include <cstddef>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace sfgm {

struct FileIssue {
  std::string file;        // as given by the caller
  std::string pointer;     // JSON pointer of the value ("" = the whole document or no value)
  std::size_t line = 0;    // 1-based; 0 when unknown (a scenario built in memory)
  std::size_t column = 0;  // 1-based, in UTF-8 characters
  std::string message;
  // "line 12, column 5" and/or the pointer, whichever are known ("" when neither).
  std::string location() const;
  // "file: line 12, column 5: /people/1/speed_mps: message", control characters escaped.
  std::string str() const;
};

class FileError : public std::runtime_error {
 public:
  explicit FileError(std::vector<FileIssue> issues);
  FileError(std::string file, std::string message);  // one issue without a location
  const std::vector<FileIssue>& issues() const { return issues_; }
  const std::string& file() const;  // of the first issue
  std::size_t line() const;         // of the first issue (0 when unknown)

 private:
  std::vector<FileIssue> issues_;
};

// Shows control characters (and DEL) as \n, \t, \xNN, bytes that are not UTF-8 as \xNN, and
// C1 controls and bidirectional overrides as \uNNNN, so that text taken from a file cannot
// forge lines or terminal output in a message.
std::string escape_control(std::string_view text);

}  // namespace sfgm
