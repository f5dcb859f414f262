#include "app/python/batch_pool.hpp"

#include <algorithm>

namespace sfgm::py {
namespace {

void cpu_relax() {
#if defined(__x86_64__) || defined(__i386__)
  __builtin_ia32_pause();
#endif
}

// Spins until ready(), for at most budget_us, then gives up (the caller then sleeps). The budget
// adapts, as adaptive mutexes do: it grows by a quarter (up to kSpin) when the wait ended while
// spinning, and falls to a quarter when it did not. On an idle machine the other side answers within microseconds and the
// spin stays; on a loaded one, where the two threads share fewer cores than they are, spinning
// would take the core the other side needs, and the budget falls to nothing (sleep at once).
// No sched_yield: on a loaded machine it hands the core to another process for a whole slice.
template <class Ready>
bool spin_until(const Ready& ready, int& budget_us) {
  const auto start = std::chrono::steady_clock::now();
  const auto give_up = start + std::chrono::microseconds(budget_us);
  for (unsigned i = 1;; ++i) {
    if (ready()) {
      budget_us = std::min(budget_us + budget_us / 4 + 1, static_cast<int>(BatchPool::kSpin.count()));
      return true;
    }
    cpu_relax();
    if (i % 64 == 0 && std::chrono::steady_clock::now() > give_up) break;
  }
  budget_us /= 4;
  return false;
}

}  // namespace

BatchPool::BatchPool(int threads)
    : count_(static_cast<std::size_t>(std::max(threads, 1))), slots_(std::make_unique<Slot[]>(count_)) {
  for (int t = 1; t < threads; ++t) workers_.emplace_back([this, t] { work_loop(static_cast<std::size_t>(t)); });
}

BatchPool::~BatchPool() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_all();
  for (std::thread& t : workers_) t.join();
}

void BatchPool::run_items(std::size_t t, std::exception_ptr& error) const {
  for (std::size_t i = t; i < n_; i += count_) {
    try {
      (*fn_)(i);
    } catch (...) {
      if (!error) error = std::current_exception();
    }
  }
}

void BatchPool::work_loop(std::size_t t) {
  Slot& slot = slots_[t];
  std::uint64_t seen = 0;
  int spin_us = static_cast<int>(kSpin.count());
  const auto published = [&] { return stopping_.load() || generation_.load() != seen; };
  for (;;) {
    if (!spin_until(published, spin_us)) {
      std::unique_lock<std::mutex> lock(mutex_);
      // Counted before the check, and the caller reads it after publishing: one of the two sees
      // the other's write, so no wake-up is lost.
      ++sleeping_workers_;
      wake_.wait(lock, published);
      --sleeping_workers_;
    }
    if (stopping_) return;
    seen = generation_.load();
    slot.error = nullptr;
    run_items(t, slot.error);
    slot.done.store(seen);
    if (caller_sleeping_.load()) {
      std::lock_guard<std::mutex> lock(mutex_);
      done_.notify_one();
    }
  }
}

bool BatchPool::all_done(std::uint64_t generation) const {
  for (std::size_t t = 1; t < count_; ++t)
    if (slots_[t].done.load() != generation) return false;
  return true;
}

void BatchPool::run(std::size_t n, const std::function<void(std::size_t)>& fn) {
  fn_ = &fn;
  n_ = n;
  const std::uint64_t generation = generation_.load() + 1;
  generation_.store(generation);
  if (sleeping_workers_.load() > 0) {
    std::lock_guard<std::mutex> lock(mutex_);
    wake_.notify_all();
  }
  std::exception_ptr error;
  run_items(0, error);
  const auto finished = [&] { return all_done(generation); };
  if (!spin_until(finished, caller_spin_us_)) {
    std::unique_lock<std::mutex> lock(mutex_);
    caller_sleeping_ = true;
    done_.wait(lock, finished);
    caller_sleeping_ = false;
  }
  fn_ = nullptr;
  for (std::size_t t = 1; !error && t < count_; ++t) error = slots_[t].error;
  if (error) std::rethrow_exception(error);
}

}  // namespace sfgm::py
