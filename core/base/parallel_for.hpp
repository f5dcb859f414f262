#pragma once
// The one way the core runs work on several threads: each index's result goes to its own
// slot, so the outcome does not depend on the thread count (evaluation trials, tuning episodes).
#include <cstddef>
#include <functional>

#include "core/base/cancel.hpp"

namespace sfgm {

// Runs fn(i) for i in [0, n) on `threads` threads (the caller's included); fn writes its
// result to slot i, so the outcome is independent of the thread count. Once `cancel` is
// set no new i is started, and Cancelled is thrown after the running ones end.
void parallel_for(std::size_t n, int threads, const std::function<void(std::size_t)>& fn,
                  const CancelFlag* cancel = nullptr);

}  // namespace sfgm
