#include "app/python/planned_evaluation.hpp"

#include <algorithm>
#include <stdexcept>

#include "app/cli/evaluation_runner.hpp"
#include "app/python/trial_codec.hpp"

namespace sfgm::py {
namespace {

struct EvaluationOver {};  // ends the command at its trials, before anything is written

}  // namespace

PlannedEvaluation::PlannedEvaluation(std::vector<std::string> args) {
  thread_ = std::thread([this, a = std::move(args)]() mutable { serve(std::move(a)); });
  std::unique_lock<std::mutex> lock(mutex_);
  changed_.wait(lock, [&] { return planned_ || finished_; });
  if (!planned_) {
    lock.unlock();
    thread_.join();
    std::rethrow_exception(error_ ? error_ : std::make_exception_ptr(std::runtime_error("evaluate: no trials")));
  }
}

PlannedEvaluation::~PlannedEvaluation() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  changed_.notify_all();
  if (thread_.joinable()) thread_.join();
}

void PlannedEvaluation::serve(std::vector<std::string> args) {
  CLI::App app{"sfgm"};
  app.require_subcommand(1);
  cli::add_evaluate_command(app,
                            [&](const std::vector<Scenario>& s, const std::vector<Method>& m,
                                const EvaluationConfig& c) -> std::vector<TrialResult> {
                              std::unique_lock<std::mutex> lock(mutex_);
                              size_ = evaluation_size(s, m, c);
                              planned_ = true;
                              changed_.notify_all();
                              for (;;) {
                                changed_.wait(lock, [&] { return stopping_ || request_; });
                                if (stopping_) throw EvaluationOver{};
                                const auto [begin, end] = *request_;
                                request_.reset();
                                lock.unlock();
                                std::string encoded;
                                std::exception_ptr error;
                                try {
                                  encoded = encode_trials(evaluate_trials(s, m, c, begin, end));
                                } catch (...) {
                                  error = std::current_exception();
                                }
                                lock.lock();
                                if (error)
                                  error_ = error;
                                else
                                  reply_ = std::move(encoded);
                                changed_.notify_all();
                              }
                            });
  std::reverse(args.begin(), args.end());  // CLI11 takes the arguments last first
  std::exception_ptr error;
  try {
    app.parse(args);
  } catch (const EvaluationOver&) {
  } catch (...) {
    error = std::current_exception();
  }
  std::lock_guard<std::mutex> lock(mutex_);
  if (error) error_ = error;
  finished_ = true;
  changed_.notify_all();
}

std::string PlannedEvaluation::run(std::size_t begin, std::size_t end) {
  std::unique_lock<std::mutex> lock(mutex_);
  if (finished_) throw std::runtime_error("evaluate: the planned evaluation has ended");
  error_ = nullptr;
  request_ = {begin, end};
  changed_.notify_all();
  changed_.wait(lock, [&] { return reply_ || error_ || finished_; });
  if (error_) std::rethrow_exception(std::exchange(error_, nullptr));
  if (!reply_) throw std::runtime_error("evaluate: the planned evaluation has ended");
  std::string out = std::move(*reply_);
  reply_.reset();
  return out;
}

}  // namespace sfgm::py
