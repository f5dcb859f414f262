#pragma once
// Runs the built `sfgm` binary as a user would, for the CLI tests: stdout and stderr
// together, and the exit status (-1 when a signal ended it, or `timeout` stopped it).
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

namespace sfgm::test {

struct CliResult {
  int exit_code = -1;
  std::string out;
};

// `timeout_s` > 0 bounds the run (coreutils `timeout`), so a hang fails one test, not the suite.
inline CliResult run_sfgm(const std::string& args, int timeout_s = 0) {
  const std::string command = (timeout_s > 0 ? "timeout " + std::to_string(timeout_s) + " " : std::string()) +
                              std::string(SFGM_BIN_DIR) + "/sfgm " + args + " 2>&1";
  CliResult r;
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return r;
  std::array<char, 4096> buffer{};
  while (fgets(buffer.data(), buffer.size(), pipe)) r.out += buffer.data();
  const int status = pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

}  // namespace sfgm::test
