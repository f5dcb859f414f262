#pragma once
// One `sfgm evaluate ARGS` planned once (scenarios and policies loaded, methods built, the
// baselines tuned if asked) and then asked for slices of its trials, again and again: what a
// Dask worker keeps between the batches of one sweep, so a batch costs its trials only. The
// command runs on a thread of its own, stopped at its trials; it never writes its outputs.
#include <condition_variable>
#include <cstddef>
#include <exception>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <utility>
#include <vector>

namespace sfgm::py {

class PlannedEvaluation {
 public:
  // Plans the evaluation of `args` ("evaluate", ...); throws what the command threw on the way.
  explicit PlannedEvaluation(std::vector<std::string> args);
  PlannedEvaluation(const PlannedEvaluation&) = delete;
  PlannedEvaluation& operator=(const PlannedEvaluation&) = delete;
  ~PlannedEvaluation();

  std::size_t size() const { return size_; }  // trials in all
  // Slots [begin, end) of the evaluation, encoded (trial_codec.hpp).
  std::string run(std::size_t begin, std::size_t end);

 private:
  void serve(std::vector<std::string> args);
  std::mutex mutex_;
  std::condition_variable changed_;
  bool planned_ = false, stopping_ = false, finished_ = false;
  std::size_t size_ = 0;
  std::optional<std::pair<std::size_t, std::size_t>> request_;
  std::optional<std::string> reply_;
  std::exception_ptr error_;
  std::thread thread_;
};

}  // namespace sfgm::py
