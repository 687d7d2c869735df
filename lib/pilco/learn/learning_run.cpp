#include "pilco/learn/learning_run.hpp"

#include <algorithm>
#include <string_view>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <memory>
#include <sys/wait.h>

#include <yaml-cpp/yaml.h>

#include "pilco/core/counted.hpp"
#include "pilco/core/error.hpp"
#include "pilco/core/shell_quote.hpp"
#include "pilco/io/atomic_file.hpp"
#include "pilco/io/folder_lock.hpp"
#include "pilco/io/io_error.hpp"
#include "pilco/io/model_file.hpp"
#include "pilco/io/number_text.hpp"
#include "pilco/io/policy_file.hpp"
#include "pilco/io/spec.hpp"
#include "pilco/io/trajectory_file.hpp"
#include "pilco/io/yaml_writer.hpp"
#include "pilco/learn/prediction_table.hpp"
#include "pilco/learn/stages.hpp"
#include "pilco/learn/trial_outcome.hpp"
#include "pilco/plant/external_system.hpp"
#include "pilco/scenario/policy_io.hpp"
#include "pilco/scenario/trajectory.hpp"
#include "pilco/train/gp_training.hpp"
#include "pilco/train/model_io.hpp"
#include "pilco/train/training_data.hpp"

namespace pilco {

namespace fs = std::filesystem;

namespace {

using Clock = std::chrono::steady_clock;
double secondsSince(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Random streams of a run, each derived from the run's seed.
constexpr std::uint64_t kInitialPolicyStream = 1;
constexpr std::uint64_t kTrialStreams = 1'000;
constexpr std::uint64_t kModelStreams = 1'000'000'000;
// Fresh start policies of iteration i: streams kFreshStartStreams + 1000 i + k.
constexpr std::uint64_t kFreshStartStreams = 2'000'000'000;

std::uint64_t derivedSeed(std::uint64_t seed, std::uint64_t stream) {
  Rng rng = streamRng(seed, stream);
  return rng.engine()();
}

const char* const kTrialColumns[] = {"trial",         "iteration",     "data_points",
                                     "predicted_cost", "real_cost",     "final_cost",
                                     "steps",          "solved",        "train_seconds",
                                     "learn_seconds",  "rollout_seconds", "optimiser_iterations",
                                     "evaluations"};

std::string formatTrials(const std::vector<TrialRecord>& records) {
  TrajectoryTable table;
  table.comments = {"pilco run: one row per trial; empty fields do not apply"};
  table.columns.assign(std::begin(kTrialColumns), std::end(kTrialColumns));
  table.values.resize(static_cast<Index>(records.size()), static_cast<Index>(table.columns.size()));
  for (std::size_t k = 0; k < records.size(); ++k) {
    const TrialRecord& r = records[k];
    table.values.row(static_cast<Index>(k)) << static_cast<double>(r.trial), static_cast<double>(r.iteration),
        static_cast<double>(r.dataPoints), r.predictedCost, r.realCost, r.finalCost, static_cast<double>(r.steps),
        r.solved ? 1.0 : 0.0, r.trainSeconds, r.learnSeconds, r.rolloutSeconds,
        static_cast<double>(r.optimiserIterations), static_cast<double>(r.evaluations);
  }
  return formatCsv(table, MissingValues::Empty);
}

std::vector<TrialRecord> parseTrials(const std::string& text, const std::string& source) {
  TrajectoryTable table;
  try {
    table = parseCsv(text, source, MissingValues::Empty);
  } catch (const InvalidArgument& e) {
    throw IoError(e.what());  // a damaged run folder, not a bad argument
  }
  if (!std::equal(table.columns.begin(), table.columns.end(), std::begin(kTrialColumns), std::end(kTrialColumns)))
    throw IoError(source + ": the columns are not those of a trials table (" + spec::joinNames(table.columns) + ")");
  std::vector<TrialRecord> records;
  for (Index k = 0; k < table.values.rows(); ++k) {
    const auto f = table.values.row(k);
    TrialRecord r;
    r.trial = static_cast<Index>(f(0));
    r.iteration = static_cast<Index>(f(1));
    r.dataPoints = static_cast<Index>(f(2));
    r.predictedCost = f(3);
    r.realCost = f(4);
    r.finalCost = f(5);
    r.steps = static_cast<Index>(f(6));
    r.solved = f(7) != 0;
    r.trainSeconds = f(8);
    r.learnSeconds = f(9);
    r.rolloutSeconds = f(10);
    r.optimiserIterations = static_cast<Index>(f(11));
    r.evaluations = static_cast<Index>(f(12));
    if (r.trial != static_cast<Index>(records.size()))
      throw IoError(source + ": row " + std::to_string(k + 1) + ": trial " + formatShortest(f(0)) +
                    " out of order (expected " + std::to_string(records.size()) + ")");
    records.push_back(r);
  }
  return records;
}

/// Every search's progress per iteration (optimisation_<i>.csv): the seed's figure 4.5.
TrajectoryTable optimisationTrace(const PolicySearchOutcome& search) {
  TrajectoryTable t;
  t.columns = {"search", "kept", "iteration", "evaluations", "J", "best_J", "seconds"};
  std::string starts = "search: ";
  Index rows = 0;
  for (std::size_t k = 0; k < search.traces.size(); ++k) {
    starts += (k > 0 ? ", " : "") + std::to_string(k + 1) + " from the " + search.traces[k].start + " policy";
    rows += static_cast<Index>(search.traces[k].points.size());
  }
  t.comments = {"pilco run: the policy searches of one iteration, one row per optimiser iteration", starts,
                "kept: 1 for the search whose policy was kept"};
  // The kept search is the last one run from the kept start (a restart can reuse a start).
  std::size_t kept = search.traces.size();
  for (std::size_t k = 0; k < search.traces.size(); ++k)
    if (search.traces[k].start == search.start) kept = k;
  t.values.resize(rows, static_cast<Index>(t.columns.size()));
  Index row = 0;
  for (std::size_t k = 0; k < search.traces.size(); ++k) {
    for (const PolicyLearningProgress& p : search.traces[k].points) {
      t.values.row(row++) << static_cast<double>(k + 1), k == kept ? 1.0 : 0.0, static_cast<double>(p.iteration),
          static_cast<double>(p.evaluations), p.value, p.bestValue, p.seconds;
    }
  }
  return t;
}

/// The figures of one policy optimisation, kept beside the policy (learning_<i>.yaml).
struct LearningFigures {
  std::string start = "previous";  ///< where the kept search started
  std::vector<SearchStart> otherStarts;  ///< the searches that were not kept
  Index dataPoints = 0;
  double trainSeconds = 0;
  double initialCost = 0, predictedCost = 0;
  Index iterations = 0, evaluations = 0, failedEvaluations = 0;
  Index gradientEvaluations = 0;  ///< of the evaluations, those with dJ/dp
  Index limitedSteps = 0;  ///< trial points refused for lying beyond max_step
  Index predictedRejections = 0;  ///< trial points refused as predicted to raise J
  std::string status;
  double seconds = 0;
};

std::string formatFigures(const LearningFigures& f) {
  YamlWriter w;
  w.comment("pilco policy optimisation of one iteration").beginMap();
  w.integer("data_points", f.dataPoints).number("train_seconds", f.trainSeconds);
  w.number("initial_cost", f.initialCost).number("predicted_cost", f.predictedCost);
  w.integer("iterations", f.iterations).integer("evaluations", f.evaluations);
  w.integer("gradient_evaluations", f.gradientEvaluations);
  w.integer("failed_evaluations", f.failedEvaluations).integer("limited_steps", f.limitedSteps);
  w.integer("predicted_rejections", f.predictedRejections);
  w.text("status", f.status).number("seconds", f.seconds).text("start", f.start);
  if (!f.otherStarts.empty()) {
    w.key("other_starts").beginSeq();
    for (const SearchStart& o : f.otherStarts) {
      w.beginMap().text("start", o.start).number("initial_cost", o.initialCost);
      w.number("predicted_cost", o.predictedCost).integer("evaluations", o.evaluations).endMap();
    }
    w.endSeq();
  }
  return w.endMap().str();
}

LearningFigures readFigures(const fs::path& path) {
  try {
    const YAML::Node n = YAML::Load(readFile(path));
    LearningFigures f;
    f.dataPoints = n["data_points"].as<Index>();
    f.trainSeconds = n["train_seconds"].as<double>();
    f.initialCost = n["initial_cost"].as<double>();
    f.predictedCost = n["predicted_cost"].as<double>();
    f.iterations = n["iterations"].as<Index>();
    f.evaluations = n["evaluations"].as<Index>();
    f.failedEvaluations = n["failed_evaluations"].as<Index>();
    if (n["gradient_evaluations"]) f.gradientEvaluations = n["gradient_evaluations"].as<Index>();  // older run folders
    if (n["limited_steps"]) f.limitedSteps = n["limited_steps"].as<Index>();  // older run folders
    if (n["predicted_rejections"]) f.predictedRejections = n["predicted_rejections"].as<Index>();  // likewise
    f.status = n["status"].as<std::string>();
    f.seconds = n["seconds"].as<double>();
    return f;
  } catch (const YAML::Exception& e) {
    throw IoError(path.string() + ": not a learning figures file: " + e.what());
  }
}

/// Thrown by the apply stage of an external system when its trial is to be recorded by hand.
struct WaitingForTrial {
  std::string what;
};

class Run {
 public:
  Run(Scenario scenario, RunOptions options)
      : sc_(std::move(scenario)), opt_(std::move(options)),
        obs_(opt_.observer != nullptr ? *opt_.observer : silent_),
        cost_(buildCost(sc_)) {}

  RunSummary execute(std::vector<TrialRecord> records) {
    const auto began = Clock::now();
    records_ = std::move(records);
    RunSummary summary;
    try {
      summary.status = work();
    } catch (const WaitingForTrial& w) {
      summary.status = RunStatus::WaitingForTrial;
      summary.waitingFor = w.what;
    }
    summary.trials = records_;
    summary.firstSolved = firstSolvedByPolicy();
    summary.seconds = secondsSince(began);
    return summary;
  }

 private:
  fs::path file(const std::string& name) const { return opt_.directory / name; }
  void probe(RunStage stage, Index iteration, Index step = 0) const {
    if (opt_.probe) opt_.probe(stage, iteration, step);
  }
  static std::string iterationText(Index i) { return "iteration " + std::to_string(i); }
  /// The stages report through the run's observer.
  StageReport report() const {
    return {[this](const std::string& m) { obs_.info(m); },
            [this](const std::string& m) { obs_.warning(m); },
            [this](const PolicyLearningProgress& p) { obs_.optimisation(p); }};
  }
  bool stopRequested() const { return opt_.stop != nullptr && opt_.stop->load(); }

  RunStatus work() {
    const Index J = sc_.learning.randomRollouts;
    if (!fs::exists(file(stageFileName("policy", 0, "yaml")))) {
      writePolicy(file(stageFileName("policy", 0, "yaml")), sc_, *initialPolicy(sc_, opt_.seed));
    }
    for (Index k = static_cast<Index>(records_.size()); k < J; ++k) {
      if (stopRequested()) return RunStatus::Interrupted;
      addTrial(randomTrial(k));
    }
    if (opt_.stopWhenSolved && firstSolvedByPolicy()) return RunStatus::Solved;
    for (Index i = 1; i <= opt_.iterations; ++i) {
      const Index k = J + i - 1;  // the trial of iteration i
      if (k < static_cast<Index>(records_.size())) continue;
      if (!fs::exists(file(stageFileName("model", i, "yaml")))) {
        if (stopRequested() || !train(i, k)) return RunStatus::Interrupted;
      }
      if (!fs::exists(file(stageFileName("policy", i, "yaml")))) {
        if (stopRequested()) return RunStatus::Interrupted;
        if (!learn(i)) return RunStatus::Interrupted;
      }
      if (stopRequested()) return RunStatus::Interrupted;
      addTrial(policyTrial(i, k));
      if (opt_.stopWhenSolved && records_.back().solved) return RunStatus::Solved;
    }
    return RunStatus::Completed;
  }

  /// The first trial of a learned policy that solved the task (random trials do not count).
  std::optional<Index> firstSolvedByPolicy() const {
    for (const auto& r : records_)
      if (r.solved && r.iteration > 0) return r.trial;
    return std::nullopt;
  }

  void addTrial(const TrialRecord& record) {
    records_.push_back(record);
    writeFileAtomically(file("trials.csv"), formatTrials(records_));
    obs_.trial(record);
  }

  /// Trial k of an external system: the recorded file in incoming/ when it is there; else the
  /// system's command applies the policy (or, for a random trial, the actions pilco drew) and
  /// records it; without a command the run waits for the file (WaitingForTrial).
  ScenarioRollout externalTrial(Index k, Index i, const RolloutRequest& request) {
    const auto& system = dynamic_cast<const ExternalSystem&>(*sc_.dynamics);
    const fs::path incoming = fs::absolute(file("incoming"));
    const fs::path recorded = incoming / trialFileName(k);
    const std::string trialText = "trial " + std::to_string(k);
    std::error_code ec;
    if (!fs::exists(recorded, ec)) {
      fs::create_directories(incoming);
      fs::path actions;
      std::string policyPath;
      if (request.policy) {
        policyPath = fs::absolute(file(stageFileName("policy", i, "yaml"))).string();
      } else {
        actions = incoming / ("actions_" + trialFileName(k).substr(6));
        TrajectoryTable a;
        a.comments = {trialText + ": the random actions to apply, one row per step (" +
                      formatShortest(sc_.simulator.dt) + " s each)"};
        a.columns = {"step", "time"};
        a.columns.insert(a.columns.end(), sc_.controls.begin(), sc_.controls.end());
        const Mat u = randomActions(sc_, request.seed, request.horizon);
        a.values.resize(u.rows(), 2 + u.cols());
        for (Index t = 0; t < u.rows(); ++t) {
          a.values(t, 0) = static_cast<double>(t);
          a.values(t, 1) = static_cast<double>(t) * sc_.simulator.dt;
          a.values.row(t).tail(u.cols()) = u.row(t);
        }
        writeCsv(actions, a);
      }
      const std::string what = (request.policy ? "apply " + policyPath : "apply the actions of " + actions.string()) +
                               " on the system for " + std::to_string(request.horizon) + " steps of " +
                               formatShortest(sc_.simulator.dt) + " s and record " + trialText + " to " + recorded.string();
      if (system.command().empty()) throw WaitingForTrial{what};
      std::string command = system.command();
      const std::pair<std::string, std::string> fields[] = {
          {"{policy}", policyPath.empty() ? std::string() : shellQuoted(policyPath)},
          {"{actions}", actions.empty() ? std::string() : shellQuoted(actions.string())},
          {"{out}", shellQuoted(recorded.string())},
          {"{trial}", std::to_string(k)},
          {"{horizon}", std::to_string(request.horizon)},
          {"{dt}", formatShortest(sc_.simulator.dt)}};
      for (const auto& [key, value] : fields)
        for (std::size_t at = command.find(key); at != std::string::npos; at = command.find(key, at + value.size()))
          command.replace(at, key.size(), value.empty() ? std::string("''") : value);
      obs_.info(trialText + ": " + what + " (" + command + ")");
      const int status = std::system(command.c_str());
      if (status != 0)
        throw IoError(trialText + ": the system's command exited with " +
                      (WIFEXITED(status) ? "code " + std::to_string(WEXITSTATUS(status)) : std::string("a signal")) +
                      ": " + command);
      if (!fs::exists(recorded, ec))
        throw IoError(trialText + ": the system's command wrote no " + recorded.string() + ": " + command);
    }
    return recordedRollout(sc_, readCsv(recorded), recorded.string(), request.horizon);
  }

  /// Runs the rollout of trial k (of iteration i, 0 for random trials), writes its file and
  /// assesses it.
  TrialRecord rolloutTrial(Index k, Index i, std::unique_ptr<Policy> policy, const std::string& source) {
    const auto began = Clock::now();
    RolloutRequest request;
    request.seed = trialSeed(opt_.seed, k);
    request.horizon = sc_.learning.horizon;
    request.policy = std::move(policy);
    request.policySource = source;
    if (opt_.probe) request.beforeStep = [this, i](Index t) { probe(RunStage::Apply, i, t); };
    const ApplyPolicy apply = isExternalSystem(sc_)
                                  ? ApplyPolicy([this, k, i](const RolloutRequest& q) { return externalTrial(k, i, q); })
                                  : scenarioPlant(sc_);
    const std::string trialText = "trial " + std::to_string(k);
    const AppliedTrial applied = applyPolicyStage(request, apply, trialScoring(sc_), report(), trialText + ": ",
                                                  [this, i] { probe(RunStage::TrialOutcome, i); });
    TrajectoryTable table = trajectoryTable(sc_, applied.rollout);
    table.comments.push_back(trialText + " of a pilco run");
    writeCsv(file(trialFileName(k)), table);
    TrialRecord r;
    r.trial = k;
    r.steps = applied.rollout.rollout.steps;
    if (applied.outcome) {
      r.realCost = applied.outcome->realCost;
      r.finalCost = applied.outcome->finalCost;
      r.steps = applied.outcome->steps;
      r.solved = applied.outcome->solved;
    } else {  // recorded without costs
      r.realCost = kNaN;
      r.finalCost = kNaN;
      r.solved = false;
    }
    r.rolloutSeconds = secondsSince(began);
    return r;
  }

  TrialRecord randomTrial(Index k) {
    TrialRecord r = rolloutTrial(k, 0, nullptr, "");
    r.predictedCost = kNaN;
    r.trainSeconds = kNaN;
    r.learnSeconds = kNaN;
    return r;
  }

  TrialRecord policyTrial(Index i, Index k) {
    const std::string name = stageFileName("policy", i, "yaml");
    auto policy = readPolicy(sc_, file(name));
    TrialRecord r = rolloutTrial(k, i, std::move(policy), name);
    const LearningFigures f = readFigures(file(stageFileName("learning", i, "yaml")));
    r.iteration = i;
    r.dataPoints = f.dataPoints;
    r.predictedCost = f.predictedCost;
    r.trainSeconds = f.trainSeconds;
    r.learnSeconds = f.seconds;
    r.optimiserIterations = f.iterations;
    r.evaluations = f.evaluations;
    return r;
  }

  GpModel readModel(Index i) const {
    const fs::path path = file(stageFileName("model", i, "yaml"));
    return gpModelFromFile(sc_, readModelFile(path), path.string());
  }

  /// Trains model i on trials 0..k-1; false when interrupted.
  bool train(Index i, Index k) {
    std::vector<TrajectoryTable> tables;
    std::vector<std::string> sources;
    for (Index t = 0; t < k; ++t) {
      const std::string source = file(trialFileName(t)).string();
      TrajectoryTable table = readCsv(source);
      // A trial file must be the trial trials.csv records: a file cut short or replaced by
      // hand would silently change what the resumed run learns from.
      if (t < static_cast<Index>(records_.size()) && table.values.rows() != records_[static_cast<std::size_t>(t)].steps + 1) {
        throw IoError(source + ": " + counted(table.values.rows(), "row") + ", but trials.csv records " +
                      counted(records_[static_cast<std::size_t>(t)].steps, "step") + " for trial " + std::to_string(t) +
                      " (" + std::to_string(records_[static_cast<std::size_t>(t)].steps + 1) +
                      " rows); the run folder was changed");
      }
      if (table.values.rows() < 2) {
        // A rollout that failed at its first step holds no transition.
        obs_.info(iterationText(i) + ": trial " + std::to_string(t) + " has no transition to train on");
        continue;
      }
      sources.push_back(source);
      tables.push_back(std::move(table));
    }
    const TrainingData data = trainingData(sc_, tables, sources);
    GpTrainingSettings settings = trainingSettings(sc_);
    settings.seed = derivedSeed(opt_.seed, kModelStreams + static_cast<std::uint64_t>(i));
    settings.stop = opt_.stop;
    settings.progress = [this](const TrainingProgress& p) { obs_.training(p); };
    std::optional<GpModel> previous;
    if (i > 1) previous = readModel(i - 1);
    try {
      const GpTrainingResult result =
          trainModelStage(data, settings, previous ? &*previous : nullptr, report(), iterationText(i) + ": ",
                          [&] { probe(RunStage::Train, i); });
      if (result.interrupted) return false;
      writeModelFile(file(stageFileName("model", i, "yaml")), modelFileData(sc_, result));
    } catch (const NumericalError& e) {
      if (previous) {
        // Keep the run going on the last model that worked, trained on less data.
        obs_.warning(iterationText(i) + ": training failed (" + e.what() + "); the previous model is used again");
        writeFileAtomically(file(stageFileName("model", i, "yaml")),
                            readFile(file(stageFileName("model", i - 1, "yaml"))));
      } else {
        obs_.warning(iterationText(i) + ": training failed (" + e.what() +
                     "); the untrained model at train.m's start hyper-parameters is used");
        writeModelFile(file(stageFileName("model", i, "yaml")), modelFileData(sc_, untrainedModel(data)));
      }
    }
    return true;
  }

  /// The model at train.m's start hyper-parameters, for a first training that failed.
  static GpTrainingResult untrainedModel(const TrainingData& data) {
    GpTrainingResult r;
    r.model.hyp = initialHyperParameters(data.inputs, data.targets);
    r.model.inputs = data.inputs;
    r.model.targets = data.targets;
    const Index D = data.inputs.cols();
    for (Index a = 0; a < r.model.hyp.cols(); ++a) {
      OutputTraining o;
      o.signalStd = std::exp(r.model.hyp(D, a));
      o.noiseStd = std::exp(r.model.hyp(D + 1, a));
      o.signalToNoise = o.signalStd / o.noiseStd;
      o.status = OptimiserStatus::TrainingFailed;
      r.outputs.push_back(o);
    }
    return r;
  }

  /// Learns policy i from policy i-1 on model i; false when interrupted.
  bool learn(Index i) {
    const fs::path modelPath = file(stageFileName("model", i, "yaml"));
    const ModelFileData modelData = readModelFile(modelPath);
    const GpModel model = gpModelFromFile(sc_, modelData, modelPath.string());
    const std::string startFile = stageFileName("policy", i - 1, "yaml");
    const auto start = readPolicy(sc_, file(startFile));
    LearningFigures f;
    f.dataPoints = model.inputs.rows();
    f.trainSeconds = modelData.training_seconds;
    try {
      probe(RunStage::Learn, i);
      const GpPredictor dynamics(model, GpKind::Sparse);
      const PolicyEvaluationProblem problem = evaluationProblem(sc_, dynamics, *cost_);
      return optimise(i, dynamics, problem, *start, f);
    } catch (const NumericalError& e) {
      obs_.warning(iterationText(i) + ": the policy search failed (" + e.what() + "); the previous policy is kept");
      f.initialCost = kNaN;
      f.predictedCost = kNaN;
      f.status = statusText(OptimiserStatus::Failed);
      writeFileAtomically(file(stageFileName("learning", i, "yaml")), formatFigures(f));
      writePolicy(file(stageFileName("policy", i, "yaml")), sc_, *start);
      return true;
    }
  }

  /// The policy search of iteration i from `start`, its prediction and its files; false when
  /// interrupted.
  bool optimise(Index i, const GpPredictor& dynamics, const PolicyEvaluationProblem& problem,
                const Policy& start, LearningFigures& f) {
    PolicyLearningSettings settings = policyLearningSettings(sc_);
    settings.stop = opt_.stop;
    Index failures = 0;
    settings.onFailure = [&](const std::string& message) {
      if (++failures <= 3)
        obs_.warning(iterationText(i) + ": evaluation failed, step cut back: " + message);
    };
    PolicySearchRequest request = policySearchRequest(sc_);
    // Fresh starts look for a better basin while the task is unsolved; once a learned policy
    // has solved it, the previous policy is the start worth refining.
    if (sc_.learning.optimiser.freshStartsUntilSolved && firstSolvedByPolicy()) request.freshStarts = 0;
    request.previous = &start;
    request.seed = opt_.seed;
    request.firstFreshStream = freshStartStream(i);
    std::unique_ptr<Policy> initial;
    if (i > 1) {
      const std::string initialName = stageFileName("policy", 0, "yaml");
      initial = readPolicy(sc_, file(initialName));
      request.fallback = initial.get();
    }
    PolicySearchOutcome search =
        policySearchStage(problem, request, std::move(settings), report(), iterationText(i) + ": ");
    if (search.interrupted) return false;
    f.start = search.start;
    f.otherStarts = std::move(search.otherStarts);
    const PolicyLearningResult& r = search.result;
    writeCsv(file(stageFileName("optimisation", i, "csv")), optimisationTrace(search));

    try {
      probe(RunStage::Prediction, i);
      const Trajectory prediction =
          predictTrajectory(problem.startMeans.col(0), problem.startCovariance, problem.layout,
                            dynamics, *r.policy, *cost_, problem.horizon);
      writeCsv(file(stageFileName("prediction", i, "csv")), predictionTable(sc_, prediction));
    } catch (const Error& e) {
      // A diagnostic output: whatever stops it must not end the run.
      obs_.warning(iterationText(i) + ": the prediction failed (" + e.what() + "); no prediction file");
    }
    f.initialCost = r.initialValue;
    f.predictedCost = r.value;
    f.iterations = r.iterations;
    f.evaluations = r.evaluations;
    f.failedEvaluations = r.failedEvaluations;
    f.gradientEvaluations = r.gradientEvaluations;
    f.limitedSteps = r.limitedSteps;
    f.predictedRejections = r.predictedRejections;
    f.status = statusText(r.status);
    f.seconds = r.seconds;
    writeFileAtomically(file(stageFileName("learning", i, "yaml")), formatFigures(f));
    // Last: the policy file marks the stage as done.
    writePolicy(file(stageFileName("policy", i, "yaml")), sc_, *r.policy);
    return true;
  }

  Scenario sc_;
  RunOptions opt_;
  RunObserver silent_;
  RunObserver& obs_;
  std::shared_ptr<const Cost> cost_;
  std::vector<TrialRecord> records_;
};

std::string formatRunRecord(const RunRecord& r) {
  YamlWriter w;
  w.comment("pilco run: what `pilco run --resume` continues with").beginMap();
  w.text("scenario", r.scenarioSource).unsignedInteger("seed", r.seed);
  w.integer("iterations", r.iterations).boolean("stop_when_solved", r.stopWhenSolved);
  w.key("overrides").beginSeq(true);
  for (const auto& o : r.overrides) w.text(o);
  w.endSeq();
  return w.endMap().str();
}

RunRecord readRunYaml(const fs::path& path) {
  try {
    const YAML::Node n = YAML::Load(readFile(path));
    RunRecord r;
    r.scenarioSource = n["scenario"].as<std::string>();
    r.seed = n["seed"].as<std::uint64_t>();
    r.iterations = n["iterations"].as<Index>();
    r.stopWhenSolved = n["stop_when_solved"].as<bool>();
    if (n["overrides"])  // absent in folders of earlier versions
      for (const auto& o : n["overrides"]) r.overrides.push_back(o.as<std::string>());
    return r;
  } catch (const YAML::Exception& e) {
    throw IoError(path.string() + ": not a pilco run file: " + e.what());
  }
}

}  // namespace

RunRecord readRunRecord(const fs::path& folder) { return readRunYaml(folder / "run.yaml"); }

std::unique_ptr<Policy> initialPolicy(const Scenario& scenario, std::uint64_t seed) {
  Rng rng = streamRng(seed, kInitialPolicyStream);
  return buildInitialPolicy(scenario, rng);
}

std::vector<std::string> trialsColumns() { return {std::begin(kTrialColumns), std::end(kTrialColumns)}; }

std::uint64_t freshStartStream(Index iteration) {
  return kFreshStartStreams + 1000 * static_cast<std::uint64_t>(iteration);
}

std::uint64_t trialSeed(std::uint64_t seed, Index trial) {
  return derivedSeed(seed, kTrialStreams + static_cast<std::uint64_t>(trial));
}

std::string trialFileName(Index trial) {
  char name[32];
  std::snprintf(name, sizeof name, "trial_%03lld.csv", static_cast<long long>(trial));
  return name;
}

bool isTrialFileName(const std::string& name) {
  constexpr std::string_view kPrefix = "trial_", kSuffix = ".csv";
  if (name.size() < kPrefix.size() + 3 + kSuffix.size() || !name.starts_with(kPrefix) || !name.ends_with(kSuffix)) {
    return false;
  }
  const std::string_view digits = std::string_view(name).substr(kPrefix.size(), name.size() - kPrefix.size() - kSuffix.size());
  return digits.size() <= 9 && std::all_of(digits.begin(), digits.end(), [](char c) { return c >= '0' && c <= '9'; });
}

bool isRunFolderFile(const std::string& name) {
  if (name == "scenario.yaml" || name == "run.yaml" || name == "trials.csv" || name == "run.log" ||
      name == "report.html")
    return true;
  for (std::string_view stage : {"trial_", "model_", "policy_", "learning_", "prediction_", "optimisation_"}) {
    if (name.starts_with(stage)) return true;
  }
  return false;
}

Index trialNumber(const std::string& name) { return std::stoll(name.substr(6, name.size() - 10)); }

std::string stageFileName(const std::string& stage, Index iteration, const std::string& extension) {
  char number[16];
  std::snprintf(number, sizeof number, "%03lld", static_cast<long long>(iteration));
  return stage + "_" + number + "." + extension;
}

RunSummary startRun(const Scenario& scenario, const std::string& scenarioSource,
                    const RunOptions& options) {
  const fs::path& dir = options.directory;
  RunOptions opt = options;
  if (opt.iterations == 0) opt.iterations = scenario.learning.iterations;
  if (opt.iterations < 1) throw InvalidArgument("a run needs at least one iteration");
  // Held for the whole run, taken before anything is read or written in the folder.
  const FolderLock lock(dir);
  if (fs::exists(dir / "run.yaml"))
    throw InvalidArgument(dir.string() + " already holds a run; continue it with `pilco run --resume " +
                          dir.string() + "` or choose another --out");
  if (opt.observer != nullptr) opt.observer->started(dir);
  // The folder's scenario is what the run used, its seed included.
  Scenario used = scenario;
  used.seed = opt.seed;
  used.effective = YAML::Clone(scenario.effective);  // a YAML::Node copy would share the original
  used.effective["seed"] = std::to_string(opt.seed);
  writeFileAtomically(dir / "scenario.yaml", effectiveYaml(used));
  // Written last: a folder with run.yaml is a run that can be resumed.
  writeFileAtomically(dir / "run.yaml",
                      formatRunRecord({scenarioSource, opt.seed, opt.iterations, opt.stopWhenSolved, scenario.overrides}));
  Scenario sc = loadScenario(dir / "scenario.yaml");  // what a resumed run will see
  sc.seed = opt.seed;
  return Run(std::move(sc), opt).execute({});
}

RunSummary resumeRun(RunOptions options) {
  const fs::path& dir = options.directory;
  if (!fs::exists(dir / "run.yaml"))
    throw IoError(dir.string() + " is not a pilco run folder (it has no run.yaml)");
  const FolderLock lock(dir);
  if (options.observer != nullptr) options.observer->started(dir);
  RunRecord run = readRunRecord(dir);
  if (options.iterations > 0 && options.iterations != run.iterations) {
    run.iterations = options.iterations;
    writeFileAtomically(dir / "run.yaml", formatRunRecord(run));
  }
  options.seed = run.seed;
  options.iterations = run.iterations;
  options.stopWhenSolved = run.stopWhenSolved;
  Scenario sc = loadScenario(dir / "scenario.yaml");
  sc.seed = run.seed;
  std::vector<TrialRecord> records;
  if (fs::exists(dir / "trials.csv"))
    records = parseTrials(readFile(dir / "trials.csv"), (dir / "trials.csv").string());
  return Run(std::move(sc), std::move(options)).execute(std::move(records));
}

}  // namespace pilco
