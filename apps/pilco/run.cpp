// `pilco run SCENARIO`: the whole learning loop (random rollouts, then train model -> learn
// policy -> apply it, N times) in a run folder that keeps every stage; `--resume DIR`
// continues an interrupted run.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "command.hpp"
#include "logging.hpp"
#include "options.hpp"
#include "output_paths.hpp"
#include "pilco/core/counted.hpp"
#include "pilco/core/error.hpp"
#include "pilco/core/parallel.hpp"
#include "pilco/gp/moment_matching.hpp"
#include "pilco/learn/learning_run.hpp"
#include "pilco/report/html_report.hpp"
#include "pilco/scenario/limits.hpp"
#include "pilco/scenario/scenario.hpp"
#include "progress.hpp"

namespace pilco::app {

namespace {

constexpr const char* kDescription = "Learn a controller from scratch: the full PILCO loop";

struct RunCliOptions {
  std::string scenario;
  std::vector<std::string> overrides;  ///< --set PATH=VALUE
  std::string out;
  std::string resume;
  std::optional<std::uint64_t> seed;
  std::optional<Index> iterations;
  bool stopWhenSolved = false;
  bool report = false;
  bool continueRun = false;
};

std::string seconds(double s) {
  if (!std::isfinite(s)) return "-";
  char text[32];
  std::snprintf(text, sizeof text, "%.1f", s);
  return text;
}

std::string cost(double c) {
  if (!std::isfinite(c)) return "-";
  char text[32];
  std::snprintf(text, sizeof text, "%.3f", c);
  return text;
}

/// Logs to stderr and the folder's run.log, one table line per trial on stdout; with --report,
/// rewrites the folder's report.html after every trial.
class ConsoleObserver final : public RunObserver {
 public:
  explicit ConsoleObserver(bool report)
      : log_(logger("run")), progress_(log_), training_(log_), report_(report) {}
  void started(const std::filesystem::path& folder) override {
    folder_ = folder;
    addLogFile(folder / "run.log");
    // The kernels' width changes the speed only, never the results; it helps to compare times.
    log_->info("pilco {} in {}, {}, GP pair kernels {}", PILCO_VERSION, folder.string(),
               counted(parallelThreads(), "thread"), pairKernelsName());
    if (report_) log_->info("the report is rewritten after every trial: {}", (folder / "report.html").string());
  }
  void info(const std::string& message) override { log_->info("{}", message); }
  void warning(const std::string& message) override { log_->warn("{}", message); }
  void optimisation(const PolicyLearningProgress& p) override {
    if (p.iteration == 0) progress_ = OptimisationProgressLog(log_);
    progress_.report(p);
  }
  void training(const TrainingProgress& p) override { training_.report(p); }
  void trial(const TrialRecord& r) override {
    if (!headerPrinted_) {
      std::printf("%5s %4s %6s %10s %10s %6s %8s %8s %8s\n", "trial", "iter", "points", "predicted", "real",
                  "solved", "train_s", "learn_s", "apply_s");
      headerPrinted_ = true;
    }
    std::printf("%5lld %4lld %6lld %10s %10s %6s %8s %8s %8s\n", static_cast<long long>(r.trial),
                static_cast<long long>(r.iteration), static_cast<long long>(r.dataPoints),
                cost(r.predictedCost).c_str(), cost(r.realCost).c_str(), r.solved ? "yes" : "no",
                seconds(r.trainSeconds).c_str(), seconds(r.learnSeconds).c_str(), seconds(r.rolloutSeconds).c_str());
    std::fflush(stdout);
    if (report_) writeFolderReport();
  }

 private:
  // A report that cannot be written is a warning: it must not end a long run.
  void writeFolderReport() {
    try {
      writeReport({folder_, {}}, folder_ / "report.html");
    } catch (const std::exception& e) {
      log_->warn("the report could not be written: {}", e.what());
    }
  }

  std::shared_ptr<spdlog::logger> log_;
  OptimisationProgressLog progress_;
  TrainingProgressLog training_;
  bool report_ = false;
  std::filesystem::path folder_;
  bool headerPrinted_ = false;
};

std::string joinedOverrides(const std::vector<std::string>& overrides) {
  std::string out;
  for (const auto& o : overrides) out += (out.empty() ? "" : " --set ") + o;
  return out;
}

/// Reports how the run ended; its exit code.
int finish(const RunSummary& summary, const RunOptions& run, spdlog::logger& log) {
  switch (summary.status) {
    case RunStatus::Interrupted:
      log.warn("interrupted after {}, everything finished is saved; continue with `pilco run --resume {}`",
                counted(summary.trials.size(), "trial"), run.directory.string());
      return kInterrupted;
    case RunStatus::WaitingForTrial:
      log.info("waiting for the system: {}; then `pilco run --resume {}`", summary.waitingFor,
               run.directory.string());
      return kWaitingForTrial;
    case RunStatus::Solved:
    case RunStatus::Completed:
      break;
  }
  if (summary.firstSolved)
    log.info("first solved at trial {}; {} in {}, {:.1f} s", *summary.firstSolved, counted(summary.trials.size(), "trial"),
              run.directory.string(), summary.seconds);
  else
    log.info("not solved in {}; results in {}, {:.1f} s", counted(summary.trials.size(), "trial"), run.directory.string(),
              summary.seconds);
  return kSuccess;
}

int runRun(const RunCliOptions& options) {
  auto log = logger("run");
  if (options.resume.empty() == options.scenario.empty())
    throw InvalidArgument("give either a SCENARIO file or --resume DIR");
  ConsoleObserver observer(options.report);
  const StopOnInterrupt stop;
  RunOptions run;
  run.stop = stop.flag();
  run.observer = &observer;
  run.stopWhenSolved = options.stopWhenSolved;
  RunSummary summary;
  if (!options.resume.empty()) {
    if (options.seed) throw InvalidArgument("--seed cannot be given with --resume: a run keeps its seed");
    if (!options.overrides.empty())
      throw InvalidArgument("--set cannot be given with --resume: a run keeps its settings (DIR/scenario.yaml)");
    run.directory = options.resume;
    run.iterations = options.iterations.value_or(0);
    log->info("resuming the run in {}", run.directory.string());
    summary = resumeRun(run);
  } else {
    const Scenario scenario = loadScenario(options.scenario, options.overrides);
    run.seed = options.seed.value_or(scenario.seed);
    run.iterations = options.iterations.value_or(scenario.learning.iterations);
    run.directory = options.out.empty() ? "runs/" + scenario.name + "-seed" + std::to_string(run.seed) : options.out;
    if (options.continueRun && std::filesystem::exists(run.directory / "run.yaml")) {
      // The same run started before (a sweep's job run again): resume it, or end at once when
      // it is finished. Another run in the folder is refused.
      const RunRecord held = readRunRecord(run.directory);
      if (held.seed != run.seed || held.overrides != scenario.overrides)
        throw InvalidArgument(run.directory.string() + " holds another run (seed " + std::to_string(held.seed) +
                              (held.overrides.empty() ? std::string() : ", --set " + joinedOverrides(held.overrides)) +
                              "); --continue resumes only the same run");
      run.iterations = options.iterations.value_or(0);
      log->info("continuing the run in {}", run.directory.string());
      return finish(resumeRun(run), run, *log);
    }
    const NamedPath folder{"--out", run.directory};
    refuseInputsInOutputFolder(folder, {{"SCENARIO", options.scenario}}, isRunFolderFile);
    requireWritableFolder(folder);
    log->info("{}: {}, then {}; seed {}; run folder {}", scenario.name,
              counted(scenario.learning.randomRollouts, "random rollout"), counted(run.iterations, "iteration"),
              run.seed, run.directory.string());
    summary = startRun(scenario, options.scenario, run);
  }
  return finish(summary, run, *log);
}

}  // namespace

Command setupRun(CLI::App& parent) {
  auto options = std::make_shared<RunCliOptions>();
  auto* sub = parent.add_subcommand("run", kDescription);
  sub->footer(
      "J random rollouts (learning.random_rollouts), then N iterations (learning.iterations) of:\n"
      "train the GP dynamics model on all trials, learn the policy on it (warm-started from the\n"
      "previous one; with learning.optimiser.fresh_starts K, also from K fresh random policies,\n"
      "searched in parallel, the lowest J on the model kept, or a fresh one only when it is\n"
      "lower by more than fresh_start_margin; fresh_starts_until_solved: until a trial has\n"
      "solved the task), apply it to the plant and add the trial. The run folder keeps the\n"
      "effective scenario, every trial (trial_<k>.csv), model\n"
      "and policy (model_<i>.yaml, policy_<i>.yaml), the policy search (learning_<i>.yaml),\n"
      "prediction (prediction_<i>.csv), the optimiser's trace (optimisation_<i>.csv), its log\n"
      "(run.log) and trials.csv, one row per trial:\n"
      "data points, predicted and real cost, success (learning.success), seconds per stage.\n"
      "One line per trial goes to stdout, progress to stderr. Ctrl-C stops after saving what is\n"
      "finished (exit code 130); `pilco run --resume DIR` continues and reaches the same result\n"
      "as an uninterrupted run. Numerical trouble does not end a run: a failed training reuses\n"
      "the previous model, a failed policy search keeps the previous policy, a rollout that\n"
      "fails keeps its steps so far; each is logged as a warning and recorded in the folder.");
  sub->add_option("SCENARIO", options->scenario, "Scenario file (YAML)");
  addOverrideOption(*sub, options->overrides);
  sub->add_option("-o,--out", options->out, "Run folder (default: runs/<name>-seed<seed>)");
  sub->add_option("--resume", options->resume, "Continue the run in this folder")->check(CLI::ExistingDirectory);
  sub->add_option("--seed", options->seed, "Seed of the run (default: the scenario's)")->check(seedNumber());
  sub->add_option("--iterations", options->iterations,
                  "Learning iterations N (default: learning.iterations; with --resume: extend the run)")
      ->check(wholeNumberFrom(1, limits::kMaxIterations));
  sub->add_flag("--stop-when-solved", options->stopWhenSolved, "End the run after the first solved trial");
  sub->add_flag("--continue", options->continueRun,
                "If --out already holds this run (same seed and --set), resume it; a finished run ends at "
                "once (what a sweep's jobs do, so that a sweep can be run again)");
  sub->add_flag("--report", options->report,
                "Rewrite DIR/report.html (pilco report) after every trial, to watch the run in a browser");
  return {sub, [options] { return runRun(*options); }};
}

}  // namespace pilco::app
