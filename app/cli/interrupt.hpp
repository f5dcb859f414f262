#pragma once
// Ctrl-C (SIGINT) or SIGTERM during a long command: the first one asks the command to stop
// at its next safe point (a training saves a resumable checkpoint, an evaluation publishes
// nothing, and staged output is removed); a second one ends the process at once.
#include <stdexcept>
#include <string>

#include "core/base/cancel.hpp"

namespace sfgm::cli {

// Thrown by a command that stopped on request; main() prints the message and exits with
// 128 + the signal's number, as a shell does for a process the signal ended.
struct Interrupted : std::runtime_error {
  Interrupted(const std::string& message, int signal_number)
      : std::runtime_error(message), exit_code(128 + signal_number) {}
  int exit_code;
};

// Installs the handlers for its lifetime (one at a time) and restores the old ones.
class InterruptScope {
 public:
  InterruptScope();
  InterruptScope(const InterruptScope&) = delete;
  InterruptScope& operator=(const InterruptScope&) = delete;
  ~InterruptScope();

  const CancelFlag* flag() const;
  bool requested() const { return cancel_requested(flag()); }
  int signal_number() const;                                 // the first signal received (0: none)
  [[noreturn]] void stop(const std::string& message) const;  // throws Interrupted
};

}  // namespace sfgm::cli
