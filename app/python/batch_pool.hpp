#pragma once
// A fixed set of threads that runs fn(i) for i in [0, n) again and again (one batch per
// VectorEnv step) without starting threads each time. The caller's thread takes part.
//
// Items are claimed one at a time, not dealt out in advance. Thread t of T first claims the
// items of its own lane (i % T == t: the same episodes at every batch, whose state stays in its
// core's caches), then those left in the other lanes: a thread that is late (asleep, or
// descheduled on a loaded machine) leaves its share to the others instead of holding the whole
// batch up, and a long item (an episode that ends and is reset) does not leave the other
// threads idle. Each i writes only its own slots, so which thread ran it changes no result.
//
// A batch is started (start) and then finished (finish) by the caller: between the two the
// other threads already work while the caller does its own serial part of the step (making
// the step's numpy arrays, with the GIL held); finish then claims what is left and waits.
//
// A VectorEnv step is short (a few decisions, some 20 us each), and between two steps the
// caller spends a few microseconds in Python. A wake-up of a sleeping thread costs tens of
// microseconds on a virtual machine, so each waiting side first spins, up to a budget, and only
// then sleeps. The budget adapts (batch_pool.cpp): it shrinks when waits outlast it.
//
// Threads help only when they get cores. On a loaded machine they may not: with Linux's
// autogroup scheduling a process gets its session's share of the machine however many threads
// it runs, and its threads then take turns on that share: the caller waits, at the end of a
// batch, for a thread descheduled in the middle of an item, or runs most items itself while the
// others are not running, and pays for waking them. So the pool judges windows of
// kSampleEvery batches: crowded when a thread got less than kCrowdedShare of a core while it
// worked (its CPU time over the wall time, sampled once a window: the CPU clock is a system
// call). The caller's waits and its share of the items are no test: on an idle machine they
// vary with the items' lengths, and judged by them the pool went solo a third of the time.
// Crowded, the caller runs the batches alone (solo) and the others sleep; every probe_every_
// solo batches, if the caller alone got nearly a whole core, the threads are tried again for a
// window, which must also be faster than the solo batches were (probe_every_ doubles, up to
// kMaxProbeEvery, each time the trial fails).
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <exception>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

namespace sfgm::py {

class BatchPool {
 public:
  explicit BatchPool(int threads);  // threads in all, the caller's included
  BatchPool(const BatchPool&) = delete;
  BatchPool& operator=(const BatchPool&) = delete;
  ~BatchPool();

  // Starts the batch fn(0) .. fn(n - 1) on the other threads; fn must live until finish().
  // At most one batch at a time.
  void start(std::size_t n, const std::function<void(std::size_t)>& fn);
  // Runs the items no thread has claimed yet, waits for the others, and rethrows the exception
  // of the lowest item that threw.
  void finish();
  // start + finish.
  void run(std::size_t n, const std::function<void(std::size_t)>& fn);
  int threads() const { return static_cast<int>(lane_count_); }

  // The longest a waiting side spins before it sleeps.
  static constexpr std::chrono::microseconds kSpin{100};
  // The shortest spin budget: a budget cut down by a few long waits (a learner busy between
  // steps) grows back once waits are short again.
  static constexpr std::chrono::microseconds kMinSpin{4};
  static constexpr std::uint64_t kSampleEvery = 16;
  static constexpr double kCrowdedShare = 0.5;
  static constexpr std::uint64_t kProbeEvery = 256;
  // A trial of the threads fails unless its batches take less than kTrialGain of the solo ones.
  static constexpr double kTrialGain = 0.85;
  static constexpr std::uint64_t kMaxProbeEvery = 16 * kProbeEvery;
  // Whether the last batches ran on the caller's thread alone (see above).
  bool solo() const { return solo_; }

 private:
  // A lane's claim word: the batch's generation (high 32 bits) and the lane's next unclaimed
  // item (low 32 bits: the k-th item of lane l is l + k x lanes), so that a claim of a past
  // batch's item fails instead of taking one of the present batch.
  static std::uint64_t word(std::uint64_t generation, std::uint64_t next) { return generation << 32 | next; }
  struct alignas(64) Lane {
    std::atomic<std::uint64_t> claim{0};
  };
  std::size_t lane_count() const { return lane_count_; }
  void work_loop(std::size_t thread);
  // Claims and runs items of `generation`, its own lane's first, until none is left; returns
  // how many it ran.
  std::size_t run_claimed(std::uint64_t generation, std::size_t thread);
  void record_error(std::size_t i);
  void run_solo();
  // Adds a batch's time (start() to the end of the wait for the others) to the window, and at
  // the window's end goes solo if it was crowded.
  void judge_window(double batch_us);
  // Whether a thread that worked from (wall, cpu) until now got less than kCrowdedShare of a
  // core; none when it worked too briefly to tell.
  static std::optional<bool> crowded_since(std::chrono::steady_clock::time_point wall, double cpu_us);

  std::vector<std::thread> workers_;
  // Written by the caller before it publishes a batch (generation_), read by the workers after.
  std::atomic<const std::function<void(std::size_t)>*> fn_{nullptr};
  std::atomic<std::size_t> n_{0};
  const std::size_t lane_count_;   // the threads, the caller's included
  std::unique_ptr<Lane[]> lanes_;  // one per thread, the caller's first
  alignas(64) std::atomic<std::uint64_t> generation_{0};
  alignas(64) std::atomic<std::size_t> remaining_{0};  // items of the batch not finished yet
  alignas(64) std::atomic<bool> stopping_{false};
  std::atomic<int> sleeping_workers_{0};
  std::atomic<bool> caller_sleeping_{false};
  bool started_ = false;
  bool solo_ = false;
  const std::function<void(std::size_t)>* solo_fn_ = nullptr;  // the solo batch
  std::size_t solo_n_ = 0;
  std::uint64_t solo_batches_ = 0;  // batches run solo since the threads were last tried
  std::uint64_t probe_every_ = kProbeEvery;
  double solo_us_ = 0.0;              // the solo batches' mean time, start() to finish()'s end
  bool probing_ = false;              // the threads are on trial after solo batches
  std::atomic<bool> crowded_{false};  // a thread of the window's sampled batch was crowded
  struct Window {
    std::uint64_t batches = 0;
    double batch_us = 0.0;
  } window_;
  std::chrono::steady_clock::time_point batch_start_;
  int caller_spin_us_ = static_cast<int>(kSpin.count());
  std::mutex mutex_;
  std::condition_variable wake_, done_;
  // The lowest item that threw in the batch, and what (under mutex_).
  std::size_t error_item_ = 0;
  std::exception_ptr error_;
};

}  // namespace sfgm::py
