#pragma once
// A fixed set of threads that runs fn(i) for i in [0, n) again and again (one call per
// VectorEnv step) without starting threads each time. The caller's thread takes part. Thread t
// of T runs the items i with i % T == t, always the same ones: no item is handed out at run
// time, and since each i writes its own slots, which thread runs it changes no result.
//
// A VectorEnv step is short (a few decisions, some 20 us each), and between two steps the
// caller spends a few microseconds in Python. Blocking on a condition variable at each step
// costs a wake-up of a sleeping thread (tens of microseconds on a virtual machine, more than the
// step's work), so each side first waits by spinning, up to kSpin, and only then sleeps. Not
// where spinning does not pay: the budget shrinks when waits outlast it (batch_pool.cpp), and
// is zero while the threads do not get whole cores (a loaded machine, where a spinning thread
// takes the core the thread it waits for needs).
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <exception>
#include <functional>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

namespace sfgm::py {

class BatchPool {
 public:
  explicit BatchPool(int threads);  // threads in all, the caller's included
  BatchPool(const BatchPool&) = delete;
  BatchPool& operator=(const BatchPool&) = delete;
  ~BatchPool();

  // Returns when every fn(i) has run; rethrows the exception of the lowest thread that threw.
  void run(std::size_t n, const std::function<void(std::size_t)>& fn);
  int threads() const { return static_cast<int>(count_); }

  // The longest a waiting side spins before it sleeps.
  static constexpr std::chrono::microseconds kSpin{100};
  // The shortest spin while the threads get whole cores.
  static constexpr std::chrono::microseconds kMinSpin{8};

 private:
  // One worker's state, on its own cache line: the caller polls `done` while others write theirs.
  struct alignas(64) Slot {
    std::atomic<std::uint64_t> done{0};  // the last generation this worker finished
    std::exception_ptr error;            // what its items threw in that generation
  };
  void work_loop(std::size_t t);
  void run_items(std::size_t t, std::exception_ptr& error);
  int spin_budget(int budget_us) const;
  bool all_done(std::uint64_t generation) const;

  const std::size_t count_;  // threads, the caller's included
  std::vector<std::thread> workers_;
  std::unique_ptr<Slot[]> slots_;  // one per worker thread (the caller is thread 0)
  // Written by the caller before it publishes a generation, read by the workers after.
  const std::function<void(std::size_t)>* fn_ = nullptr;
  std::size_t n_ = 0;
  alignas(64) std::atomic<std::uint64_t> generation_{0};
  std::atomic<bool> stopping_{false};
  std::atomic<int> sleeping_workers_{0};
  std::atomic<bool> caller_sleeping_{false};
  std::atomic<bool> crowded_{false};  // the last step's threads got less than 80 % of a core
  int caller_spin_us_ = static_cast<int>(kSpin.count());
  std::mutex mutex_;
  std::condition_variable wake_, done_;
};

}  // namespace sfgm::py
