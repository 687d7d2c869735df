#include "progress.hpp"

#include <cmath>
#include <csignal>
#include <cstdio>

#include "pilco/core/counted.hpp"

namespace pilco::app {

namespace {
std::atomic<bool> gStop{false};
extern "C" void onInterrupt(int signal) {
  if (gStop.exchange(true)) {
    std::signal(signal, SIG_DFL);
    std::raise(signal);
  }
}
}  // namespace

std::string timeLeft(Index iteration, Index maxIterations, double seconds) {
  if (iteration <= 0 || maxIterations <= iteration || !(seconds > 0)) return {};
  const double left = seconds / static_cast<double>(iteration) * static_cast<double>(maxIterations - iteration);
  char text[64];
  if (left < 60) {
    std::snprintf(text, sizeof text, "at most %.0f s left", std::ceil(left));
  } else if (left < 3600) {
    std::snprintf(text, sizeof text, "at most %.0f min %.0f s left", std::floor(left / 60), std::fmod(std::ceil(left), 60));
  } else {
    std::snprintf(text, sizeof text, "at most %.0f h %.0f min left", std::floor(left / 3600),
                  std::floor(std::fmod(left, 3600) / 60));
  }
  return text;
}

namespace {
std::string paceSuffix(Index iteration, Index maxIterations, double seconds) {
  const std::string left = timeLeft(iteration, maxIterations, seconds);
  return left.empty() ? std::string() : ", " + left;
}
std::string ofMax(Index maxIterations) {
  return maxIterations > 0 ? " of " + std::to_string(maxIterations) : std::string();
}
}  // namespace

void OptimisationProgressLog::report(const PolicyLearningProgress& p) {
  if (p.iteration > 0 && p.seconds < next_) return;
  next_ = p.seconds + every_;
  log_->info("  optimiser iteration {:4}{}: J {:.6g} (best {:.6g}), {}, {:.1f} s{}", p.iteration,
             ofMax(p.maxIterations), p.value, p.bestValue, counted(p.evaluations, "evaluation"), p.seconds,
             paceSuffix(p.iteration, p.maxIterations, p.seconds));
}

void TrainingProgressLog::report(const TrainingProgress& p) {
  {
    const std::lock_guard<std::mutex> guard(mutex_);
    double& next = next_[p.stage];
    if (p.iteration == 0) next = every_;  // a new optimisation of this stage
    if (p.seconds < next) return;
    next = p.seconds + every_;
  }
  log_->info("  training {}: iteration {}{}, objective {:.8g}, {:.1f} s{}", p.stage, p.iteration,
             ofMax(p.maxIterations), p.objective, p.seconds, paceSuffix(p.iteration, p.maxIterations, p.seconds));
}

void OptimisationProgressLog::failure(const std::string& message) {
  if (++failures_ <= 3) log_->warn("  evaluation failed, step cut back: {}", message);
  if (failures_ == 3) log_->warn("  (further failed evaluations are counted, not shown)");
}

void logLearningResult(spdlog::logger& log, const PolicyLearningResult& r) {
  log.info("J {:.8g} -> {:.8g} in {}, {} ({} with dJ/dp){}{}{} ({}), {:.2f} s", r.initialValue, r.value,
           counted(r.iterations, "iteration"), counted(r.evaluations, "evaluation"), r.gradientEvaluations,
           r.failedEvaluations > 0 ? " of which " + std::to_string(r.failedEvaluations) + " failed" : std::string(),
           r.limitedSteps > 0 ? ", " + counted(r.limitedSteps, "step") + " cut back to max_step" : std::string(),
           r.predictedRejections > 0
               ? ", " + counted(r.predictedRejections, "trial point") + " predicted to raise J, not evaluated"
               : std::string(),
           statusName(r.status), r.seconds);
  if (r.status == OptimiserStatus::StartPointFailed)
    log.error("the start policy cannot be evaluated on this model; it is kept unchanged");
}

StopOnInterrupt::StopOnInterrupt() {
  gStop = false;
  std::signal(SIGINT, onInterrupt);
  std::signal(SIGTERM, onInterrupt);
}

StopOnInterrupt::~StopOnInterrupt() {
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
}

const std::atomic<bool>* StopOnInterrupt::flag() const { return &gStop; }

}  // namespace pilco::app
