#pragma once
// The PILCO learning loop (seed, chapter 2 and section 4.1), run in a folder that holds every
// stage's result, so that a run can be inspected, interrupted and resumed:
//
//   J random rollouts; then for i = 1..N:
//     train the dynamics model on all trials so far   (warm start: the previous model)
//     learn the policy on the model                   (warm start: the previous policy)
//     apply the policy to the plant, add the trial
//
// Run folder (README, "Run folders"):
//   run.yaml                 seed, iterations and the scenario file the run started from
//   scenario.yaml            the effective scenario (every default filled in)
//   trial_000.csv ...        every trial's trajectory (trajectory file format)
//   policy_000.yaml          the initial policy; policy_<i>.yaml the policy learned in
//                            iteration i
//   model_<i>.yaml           the dynamics model of iteration i
//   prediction_<i>.csv       the predicted state and cost distribution of policy_<i>
//   learning_<i>.yaml        the optimisation's figures (objective, iterations, status, time)
//   trials.csv               one row per trial (see TrialRecord)
//
// Every stage reads its inputs from the folder and writes its output atomically, the file that
// marks it as done last; a stage that is interrupted leaves nothing. Resuming therefore redoes
// exactly the unfinished stage, from the same inputs, with the same random streams (each trial
// has its own seed derived from the run's seed), and reaches the same result as a run that was
// never interrupted.
#include <atomic>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "pilco/learn/policy_learning.hpp"
#include "pilco/train/gp_training.hpp"
#include "pilco/scenario/scenario.hpp"

namespace pilco {

/// One row of trials.csv. Numbers that do not apply (the predicted cost of a random trial, the
/// training time of trial 0) are NaN and written as empty fields.
struct TrialRecord {
  Index trial = 0;
  Index iteration = 0;   ///< 0 for the random rollouts
  Index dataPoints = 0;  ///< transitions the policy's model was trained on (0 for random trials)
  double predictedCost = 0;
  double realCost = 0;
  double finalCost = 0;
  Index steps = 0;
  bool solved = false;
  double trainSeconds = 0, learnSeconds = 0, rolloutSeconds = 0;
  Index optimiserIterations = 0, evaluations = 0;
};

/// What run.yaml records: how the run was started, what `--resume` continues with.
struct RunRecord {
  std::string scenarioSource;  ///< the scenario file as given to pilco run
  std::uint64_t seed = 1;
  Index iterations = 1;
  bool stopWhenSolved = false;
  std::vector<std::string> overrides;  ///< the --set texts the run started with
};

/// The run.yaml of a run folder. Throws IoError naming the file when it is missing or not one.
RunRecord readRunRecord(const std::filesystem::path& folder);

/// What a run reports while it works (every method may be left as is).
class RunObserver {
 public:
  virtual ~RunObserver() = default;
  /// The run holds its folder (locked, created) and is about to work in it.
  virtual void started(const std::filesystem::path& /*folder*/) {}
  virtual void info(const std::string& /*message*/) {}
  virtual void warning(const std::string& /*message*/) {}
  virtual void trial(const TrialRecord& /*record*/) {}
  virtual void optimisation(const PolicyLearningProgress& /*progress*/) {}
  /// The model training's progress; may be called from several threads at once.
  virtual void training(const TrainingProgress& /*progress*/) {}
};

/// The stages of one iteration, each of which recovers from numerical failures:
///   Train: a failed training reuses the previous model (in iteration 1: the untrained model
///          at train.m's start hyper-parameters);
///   Learn: a failed policy search keeps the previous policy;
///   Prediction: a failed prediction leaves no prediction file;
///   Apply: a rollout that fails at step t keeps its first t steps (not solved);
///   TrialOutcome: a trial whose costs cannot be computed is recorded with NaN costs, not solved.
/// Each recovery is reported through RunObserver::warning and recorded in the folder's files,
/// so a resumed run reaches the same files.
enum class RunStage { Train, Learn, Prediction, Apply, TrialOutcome };

/// Called inside each stage's computation (Apply: before every control step, with the step;
/// the other stages with step 0). It may throw NumericalError to make the stage fail there,
/// as tests of the recoveries do.
using StageProbe = std::function<void(RunStage stage, Index iteration, Index step)>;

struct RunOptions {
  std::filesystem::path directory;
  std::uint64_t seed = 1;
  /// N (0: the scenario's learning.iterations; on resume: the run's)
  Index iterations = 0;
  bool stopWhenSolved = false;     ///< end the run after the first solved trial
  const std::atomic<bool>* stop = nullptr;  ///< set (e.g. by SIGINT) to stop after saving
  RunObserver* observer = nullptr;
  StageProbe probe;  ///< optional
};

/// WaitingForTrial: an external system's trial is to be applied and recorded by hand
/// (RunSummary::waitingFor names the file to drop into the folder; then resume).
enum class RunStatus { Completed, Solved, Interrupted, WaitingForTrial };

struct RunSummary {
  RunStatus status = RunStatus::Completed;
  std::string waitingFor;  ///< WaitingForTrial: what to apply and where to record it
  std::vector<TrialRecord> trials;
  std::optional<Index> firstSolved;  ///< the first solved trial, if any
  double seconds = 0;                ///< of this invocation
};

/// Starts a run of `scenario` in options.directory, which must not hold a run already.
RunSummary startRun(const Scenario& scenario, const std::string& scenarioSource,
                    const RunOptions& options);

/// Continues the run in options.directory (its seed and scenario come from the folder;
/// options.iterations, when larger than 0, replaces the run's number of iterations).
RunSummary resumeRun(RunOptions options);

/// The initial policy of a run with seed `seed` (policy_000.yaml).
std::unique_ptr<Policy> initialPolicy(const Scenario& scenario, std::uint64_t seed);

/// The first random stream of iteration i's fresh start policies (PolicySearchRequest).
std::uint64_t freshStartStream(Index iteration);

/// The seed of trial k of a run with seed `seed`.
std::uint64_t trialSeed(std::uint64_t seed, Index trial);

/// The columns of trials.csv, in order.
std::vector<std::string> trialsColumns();

/// The file names of a run folder.
std::string trialFileName(Index trial);
/// Whether `name` is a trial file's name (trial_ and three or more digits, .csv).
bool isTrialFileName(const std::string& name);
/// The trial number of such a name.
Index trialNumber(const std::string& name);
/// Whether a run writes a file of this name into its folder (so no input may have it there).
bool isRunFolderFile(const std::string& name);
std::string stageFileName(const std::string& stage, Index iteration, const std::string& extension);

}  // namespace pilco
