#include "app/python/batch_pool.hpp"

#include <time.h>

#include <algorithm>
#include <utility>

namespace sfgm::py {
namespace {

void cpu_relax() {
#if defined(__x86_64__) || defined(__i386__)
  __builtin_ia32_pause();
#endif
}

// Spins until ready(), for at most budget_us, then gives up (the caller then sleeps). The budget
// adapts, as adaptive mutexes do: it grows by a quarter (up to kSpin) when the wait ended while
// spinning, and falls to a quarter when it did not. The clock is read every 64 rounds only (it
// costs a system call on some virtual machines). No sched_yield: on a loaded machine it hands the
// core to another process for a whole time slice, far longer than a step.
template <class Ready>
bool spin_until(const Ready& ready, int& budget_us) {
  budget_us = std::max(budget_us, static_cast<int>(BatchPool::kMinSpin.count()));
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::microseconds(budget_us);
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

constexpr std::uint64_t kIndexMask = 0xffffffffULL;

double thread_cpu_us() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return 1e6 * static_cast<double>(t.tv_sec) + 1e-3 * static_cast<double>(t.tv_nsec);
}

}  // namespace

BatchPool::BatchPool(int threads)
    : lane_count_(static_cast<std::size_t>(std::max(threads, 1))), lanes_(std::make_unique<Lane[]>(lane_count_)) {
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

void BatchPool::record_error(std::size_t i) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!error_ || i < error_item_) {
    error_ = std::current_exception();
    error_item_ = i;
  }
}

std::optional<bool> BatchPool::crowded_since(std::chrono::steady_clock::time_point wall, double cpu_us) {
  const double wall_us = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - wall).count();
  // Judged on 30 us of work or more: the CPU clock's resolution and the reading's own cost.
  if (wall_us < 30.0) return std::nullopt;
  return thread_cpu_us() - cpu_us < kCrowdedShare * wall_us;
}

std::size_t BatchPool::run_claimed(std::uint64_t generation, std::size_t thread) {
  // The CPU clock costs a system call (some microseconds on a virtual machine): sampled only.
  const bool sample = generation % kSampleEvery == 0;
  const auto wall = sample ? std::chrono::steady_clock::now() : std::chrono::steady_clock::time_point{};
  const double cpu_us = sample ? thread_cpu_us() : 0.0;
  const std::size_t count = lane_count();
  std::size_t claimed = 0;
  // Its own lane first, then the others' (whose threads are late or slower).
  for (std::size_t l = 0; l < count; ++l) {
    const std::size_t lane = (thread + l) % count;
    std::atomic<std::uint64_t>& claim = lanes_[lane].claim;
    for (;;) {
      std::uint64_t w = claim.load();
      if (w >> 32 != generation) break;
      const std::uint64_t i = lane + (w & kIndexMask) * count;
      // n_ may already be a later batch's here, but then the lane has moved on (start()) and the
      // claim fails.
      if (i >= n_.load()) break;
      if (!claim.compare_exchange_weak(w, w + 1)) continue;
      ++claimed;
      // Claimed: the caller cannot start another batch before this item is finished.
      try {
        (*fn_.load())(static_cast<std::size_t>(i));
      } catch (...) {
        record_error(static_cast<std::size_t>(i));
      }
      if (remaining_.fetch_sub(1) == 1 && caller_sleeping_.load()) {
        std::lock_guard<std::mutex> lock(mutex_);
        done_.notify_one();
      }
    }
  }
  if (sample && claimed > 0 && crowded_since(wall, cpu_us).value_or(false)) crowded_.store(true);
  return claimed;
}

void BatchPool::work_loop(std::size_t thread) {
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
    run_claimed(seen, thread);
  }
}

void BatchPool::start(std::size_t n, const std::function<void(std::size_t)>& fn) {
  error_ = nullptr;
  started_ = true;
  batch_start_ = std::chrono::steady_clock::now();
  if (solo_) {
    // Apart from fn_ and n_, which a thread leaving the last batch may still read.
    solo_fn_ = &fn;
    solo_n_ = n;
    return;
  }
  // The lanes move on before n_ does: a thread still leaving the last batch then either sees a
  // lane of the new batch (and stops) or the old n_ (no item left), and never claims an item
  // of the new batch under the old one's word.
  fn_.store(&fn);
  const std::uint64_t generation = (generation_.load() + 1) & kIndexMask;
  for (std::size_t l = 0; l < lane_count(); ++l) lanes_[l].claim.store(word(generation, 0));
  n_.store(n);
  remaining_.store(n);
  generation_.store(generation);
  if (sleeping_workers_.load() > 0) {
    std::lock_guard<std::mutex> lock(mutex_);
    wake_.notify_all();
  }
}

void BatchPool::run_solo() {
  const bool probe = ++solo_batches_ % probe_every_ == 0;
  const auto wall = std::chrono::steady_clock::now();
  const double cpu_us = probe ? thread_cpu_us() : 0.0;
  for (std::size_t i = 0; i < solo_n_; ++i) {
    try {
      (*solo_fn_)(i);
    } catch (...) {
      if (!error_) error_ = std::current_exception();
    }
  }
  // The solo batches' mean time (from start()), over some kSampleEvery batches.
  const double batch_us =
      std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - batch_start_).count();
  solo_us_ = solo_us_ > 0.0 ? solo_us_ + (batch_us - solo_us_) / static_cast<double>(kSampleEvery) : batch_us;
  // Nearly a whole core for the caller alone: there may be room for the others again.
  if (probe && !crowded_since(wall, cpu_us).value_or(true)) {
    solo_ = false;
    probing_ = true;
    window_ = Window{};
    crowded_.store(false);
  }
}

void BatchPool::judge_window(double batch_us) {
  window_.batches += 1;
  window_.batch_us += batch_us;
  if (window_.batches < kSampleEvery) return;
  // On trial, the threads must also beat the solo batches: with the cores shared out per
  // session (autogroup), threads that each run when they can may together go no faster.
  const bool slower = probing_ && window_.batch_us > kTrialGain * solo_us_ * static_cast<double>(window_.batches);
  const bool crowded = crowded_.load() || slower;
  if (probing_) probe_every_ = crowded ? std::min(2 * probe_every_, kMaxProbeEvery) : kProbeEvery;
  probing_ = false;
  window_ = Window{};
  crowded_.store(false);
  if (crowded) {
    solo_ = true;
    solo_batches_ = 0;
  }
}

void BatchPool::finish() {
  if (!started_) return;
  started_ = false;
  if (solo_) {
    run_solo();
    solo_fn_ = nullptr;
    if (error_) std::rethrow_exception(std::exchange(error_, nullptr));
    return;
  }
  run_claimed(generation_.load(), 0);
  const auto finished = [&] { return remaining_.load() == 0; };
  if (!spin_until(finished, caller_spin_us_)) {
    std::unique_lock<std::mutex> lock(mutex_);
    caller_sleeping_ = true;
    done_.wait(lock, finished);
    caller_sleeping_ = false;
  }
  fn_.store(nullptr);
  if (!workers_.empty())
    judge_window(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - batch_start_).count());
  if (error_) std::rethrow_exception(std::exchange(error_, nullptr));
}

void BatchPool::run(std::size_t n, const std::function<void(std::size_t)>& fn) {
  start(n, fn);
  finish();
}

}  // namespace sfgm::py
