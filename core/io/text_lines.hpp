#pragma once
// A text file read line by line with bounded memory (recordings reach 2 GiB): the file is
// opened as read_text_file opens it (a FIFO nobody writes to reads as empty, a directory is
// refused), its total size is capped, each line is capped, and a NUL byte, which no JSON text
// holds, is refused at its line and column as soon as it is read, so a huge binary file is
// refused after its first block instead of after reading all of it.
#include <cstddef>
#include <string>

namespace sfgm {

class TextLines {
 public:
  // Throws FileError when the file cannot be opened or is a directory or too large.
  TextLines(std::string file, std::size_t max_bytes, std::size_t max_line_bytes);
  ~TextLines();
  TextLines(const TextLines&) = delete;
  TextLines& operator=(const TextLines&) = delete;

  // The next line without its "\n" (and a "\r" before it); false at the end of the file.
  // Throws FileError (with the line and column) on a NUL byte, a line over the cap, a file
  // growing past its cap, or a read error.
  bool next(std::string& line);
  std::size_t line_number() const { return line_; }  // of the line last returned, from 1

 private:
  bool fill();  // reads the next block into buffer_; false at the end of the file

  std::string file_;
  std::size_t max_bytes_, max_line_bytes_;
  int fd_ = -1;
  std::string buffer_;
  std::size_t at_ = 0;    // next unread byte of buffer_
  std::size_t read_ = 0;  // bytes read from the file so far
  std::size_t line_ = 0;
  bool ended_ = false;
};

}  // namespace sfgm
