#pragma once
// A fixed set of threads that runs fn(i) for i in [0, n) again and again (one call per
// VectorEnv step) without starting threads each time. The caller's thread takes part; which
// thread runs which i does not change any result, since each i writes its own slots.
#include <condition_variable>
#include <cstddef>
#include <functional>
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

  // Returns when every fn(i) has run; rethrows the first exception one of them threw.
  void run(std::size_t n, const std::function<void(std::size_t)>& fn);
  int threads() const { return static_cast<int>(workers_.size()) + 1; }

 private:
  void work_loop();
  void take_items();
  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable wake_, done_;
  const std::function<void(std::size_t)>* fn_ = nullptr;
  std::size_t n_ = 0, next_ = 0, finished_ = 0;
  std::size_t generation_ = 0;
  bool stopping_ = false;
  std::exception_ptr error_;
};

}  // namespace sfgm::py
