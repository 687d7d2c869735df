#include "progress.hpp"

#include <csignal>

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

void OptimisationProgressLog::report(const PolicyLearningProgress& p) {
  if (p.iteration > 0 && p.seconds < next_) return;
  next_ = p.seconds + every_;
  log_->info("  optimiser iteration {:4}: J {:.6g} (best {:.6g}), {}, {:.1f} s", p.iteration, p.value,
             p.bestValue, counted(p.evaluations, "evaluation"), p.seconds);
}

void OptimisationProgressLog::failure(const std::string& message) {
  if (++failures_ <= 3) log_->warn("  evaluation failed, step cut back: {}", message);
  if (failures_ == 3) log_->warn("  (further failed evaluations are counted, not shown)");
}

void logLearningResult(spdlog::logger& log, const PolicyLearningResult& r) {
  log.info("J {:.8g} -> {:.8g} in {}, {}{}{} ({}), {:.2f} s", r.initialValue, r.value,
           counted(r.iterations, "iteration"), counted(r.evaluations, "evaluation"),
           r.failedEvaluations > 0 ? " of which " + std::to_string(r.failedEvaluations) + " failed" : std::string(),
           r.limitedSteps > 0 ? ", " + counted(r.limitedSteps, "step") + " cut back to max_step" : std::string(),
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
