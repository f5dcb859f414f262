#include "core/io/atomic_file.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cctype>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace sfgm {
namespace {

[[noreturn]] void fail(const std::filesystem::path& file, const std::string& what) {
  throw std::runtime_error(file.string() + ": " + what + ": " + std::strerror(errno));
}

// The target name of "<name>.tmp.<pid>.<n>" (the temporary names below) when its process is
// gone: what a killed writer of `name` left. "" for every other name, so no file of the
// user's is touched.
std::string stale_temporary_of(const std::string& entry) {
  const std::size_t at = entry.rfind(".tmp.");
  if (at == std::string::npos || at == 0) return "";
  const char* p = entry.c_str() + at + 5;
  if (!std::isdigit(static_cast<unsigned char>(*p))) return "";
  char* end = nullptr;
  const long pid = std::strtol(p, &end, 10);
  if (*end != '.' || pid <= 0 || end[1] == '\0') return "";
  for (const char* c = end + 1; *c != '\0'; ++c)
    if (!std::isdigit(static_cast<unsigned char>(*c))) return "";
  const bool gone = pid != static_cast<long>(::getpid()) && ::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH;
  return gone ? entry.substr(0, at) : "";
}

}  // namespace

// docs/OUTPUTS.md: the next save of a file removes the temporaries killed saves of it left.
void remove_stale_temporaries(const std::vector<std::filesystem::path>& targets) {
  std::map<std::filesystem::path, std::set<std::string>> names;  // by folder
  for (const std::filesystem::path& t : targets)
    names[t.has_parent_path() ? t.parent_path() : std::filesystem::path(".")].insert(t.filename().string());
  for (const auto& [folder, wanted] : names) {
    std::error_code ec;
    for (std::filesystem::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec)) {
      const std::string entry = it->path().filename().string();
      std::error_code ignored;
      if (entry.find(".tmp.") == std::string::npos || std::filesystem::is_directory(it->symlink_status(ignored)))
        continue;
      const std::string of = stale_temporary_of(entry);
      if (!of.empty() && wanted.count(of) > 0) std::filesystem::remove(it->path(), ignored);
    }
  }
}

void write_file_atomically(const std::filesystem::path& requested, std::string_view content) {
  // Saving through a symbolic link replaces the file it points to and keeps the link.
  std::error_code ec;
  std::filesystem::path target = requested;
  if (std::filesystem::is_symlink(requested, ec)) {
    const std::filesystem::path real = std::filesystem::weakly_canonical(requested, ec);
    if (!ec) target = real;
  }
  remove_stale_temporaries({target});
  struct stat existing {};
  const mode_t mode = ::stat(target.c_str(), &existing) == 0 ? (existing.st_mode & 07777) : 0644;
  // O_EXCL | O_NOFOLLOW: never write through a file or link someone placed at the temporary name.
  static std::atomic<unsigned> counter{0};
  const std::filesystem::path temporary = target.string() + ".tmp." + std::to_string(static_cast<long>(::getpid())) +
                                          "." + std::to_string(counter.fetch_add(1));
  const int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, mode);
  if (fd < 0) fail(temporary, "cannot create temporary file");
  ::fchmod(fd, mode);  // the old file's mode, not the umask's
  std::size_t written = 0;
  while (written < content.size()) {
    const ssize_t n = ::write(fd, content.data() + written, content.size() - written);
    if (n < 0) {
      if (errno == EINTR) continue;
      const int error = errno;
      ::close(fd);
      ::unlink(temporary.c_str());
      errno = error;
      fail(temporary, "write failed");
    }
    written += static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0 || ::close(fd) != 0) {
    const int error = errno;
    ::unlink(temporary.c_str());
    errno = error;
    fail(temporary, "flush failed");
  }
  if (::rename(temporary.c_str(), target.c_str()) != 0) {
    const int error = errno;
    ::unlink(temporary.c_str());
    errno = error;
    fail(target, "cannot replace file");
  }
}

std::string read_file(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw std::runtime_error(file.string() + ": cannot open file: " + std::strerror(errno));
  std::ostringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

}  // namespace sfgm
