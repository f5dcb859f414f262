#include "app/python/batch_pool.hpp"

#include <time.h>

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
// spinning, and falls to a quarter when it did not. No sched_yield: on a loaded machine it hands
// the core to another process for a whole time slice, far longer than a step.
template <class Ready>
bool spin_until(const Ready& ready, int& budget_us) {
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::microseconds(budget_us);
  for (unsigned i = 1;; ++i) {
    if (ready()) {
      budget_us = std::min(budget_us + budget_us / 4 + 1, static_cast<int>(BatchPool::kSpin.count()));
      return true;
    }
    if (budget_us == 0) break;
    cpu_relax();
    if (i % 64 == 0 && std::chrono::steady_clock::now() > give_up) break;
  }
  budget_us /= 4;
  return false;
}

double thread_cpu_us() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return 1e6 * static_cast<double>(t.tv_sec) + 1e-3 * static_cast<double>(t.tv_nsec);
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

int BatchPool::spin_budget(int budget_us) const {
  // Crowded: sleep at once. Otherwise at least kMinSpin, so that a budget cut down by a few long
  // waits (a learner busy between steps, a collection) grows back once waits are short again.
  return crowded_.load() ? 0 : std::max(budget_us, static_cast<int>(kMinSpin.count()));
}

void BatchPool::run_items(std::size_t t, std::exception_ptr& error) {
  const auto wall_start = std::chrono::steady_clock::now();
  const double cpu_start = thread_cpu_us();
  for (std::size_t i = t; i < n_; i += count_) {
    try {
      (*fn_)(i);
    } catch (...) {
      if (!error) error = std::current_exception();
    }
  }
  // A thread that got less than 80 % of a core while it worked shares its cores with other
  // processes: spinning would take the core its partner needs. Judged on 50 us of work or more.
  const double wall_us =
      std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - wall_start).count();
  if (wall_us >= 50.0) crowded_.store(thread_cpu_us() - cpu_start < 0.8 * wall_us);
}

void BatchPool::work_loop(std::size_t t) {
  Slot& slot = slots_[t];
  std::uint64_t seen = 0;
  int spin_us = static_cast<int>(kSpin.count());
  const auto published = [&] { return stopping_.load() || generation_.load() != seen; };
  for (;;) {
    spin_us = spin_budget(spin_us);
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
  caller_spin_us_ = spin_budget(caller_spin_us_);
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
