#pragma once
// Stopping long work early at a safe point. The caller owns the flag (the CLI sets it from
// SIGINT/SIGTERM); the work checks it between units (a trial, a candidate, an episode) and
// throws Cancelled, so destructors remove staged output and nothing half-made is published.
#include <atomic>
#include <stdexcept>

namespace sfgm {

using CancelFlag = std::atomic<bool>;

struct Cancelled : std::runtime_error {
  Cancelled() : std::runtime_error("cancelled") {}
};

inline bool cancel_requested(const CancelFlag* flag) { return flag && flag->load(std::memory_order_relaxed); }

}  // namespace sfgm
