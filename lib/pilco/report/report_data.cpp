#include "pilco/report/report_data.hpp"

#include <algorithm>
#include <map>
#include <optional>

#include <yaml-cpp/yaml.h>

#include "pilco/core/error.hpp"
#include "pilco/io/json_writer.hpp"
#include "pilco/io/model_file.hpp"
#include "pilco/io/number_text.hpp"
#include "pilco/io/trajectory_file.hpp"
#include "pilco/learn/learning_run.hpp"
#include "pilco/scenario/scenario.hpp"
#include "pilco/sweep/run_statistics.hpp"
#include "pilco/train/model_io.hpp"
#include "pilco/train/one_step.hpp"
#include "pilco/train/training_data.hpp"

namespace pilco {

namespace fs = std::filesystem;

namespace {

enum class FolderKind { Run, Evaluate };

FolderKind folderKind(const fs::path& dir) {
  std::error_code ec;
  if (!fs::exists(dir, ec)) throw InvalidArgument(dir.string() + ": no such folder");
  if (!fs::is_directory(dir, ec)) throw InvalidArgument(dir.string() + ": not a folder");
  if (fs::exists(dir / "run.yaml", ec)) return FolderKind::Run;
  if (fs::exists(dir / "summary.yaml", ec)) return FolderKind::Evaluate;
  throw InvalidArgument(dir.string() +
                        ": neither a run folder (no run.yaml) nor a pilco evaluate output folder (no summary.yaml)");
}

void writeTable(JsonWriter& w, const TrajectoryTable& t) {
  w.beginObject().key("columns").strings(t.columns).key("rows").beginArray();
  for (Index r = 0; r < t.values.rows(); ++r) w.numbers(t.values.row(r).transpose());
  w.endArray().endObject();
}

/// A YAML block as JSON: numbers where the scalar is a decimal number, text otherwise.
void writeYaml(JsonWriter& w, const YAML::Node& node) {
  if (node.IsMap()) {
    w.beginObject();
    for (const auto& entry : node) {
      w.key(entry.first.as<std::string>());
      writeYaml(w, entry.second);
    }
    w.endObject();
  } else if (node.IsSequence()) {
    w.beginArray();
    for (const auto& item : node) writeYaml(w, item);
    w.endArray();
  } else if (node.IsScalar()) {
    const std::string text = node.Scalar();
    const ParsedNumber n = parseNumber(text);
    if (n.status == NumberStatus::ok) {
      w.number(n.value);
    } else {
      w.string(text);
    }
  } else {
    w.null();
  }
}

void writeScenario(JsonWriter& w, const Scenario& sc) {
  w.key("scenario").beginObject();
  w.key("name").string(sc.name);
  w.key("plant");
  writeYaml(w, sc.effective["plant"]);
  w.key("plant_type").string(sc.plantType);
  w.key("dt").number(sc.simulator.dt);
  w.key("horizon").integer(sc.learning.horizon);
  w.key("state").strings(sc.predicted);
  w.key("angles").strings(sc.angles);
  w.key("controls").strings(sc.controls);
  w.key("max_control").numbers(sc.maxControl);
  w.key("random_rollouts").integer(sc.learning.randomRollouts);
  w.key("iterations").integer(sc.learning.iterations);
  w.endObject();
}

TrajectoryTable readTable(const fs::path& path, MissingValues missing = MissingValues::Rejected) {
  return readCsv(path, missing);
}

std::optional<TrajectoryTable> readIfThere(const fs::path& path) {
  std::error_code ec;
  if (!fs::exists(path, ec)) return std::nullopt;
  return readTable(path);
}


/// The trial numbers of the trial files in `dir`, in order.
std::vector<Index> trialFiles(const fs::path& dir) {
  std::vector<Index> trials;
  for (const auto& entry : fs::directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    if (isTrialFileName(name)) trials.push_back(trialNumber(name));
  }
  std::sort(trials.begin(), trials.end());
  return trials;
}

void writeTrajectories(JsonWriter& w, const fs::path& dir, const std::vector<Index>& trials) {
  w.key("trajectories").beginArray();
  for (const Index k : trials) {
    w.beginObject().key("trial").integer(k).key("table");
    writeTable(w, readTable(dir / trialFileName(k)));
    w.endObject();
  }
  w.endArray();
}

/// Model i's one-step errors on the trial it was not trained on (the trial of policy i).
void writeModelError(JsonWriter& w, const Scenario& sc, const fs::path& modelPath, const fs::path& trialPath,
                     Index iteration, Index trial) {
  const GpModel model = gpModelFromFile(sc, readModelFile(modelPath), modelPath.string());
  const TrainingData data = trainingData(sc, readTable(trialPath), trialPath.string());
  if (data.inputs.rows() == 0) return;
  const auto errors = oneStepErrors(predictOneStep(model, data.inputs), data.targets);
  Vec rmse(static_cast<Index>(errors.size())), spread(rmse.size()), z(rmse.size()), nlpd(rmse.size());
  for (std::size_t a = 0; a < errors.size(); ++a) {
    const auto i = static_cast<Index>(a);
    rmse(i) = errors[a].rmse;
    spread(i) = errors[a].targetStd;
    z(i) = errors[a].meanStandardised;
    nlpd(i) = errors[a].nlpd;
  }
  w.beginObject().key("iteration").integer(iteration).key("trial").integer(trial);
  w.key("transitions").integer(data.inputs.rows()).key("variables").strings(sc.predicted);
  w.key("rmse").numbers(rmse).key("target_std").numbers(spread).key("mean_z").numbers(z).key("nlpd").numbers(nlpd);
  w.endObject();
}

void gatherRun(JsonWriter& w, const fs::path& dir, const Scenario& sc) {
  std::vector<std::string> notes;
  const fs::path trialsPath = dir / "trials.csv";
  std::optional<TrajectoryTable> trials;
  std::error_code ec;
  if (fs::exists(trialsPath, ec)) trials = readTable(trialsPath, MissingValues::Empty);
  std::vector<Index> trialNumbers;       // the finished trials, as trials.csv lists them
  std::map<Index, Index> trialOfIteration;  // policy iteration -> its trial
  if (trials) {
    const Index trialColumn = requireColumn(*trials, "trial", trialsPath.string());
    const Index iterationColumn = requireColumn(*trials, "iteration", trialsPath.string());
    for (Index r = 0; r < trials->values.rows(); ++r) {
      const auto k = static_cast<Index>(trials->values(r, trialColumn));
      if (!fs::exists(dir / trialFileName(k), ec))
        throw InvalidArgument(trialsPath.string() + " lists trial " + std::to_string(k) + " but " +
                              (dir / trialFileName(k)).string() + " is missing");
      trialNumbers.push_back(k);
      const auto i = static_cast<Index>(trials->values(r, iterationColumn));
      if (i > 0) trialOfIteration[i] = k;
    }
  }
  const Index iterationsDone = trialOfIteration.empty() ? 0 : trialOfIteration.rbegin()->first;
  const Index iterations = sc.learning.iterations;
  const bool complete = iterationsDone >= iterations;
  if (!trials) notes.push_back("no trial has finished yet");
  else if (!complete)
    notes.push_back("unfinished run: " + std::to_string(iterationsDone) + " of " + std::to_string(iterations) +
                    " iterations have a trial");

  w.key("complete").boolean(complete);
  w.key("trials");
  if (trials) {
    writeTable(w, *trials);
  } else {
    w.null();
  }
  writeTrajectories(w, dir, trialNumbers);

  // Iterations whose files exist, including one still working (its prediction without a trial).
  w.key("predictions").beginArray();
  for (Index i = 1; i <= iterations; ++i) {
    const auto table = readIfThere(dir / stageFileName("prediction", i, "csv"));
    if (!table) continue;
    const auto it = trialOfIteration.find(i);
    w.beginObject().key("iteration").integer(i).key("trial");
    if (it != trialOfIteration.end()) {
      w.integer(it->second);
    } else {
      w.null();
    }
    w.key("table");
    writeTable(w, *table);
    w.endObject();
  }
  w.endArray();
  w.key("optimisation").beginArray();
  for (Index i = 1; i <= iterations; ++i) {
    const auto table = readIfThere(dir / stageFileName("optimisation", i, "csv"));
    if (!table) continue;
    w.beginObject().key("iteration").integer(i).key("table");
    writeTable(w, *table);
    w.endObject();
  }
  w.endArray();
  w.key("model_errors").beginArray();
  for (const auto& [i, k] : trialOfIteration) {
    const fs::path model = dir / stageFileName("model", i, "yaml");
    if (!fs::exists(model, ec)) continue;
    writeModelError(w, sc, model, dir / trialFileName(k), i, k);
  }
  w.endArray();
  w.key("notes").strings(notes);
}

void gatherEvaluate(JsonWriter& w, const fs::path& dir) {
  const fs::path predictionPath = dir / "prediction.csv";
  std::error_code ec;
  if (!fs::exists(predictionPath, ec))
    throw InvalidArgument(dir.string() + ": an evaluate output folder without prediction.csv");
  const std::vector<Index> trials = trialFiles(dir);
  w.key("complete").boolean(true);
  w.key("trials").null();
  writeTrajectories(w, dir, trials);
  w.key("predictions").beginArray();
  w.beginObject().key("iteration").integer(0).key("trial");
  if (trials.empty()) {
    w.null();
  } else {
    w.integer(trials.front());
  }
  w.key("table");
  writeTable(w, readTable(predictionPath));
  w.endObject().endArray();
  w.key("optimisation").beginArray().endArray();
  w.key("model_errors").beginArray().endArray();
  w.key("notes").strings(trials.empty() ? std::vector<std::string>{"no real rollouts (pilco evaluate --rollouts 0)"}
                                        : std::vector<std::string>{});
}

}  // namespace

void checkReportFolder(const fs::path& folder) { (void)folderKind(folder); }

std::string summaryData(const std::vector<fs::path>& runFolders) {
  std::vector<RunOutcome> runs;
  std::vector<std::vector<double>> realCosts;  // per run, per trial
  for (const fs::path& folder : runFolders) {
    runs.push_back(readRunOutcome(folder));
    std::vector<double> costs;
    const fs::path trialsPath = folder / "trials.csv";
    std::error_code ec;
    if (fs::exists(trialsPath, ec)) {
      const TrajectoryTable t = readTable(trialsPath, MissingValues::Empty);
      const Index real = requireColumn(t, "real_cost", trialsPath.string());
      for (Index r = 0; r < t.values.rows(); ++r) costs.push_back(t.values(r, real));
    }
    realCosts.push_back(std::move(costs));
  }
  const std::vector<ConfigurationSummary> summaries = summarise(runs);
  JsonWriter w;
  w.beginObject().key("format").string("pilco-report-1").key("kind").string("summary");
  w.key("configurations").beginArray();
  for (const ConfigurationSummary& s : summaries) {
    w.beginObject().key("name").string(s.configuration).key("runs").integer(s.runs);
    w.key("counted").integer(s.counted).key("solved").integer(s.solved);
    w.key("success_rate").number(s.successRate).key("success_low").number(s.successLow);
    w.key("success_high").number(s.successHigh);
    w.key("first_solved_median").number(s.firstSolved.median);
    TrajectoryTable curve;
    curve.columns = {"trial", "runs", "median", "q1", "q3"};
    std::size_t longest = 0;
    for (std::size_t k = 0; k < runs.size(); ++k)
      if (runs[k].configuration == s.configuration) longest = std::max(longest, realCosts[k].size());
    curve.values.resize(static_cast<Index>(longest), 5);
    for (std::size_t trial = 0; trial < longest; ++trial) {
      std::vector<double> values;
      for (std::size_t k = 0; k < runs.size(); ++k)
        if (runs[k].configuration == s.configuration && trial < realCosts[k].size())
          values.push_back(realCosts[k][trial]);
      const Spread spread = spreadOf(values);
      curve.values.row(static_cast<Index>(trial)) << static_cast<double>(trial), static_cast<double>(values.size()),
          spread.median, spread.lower, spread.upper;
    }
    w.key("curve");
    writeTable(w, curve);
    w.endObject();
  }
  w.endArray().endObject();
  return w.str();
}

std::string reportData(const ReportSource& source) {
  const fs::path& dir = source.folder;
  const FolderKind kind = folderKind(dir);
  fs::path scenarioPath = source.scenario.empty() ? dir / "scenario.yaml" : source.scenario;
  std::error_code ec;
  if (!fs::exists(scenarioPath, ec))
    throw InvalidArgument(scenarioPath.string() + " is missing" +
                          (kind == FolderKind::Evaluate ? std::string("; give the evaluated scenario with --scenario")
                                                        : std::string()));
  const Scenario sc = loadScenario(scenarioPath);
  JsonWriter w;
  w.beginObject().key("format").string("pilco-report-1");
  w.key("kind").string(kind == FolderKind::Run ? "run" : "evaluate");
  w.key("folder").string(dir.filename().empty() ? dir.parent_path().filename().string() : dir.filename().string());
  writeScenario(w, sc);
  if (kind == FolderKind::Run) {
    gatherRun(w, dir, sc);
  } else {
    gatherEvaluate(w, dir);
  }
  w.endObject();
  return w.str();
}

}  // namespace pilco
