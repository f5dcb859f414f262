#include "app/python/batch_pool.hpp"

namespace sfgm::py {

BatchPool::BatchPool(int threads) {
  for (int t = 1; t < threads; ++t) workers_.emplace_back([this] { work_loop(); });
}

BatchPool::~BatchPool() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_all();
  for (std::thread& t : workers_) t.join();
}

void BatchPool::take_items() {
  std::unique_lock<std::mutex> lock(mutex_);
  while (next_ < n_) {
    const std::size_t i = next_++;
    lock.unlock();
    try {
      (*fn_)(i);
    } catch (...) {
      lock.lock();
      if (!error_) error_ = std::current_exception();
      lock.unlock();
    }
    lock.lock();
    if (++finished_ == n_) done_.notify_all();
  }
}

void BatchPool::work_loop() {
  std::size_t seen = 0;
  for (;;) {
    {
      std::unique_lock<std::mutex> lock(mutex_);
      wake_.wait(lock, [&] { return stopping_ || generation_ != seen; });
      if (stopping_) return;
      seen = generation_;
    }
    take_items();
  }
}

void BatchPool::run(std::size_t n, const std::function<void(std::size_t)>& fn) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    fn_ = &fn;
    n_ = n;
    next_ = finished_ = 0;
    error_ = nullptr;
    ++generation_;
  }
  if (n > 1) wake_.notify_all();
  take_items();
  std::unique_lock<std::mutex> lock(mutex_);
  done_.wait(lock, [&] { return finished_ == n_; });
  fn_ = nullptr;
  if (error_) std::rethrow_exception(error_);
}

}  // namespace sfgm::py
