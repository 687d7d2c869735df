#pragma once
// Shared by the subcommands that optimise policies: progress lines a person can follow during
// a long optimisation, the summary of its result, and Ctrl-C handling.
#include <atomic>
#include <map>
#include <memory>
#include <mutex>
#include <string>

#include <spdlog/logger.h>

#include "pilco/learn/policy_learning.hpp"
#include "pilco/train/gp_training.hpp"

namespace pilco::app {

/// Logs the optimisation's state at most every few seconds (and its first iteration), and the
/// first few failed evaluations.
class OptimisationProgressLog {
 public:
  explicit OptimisationProgressLog(std::shared_ptr<spdlog::logger> log, double everySeconds = 5.0)
      : log_(std::move(log)), every_(everySeconds) {}
  void report(const PolicyLearningProgress& p);
  void failure(const std::string& message);

 private:
  std::shared_ptr<spdlog::logger> log_;
  double every_;
  double next_ = 0;
  int failures_ = 0;
};

/// Logs a GP training's progress at most every few seconds per stage (an output's
/// hyper-parameters, the inducing inputs); safe to call from several threads.
class TrainingProgressLog {
 public:
  explicit TrainingProgressLog(std::shared_ptr<spdlog::logger> log, double everySeconds = 5.0)
      : log_(std::move(log)), every_(everySeconds) {}
  void report(const TrainingProgress& p);

 private:
  std::shared_ptr<spdlog::logger> log_;
  double every_;
  std::mutex mutex_;
  std::map<std::string, double> next_;  // per stage
};

/// "at most 1 min 20 s left": the time the remaining iterations take at the pace so far (an
/// upper bound, since an optimisation may stop before its cap).
std::string timeLeft(Index iteration, Index maxIterations, double seconds);

/// "J 39.62 -> 37.05 in 20 iterations, 99 evaluations (Maximum_Iterations_Exceeded), 1.8 s".
void logLearningResult(spdlog::logger& log, const PolicyLearningResult& r);

/// While it lives, the first Ctrl-C (SIGINT) or SIGTERM sets flag() instead of ending the
/// program; a second one ends it at once.
class StopOnInterrupt {
 public:
  StopOnInterrupt();
  ~StopOnInterrupt();
  StopOnInterrupt(const StopOnInterrupt&) = delete;
  StopOnInterrupt& operator=(const StopOnInterrupt&) = delete;
  [[nodiscard]] const std::atomic<bool>* flag() const;
};

}  // namespace pilco::app
