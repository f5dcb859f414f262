#pragma once
// A command that failed after reporting why (each failed training of `train --seeds` printed
// its own errors): main() prints the summary and exits with `exit_code`; the Python module
// raises it as an exception, as it does every other failure.
#include <stdexcept>
#include <string>

namespace sfgm::cli {

struct CommandFailed : std::runtime_error {
  CommandFailed(const std::string& message, int status) : std::runtime_error(message), exit_code(status) {}
  int exit_code;
};

}  // namespace sfgm::cli
