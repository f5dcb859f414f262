#pragma once
// Small track files in the three standard formats, written by the tests themselves.
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace sfgm::test {

// A fresh folder under the temporary directory, removed when the test's object goes.
class TempFolder {
 public:
  explicit TempFolder(const std::string& name)
      : path_(std::filesystem::temp_directory_path() / ("sfgm_" + name + "_" + std::to_string(::getpid()))) {
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempFolder() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TempFolder(const TempFolder&) = delete;
  TempFolder& operator=(const TempFolder&) = delete;
  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path write(const std::string& name, const std::string& text) const {
    const std::filesystem::path file = path_ / name;
    std::ofstream(file) << text;
    return file;
  }

 private:
  std::filesystem::path path_;
};

// One obsmat row: frame id pos_x pos_z pos_y v_x v_z v_y, as the data sets write them.
inline std::string obsmat_row(double frame, int id, double x, double y) {
  char line[200];
  std::snprintf(line, sizeof line,
                "   %.7e   %.7e   %.7e   0.0000000e+00   %.7e   0.0000000e+00   0.0000000e+00   0.0000000e+00\n", frame,
                static_cast<double>(id), x, y);
  return line;
}

}  // namespace sfgm::test
