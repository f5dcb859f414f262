#include "app/cli/interrupt.hpp"

#include <signal.h>

#include <atomic>

namespace sfgm::cli {
namespace {

// A signal handler can reach nothing but static storage; these two lock-free atomics are
// the only state it touches, and InterruptScope is the only way to read them.
CancelFlag g_requested{false};
std::atomic<int> g_signal{0};
struct sigaction g_old_int {
}, g_old_term{};

void on_signal(int signal_number) {
  if (g_requested.load()) {
    // The second request: stop now, as if no handler were installed.
    ::signal(signal_number, SIG_DFL);
    ::raise(signal_number);
    return;
  }
  g_signal.store(signal_number);  // before the flag, so whoever sees the flag sees the signal
  g_requested.store(true);
}

}  // namespace

InterruptScope::InterruptScope() {
  g_requested.store(false);
  g_signal.store(0);
  struct sigaction action {};
  action.sa_handler = on_signal;
  sigemptyset(&action.sa_mask);
  ::sigaction(SIGINT, &action, &g_old_int);
  ::sigaction(SIGTERM, &action, &g_old_term);
}

InterruptScope::~InterruptScope() {
  ::sigaction(SIGINT, &g_old_int, nullptr);
  ::sigaction(SIGTERM, &g_old_term, nullptr);
}

const CancelFlag* InterruptScope::flag() const { return &g_requested; }

int InterruptScope::signal_number() const { return g_signal.load(); }

void InterruptScope::stop(const std::string& message) const {
  throw Interrupted(message, signal_number() > 0 ? signal_number() : SIGINT);
}

}  // namespace sfgm::cli
