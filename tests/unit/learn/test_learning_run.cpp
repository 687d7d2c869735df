// The learning loop in a run folder: its files, the per-trial table, interruption and resume
// (the same result as an uninterrupted run), and the checks of run folders.
#include <catch2/catch.hpp>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "pilco/core/error.hpp"
#include "pilco/io/atomic_file.hpp"
#include "pilco/io/io_error.hpp"
#include "pilco/io/model_file.hpp"
#include "pilco/io/trajectory_file.hpp"
#include "pilco/learn/learning_run.hpp"
#include "pilco/scenario/scenario.hpp"

using namespace pilco;
namespace fs = std::filesystem;

namespace {

const std::string kRoot = std::string(PILCO_REFERENCE_DIR) + "/../../..";

/// The pendulum config as a document, made small: 15 steps, 8 basis functions, and one policy
/// search per iteration (the config's fresh starts removed; tests that want them add their own).
YAML::Node smallPendulumDocument() {
  YAML::Node n = YAML::Load(readFile(kRoot + "/configs/pendulum.yaml"));
  n["learning"]["horizon"] = 15;
  n["policy"]["basis_functions"] = 8;
  n["learning"]["optimiser"].remove("fresh_starts");
  n["learning"]["optimiser"].remove("fresh_starts_until_solved");
  return n;
}

Scenario scenarioOf(const YAML::Node& n, const std::string& name) {
  YAML::Emitter e;
  e << n;
  return parseScenario(e.c_str(), name);
}

/// The small pendulum with 2 iterations of 10 optimiser iterations each.
Scenario smallPendulum(Index freshStarts = 0) {
  YAML::Node n = smallPendulumDocument();
  n["learning"]["iterations"] = 2;
  n["learning"]["optimiser"]["max_iterations"] = 10;
  if (freshStarts > 0) n["learning"]["optimiser"]["fresh_starts"] = freshStarts;
  return scenarioOf(n, "small_pendulum.yaml");
}

fs::path freshDir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("pilco_test_run_" + name);
  fs::remove_all(dir);
  return dir;
}

/// Stops the run at a chosen point (as Ctrl-C does) and records what it was told.
class Interrupter final : public RunObserver {
 public:
  std::atomic<bool> stop{false};
  std::string stopAtInfo;      ///< stop when an info message contains this
  Index stopAtIteration = -1;  ///< or at this optimiser iteration of the second optimisation
  std::vector<TrialRecord> trials;
  int optimisations = 0;
  void info(const std::string& m) override {
    if (!stopAtInfo.empty() && m.find(stopAtInfo) != std::string::npos) stop = true;
  }
  void trial(const TrialRecord& r) override { trials.push_back(r); }
  void optimisation(const PolicyLearningProgress& p) override {
    if (p.iteration == 0) ++optimisations;
    if (optimisations == 2 && p.iteration == stopAtIteration) stop = true;
  }
};

std::string text(const fs::path& p) { return readFile(p); }

/// A file without its comment lines (a trajectory file's comments name the folder).
std::string data(const fs::path& p) {
  std::string out;
  std::istringstream in(readFile(p));
  for (std::string line; std::getline(in, line);)
    if (line.rfind('#', 0) != 0) out += line + "\n";
  return out;
}

}  // namespace

TEST_CASE("run: the folder holds every stage, and the per-trial table describes the trials", "[learn][run]") {
  const Scenario sc = smallPendulum();
  const fs::path dir = freshDir("files");
  RunOptions options;
  options.directory = dir;
  options.seed = 5;
  options.iterations = 2;
  Interrupter observer;
  options.observer = &observer;
  const RunSummary s = startRun(sc, "small_pendulum.yaml", options);
  CHECK(s.status == RunStatus::Completed);
  REQUIRE(s.trials.size() == 3);
  for (const char* f : {"run.yaml", "scenario.yaml", "trials.csv", "trial_000.csv", "trial_001.csv", "trial_002.csv",
                        "policy_000.yaml", "policy_001.yaml", "policy_002.yaml", "model_001.yaml", "model_002.yaml",
                        "prediction_001.csv", "prediction_002.csv", "learning_001.yaml", "learning_002.yaml"})
    CHECK(fs::exists(dir / f));
  CHECK(observer.trials.size() == 3);
  CHECK(s.trials[0].iteration == 0);
  CHECK(std::isnan(s.trials[0].predictedCost));
  CHECK(s.trials[1].dataPoints == 15);
  CHECK(s.trials[2].dataPoints == 30);
  for (std::size_t k = 1; k < 3; ++k) {
    CHECK(s.trials[k].iteration == static_cast<Index>(k));
    CHECK(std::isfinite(s.trials[k].predictedCost));
    CHECK(s.trials[k].realCost > 0);
    CHECK(s.trials[k].realCost <= 15.0);  // 15 steps of a cost in [0, 1]
    CHECK(s.trials[k].optimiserIterations <= 10);
  }
  // The table has one row per trial after its header (and a comment line).
  const std::string table = text(dir / "trials.csv");
  CHECK(std::count(table.begin(), table.end(), '\n') == 5);
  CHECK(table.find("trial,iteration,data_points,predicted_cost,real_cost") != std::string::npos);
  // The same seed gives the same run.
  const fs::path again = freshDir("files_again");
  options.directory = again;
  options.observer = nullptr;
  (void)startRun(sc, "small_pendulum.yaml", options);
  for (const char* f : {"trial_002.csv", "policy_002.yaml", "prediction_002.csv"})
    CHECK(data(dir / f) == data(again / f));
  // A folder that holds a run is not overwritten.
  CHECK_THROWS_AS(startRun(sc, "small_pendulum.yaml", options), InvalidArgument);
  fs::remove_all(dir);
  fs::remove_all(again);
}

TEST_CASE("run: fresh starts search beside the previous policy; the lowest J is kept, reproducibly",
          "[learn][run][multistart]") {
  const Scenario sc = smallPendulum(2);
  RunOptions options;
  options.seed = 3;
  options.iterations = 2;
  const fs::path dir = freshDir("fresh");
  options.directory = dir;
  const RunSummary s = startRun(sc, "small_pendulum.yaml", options);
  REQUIRE(s.status == RunStatus::Completed);
  for (const char* name : {"learning_001.yaml", "learning_002.yaml"}) {
    CAPTURE(name);
    const YAML::Node f = YAML::LoadFile((dir / name).string());
    const std::string start = f["start"].as<std::string>();
    CHECK((start == "previous" || start == "fresh 1" || start == "fresh 2"));
    REQUIRE(f["other_starts"].size() == 2);
    for (const auto& o : f["other_starts"]) {
      CHECK(o["start"].as<std::string>() != start);
      CHECK(f["predicted_cost"].as<double>() <= o["predicted_cost"].as<double>());
    }
  }
  const fs::path again = freshDir("fresh_again");
  options.directory = again;
  (void)startRun(sc, "small_pendulum.yaml", options);
  for (const char* f : {"trial_002.csv", "policy_001.yaml", "policy_002.yaml", "prediction_002.csv"})
    CHECK(data(dir / f) == data(again / f));
  fs::remove_all(dir);
  fs::remove_all(again);
}

TEST_CASE("run: with fresh_starts_until_solved, fresh starts stop once a learned policy has solved the task",
          "[learn][run][multistart]") {
  // A success test every state passes (cost_below 1 for a saturating cost): trial 1 solves
  // the task, so iteration 1 searches from fresh starts too and iteration 2 from the previous
  // policy alone; without the setting, both iterations have their fresh starts.
  for (const bool untilSolved : {true, false}) {
    CAPTURE(untilSolved);
    YAML::Node n = smallPendulumDocument();
    n["learning"]["optimiser"]["max_iterations"] = 10;
    n["learning"]["optimiser"]["fresh_starts"] = 2;
    n["learning"]["optimiser"]["fresh_starts_until_solved"] = untilSolved;
    n["learning"]["success"]["cost_below"] = 1.0;
    const Scenario sc = scenarioOf(n, "small_pendulum.yaml");
    REQUIRE(sc.learning.optimiser.freshStartsUntilSolved == untilSolved);
    RunOptions options;
    options.seed = 3;
    options.iterations = 3;
    const fs::path dir = freshDir(untilSolved ? "until_solved" : "until_solved_off");
    options.directory = dir;
    const RunSummary s = startRun(sc, "small_pendulum.yaml", options);
    REQUIRE(s.status == RunStatus::Completed);
    REQUIRE(s.firstSolved == std::optional<Index>(1));
    CHECK(YAML::LoadFile((dir / "learning_001.yaml").string())["other_starts"].size() == 2);
    for (const char* name : {"learning_002.yaml", "learning_003.yaml"}) {
      CAPTURE(name);
      const YAML::Node f = YAML::LoadFile((dir / name).string());
      if (untilSolved) {
        CHECK(f["start"].as<std::string>() == "previous");
        CHECK(!f["other_starts"]);
      } else {
        CHECK(f["other_starts"].size() == 2);
      }
    }
    fs::remove_all(dir);
  }
}

TEST_CASE("run: a policy search that makes no progress is tried again from a fresh policy",
          "[learn][run][multistart]") {
  // With a tolerance the start meets, every search ends where it began: stuck.
  for (const bool restart : {true, false}) {
    CAPTURE(restart);
    YAML::Node n = smallPendulumDocument();
    n["learning"]["optimiser"]["tolerance"] = 1e9;  // the start already meets it
    n["learning"]["optimiser"]["restart_when_stuck"] = restart;
    const Scenario sc = scenarioOf(n, "stuck_pendulum.yaml");
    struct Infos final : RunObserver {
      std::vector<std::string> messages;
      void info(const std::string& m) override { messages.push_back(m); }
    } observer;
    RunOptions options;
    options.seed = 4;
    options.iterations = 1;
    options.observer = &observer;
    const fs::path dir = freshDir(restart ? "stuck_restart" : "stuck_kept");
    options.directory = dir;
    REQUIRE(startRun(sc, "stuck_pendulum.yaml", options).status == RunStatus::Completed);
    const YAML::Node f = YAML::LoadFile((dir / "learning_001.yaml").string());
    const bool told = std::any_of(observer.messages.begin(), observer.messages.end(), [](const std::string& m) {
      return m.find("made no progress") != std::string::npos;
    });
    CHECK(told == restart);
    if (restart) {
      REQUIRE(f["other_starts"].size() == 1);
      const YAML::Node other = f["other_starts"][0];
      const std::string start = f["start"].as<std::string>();
      CHECK((start == "previous" || start == "fresh 1"));
      CHECK(other["start"].as<std::string>() == (start == "previous" ? "fresh 1" : "previous"));
      // The lower J is kept, and the policy file holds it.
      CHECK(f["predicted_cost"].as<double>() < other["predicted_cost"].as<double>());
    } else {
      CHECK_FALSE(f["other_starts"]);
      CHECK(f["start"].as<std::string>() == "previous");
      CHECK(f["predicted_cost"].as<double>() == f["initial_cost"].as<double>());
    }
    fs::remove_all(dir);
  }
}

TEST_CASE("run: interrupted and resumed, it reaches the same result as an uninterrupted run", "[learn][run]") {
  const Scenario sc = smallPendulum();
  RunOptions options;
  options.seed = 11;
  options.iterations = 2;
  options.directory = freshDir("whole");
  const RunSummary whole = startRun(sc, "small_pendulum.yaml", options);
  REQUIRE(whole.status == RunStatus::Completed);

  // Interrupted inside the second policy optimisation, and inside the second model's training.
  for (const bool inOptimisation : {true, false}) {
    Interrupter observer;
    if (inOptimisation) observer.stopAtIteration = 3;
    else observer.stopAtInfo = "iteration 2: training";
    RunOptions parted = options;
    parted.directory = freshDir(inOptimisation ? "parted_opt" : "parted_train");
    parted.observer = &observer;
    parted.stop = &observer.stop;
    const RunSummary first = startRun(sc, "small_pendulum.yaml", parted);
    CHECK(first.status == RunStatus::Interrupted);
    CHECK(first.trials.size() == 2);
    // Stopped inside the training, the model is not written; inside the optimisation, the
    // model is kept and the policy is not.
    CHECK(fs::exists(parted.directory / "model_002.yaml") == inOptimisation);
    CHECK_FALSE(fs::exists(parted.directory / "policy_002.yaml"));  // the unfinished stage left nothing
    CHECK_FALSE(fs::exists(parted.directory / "learning_002.yaml"));

    RunOptions resume;
    resume.directory = parted.directory;
    const RunSummary second = resumeRun(resume);
    CHECK(second.status == RunStatus::Completed);
    REQUIRE(second.trials.size() == 3);
    for (const char* f : {"trial_000.csv", "trial_001.csv", "trial_002.csv", "policy_001.yaml", "policy_002.yaml",
                          "prediction_002.csv"})
      CHECK(data(parted.directory / f) == data(options.directory / f));
    for (std::size_t k = 0; k < 3; ++k) {
      CHECK(second.trials[k].realCost == whole.trials[k].realCost);
      CHECK(second.trials[k].solved == whole.trials[k].solved);
    }
    CHECK(second.trials[2].predictedCost == whole.trials[2].predictedCost);
    fs::remove_all(parted.directory);
  }

  // A completed run is extended by asking for more iterations.
  RunOptions more;
  more.directory = options.directory;
  more.iterations = 3;
  const RunSummary extended = resumeRun(more);
  CHECK(extended.trials.size() == 4);
  CHECK(YAML::Load(text(options.directory / "run.yaml"))["iterations"].as<int>() == 3);
  fs::remove_all(options.directory);
}

TEST_CASE("run: resuming a folder that is not a run is an error naming it", "[learn][run]") {
  const fs::path dir = freshDir("not_a_run");
  fs::create_directories(dir);
  RunOptions options;
  options.directory = dir;
  CHECK_THROWS_WITH(resumeRun(options), Catch::Contains(dir.string()) && Catch::Contains("run.yaml"));
  writeFileAtomically(dir / "run.yaml", "seed: [1\n");
  CHECK_THROWS_AS(resumeRun(options), IoError);
  fs::remove_all(dir);
}

namespace {

/// Makes chosen stages fail with a NumericalError, as the numbers of a hard scenario can.
void failingStages(RunStage stage, Index iteration, Index step) {
  const bool fail = (stage == RunStage::Train && (iteration == 1 || iteration == 3)) ||
                    (stage == RunStage::Prediction && iteration == 1) ||
                    (stage == RunStage::Learn && iteration == 2) ||
                    (stage == RunStage::TrialOutcome && iteration == 2) ||
                    (stage == RunStage::Apply && iteration == 3 && step == 5);
  if (fail) throw NumericalError("injected failure");
}

class WarningLog final : public RunObserver {
 public:
  std::atomic<bool> stop{false};
  std::string stopAtInfo;
  std::vector<std::string> warnings;
  void info(const std::string& m) override {
    if (!stopAtInfo.empty() && m.find(stopAtInfo) != std::string::npos) stop = true;
  }
  void warning(const std::string& m) override { warnings.push_back(m); }
  bool said(const std::string& text) const {
    return std::any_of(warnings.begin(), warnings.end(),
                       [&](const std::string& w) { return w.find(text) != std::string::npos; });
  }
};

}  // namespace

TEST_CASE("run: a numerical failure in any stage is recovered, reported, and resumes to the same files",
          "[learn][run][recovery]") {
  const Scenario sc = smallPendulum();
  RunOptions options;
  options.seed = 3;
  options.iterations = 3;
  options.directory = freshDir("recovery");
  options.probe = failingStages;
  WarningLog log;
  options.observer = &log;
  const RunSummary s = startRun(sc, "small_pendulum.yaml", options);
  REQUIRE(s.status == RunStatus::Completed);
  REQUIRE(s.trials.size() == 4);
  const fs::path& dir = options.directory;

  // Train, iteration 1 (no previous model): the untrained model at train.m's start.
  CHECK(log.said("iteration 1: training failed (injected failure); the untrained model"));
  CHECK(text(dir / "model_001.yaml").find("Training_Failed") != std::string::npos);
  // Prediction, iteration 1: no prediction file, the policy is still learned.
  CHECK(log.said("iteration 1: the prediction failed"));
  CHECK_FALSE(fs::exists(dir / "prediction_001.csv"));
  CHECK(fs::exists(dir / "policy_001.yaml"));
  // Learn, iteration 2: the previous policy is kept, the figures say so.
  CHECK(log.said("iteration 2: the policy search failed (injected failure); the previous policy is kept"));
  CHECK(data(dir / "policy_002.yaml") == data(dir / "policy_001.yaml"));
  CHECK(YAML::Load(text(dir / "learning_002.yaml"))["status"].as<std::string>() == "Failed");
  CHECK_FALSE(fs::exists(dir / "prediction_002.csv"));
  // Trial outcome, iteration 2: recorded without costs, not solved.
  CHECK(log.said("trial 2: its cost cannot be computed"));
  CHECK(std::isnan(s.trials[2].realCost));
  CHECK_FALSE(s.trials[2].solved);
  // Train, iteration 3: the previous model is used again.
  CHECK(log.said("iteration 3: training failed (injected failure); the previous model is used again"));
  CHECK(data(dir / "model_003.yaml") == data(dir / "model_002.yaml"));
  // Apply, iteration 3: the rollout keeps its first 5 steps.
  CHECK(log.said("trial 3: the rollout stopped on a numerical failure at step 5: injected failure"));
  CHECK(s.trials[3].steps == 5);
  CHECK_FALSE(s.trials[3].solved);
  CHECK(readCsv((dir / "trial_003.csv").string()).values.rows() == 6);

  // Interrupted in iteration 3's training and resumed: the same files.
  WarningLog partLog;
  partLog.stopAtInfo = "iteration 3: training";
  RunOptions parted = options;
  parted.directory = freshDir("recovery_parted");
  parted.observer = &partLog;
  parted.stop = &partLog.stop;
  CHECK(startRun(sc, "small_pendulum.yaml", parted).status == RunStatus::Interrupted);
  RunOptions resume;
  resume.directory = parted.directory;
  resume.probe = failingStages;
  const RunSummary resumed = resumeRun(resume);
  CHECK(resumed.status == RunStatus::Completed);
  REQUIRE(resumed.trials.size() == 4);
  for (const char* f : {"trial_000.csv", "trial_001.csv", "trial_002.csv", "trial_003.csv", "policy_001.yaml",
                        "policy_002.yaml", "policy_003.yaml", "prediction_003.csv"})
    CHECK(data(parted.directory / f) == data(dir / f));
  for (const char* f : {"model_001.yaml", "model_002.yaml", "model_003.yaml"})
    CHECK(readModelFile(parted.directory / f).hyper_parameters == readModelFile(dir / f).hyper_parameters);
  for (std::size_t k = 0; k < 4; ++k) {
    CHECK(resumed.trials[k].steps == s.trials[k].steps);
    CHECK(resumed.trials[k].solved == s.trials[k].solved);
  }
  CHECK(std::isnan(resumed.trials[2].realCost));
  CHECK(resumed.trials[3].realCost == s.trials[3].realCost);
  fs::remove_all(dir);
  fs::remove_all(parted.directory);
}
