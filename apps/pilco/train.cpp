// `pilco train SCENARIO --data FILE... --out MODEL`: trains the GP dynamics model on
// trajectory files and writes the model file, with the per-output diagnostics.
#include <cstdint>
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
#include "pilco/io/model_file.hpp"
#include "pilco/io/trajectory_file.hpp"
#include "pilco/learn/stages.hpp"
#include "pilco/scenario/scenario.hpp"
#include "pilco/train/gp_training.hpp"
#include "pilco/train/model_io.hpp"
#include "pilco/train/training_data.hpp"
#include "progress.hpp"

namespace pilco::app {

namespace {

constexpr const char* kDescription = "Train the GP dynamics model on trajectory files";

struct TrainOptions {
  std::string scenario;
  std::vector<std::string> overrides;  ///< --set PATH=VALUE
  std::vector<std::string> data;
  std::string out;
  std::string init;
  std::optional<std::uint64_t> seed;
};

int runTrain(const TrainOptions& options) {
  auto log = logger("train");
  std::vector<NamedPath> inputs{{"SCENARIO", options.scenario}, {"--init", options.init}};
  for (const auto& file : options.data) inputs.push_back({"--data", file});
  const NamedPath out{"--out", options.out};
  refuseOutputThatIsAnInput(out, inputs);
  requireWritableFile(out);
  const Scenario scenario = loadScenario(options.scenario, options.overrides);
  // Read everything before training, so that a bad file fails fast and nothing is written.
  std::vector<TrajectoryTable> tables;
  for (const auto& file : options.data) tables.push_back(readCsv(file));
  const TrainingData data = trainingData(scenario, tables, options.data);
  std::optional<GpModel> previous;
  if (!options.init.empty()) previous = gpModelFromFile(scenario, readModelFile(options.init), options.init);

  GpTrainingSettings settings = trainingSettings(scenario);
  if (options.seed) settings.seed = *options.seed;
  const StopOnInterrupt stop;
  settings.stop = stop.flag();
  TrainingProgressLog progress(log);
  settings.progress = [&](const TrainingProgress& p) { progress.report(p); };
  log->info("{} from {}; {}, {}", counted(data.inputs.rows(), "transition"), counted(options.data.size(), "file"),
            counted(data.inputs.cols(), "input"), counted(data.targets.cols(), "output"));
  const StageReport report{[&](const std::string& m) { log->info("{}", m); },
                           [&](const std::string& m) { log->warn("{}", m); },
                           {}};
  const GpTrainingResult result =
      trainModelStage(data, settings, previous ? &*previous : nullptr, report, "");
  if (result.interrupted) {
    log->warn("interrupted: no model is written");
    return kInterrupted;
  }
  for (const auto& o : result.outputs) {
    log->info("{}: noise std {:.4g}, signal std {:.4g}, signal-to-noise {:.4g}; objective {:.8g} -> {:.8g}; "
              "{} ({}), {:.2f} s{}",
              o.name, o.noiseStd, o.signalStd, o.signalToNoise, o.objectiveBefore, o.objectiveAfter,
              counted(o.iterations, "iteration"), statusName(o.status), o.seconds,
              o.restarts > 0 ? ", " + counted(o.restarts, "restart") + " with more noise" : "");
  }
  writeModelFile(options.out, modelFileData(scenario, result));
  log->info("model written to {}", options.out);
  return kSuccess;
}

}  // namespace

Command setupTrain(CLI::App& parent) {
  auto options = std::make_shared<TrainOptions>();
  auto* sub = parent.add_subcommand("train", kDescription);
  sub->footer(
      "Builds the training set from the trajectory files as the scenario's indices say (inputs:\n"
      "the dynamics inputs at x_t and the controls u_t; targets: the predicted variables at\n"
      "x_{t+1}, as differences where marked), trains one GP per output (penalised evidence,\n"
      "Ipopt L-BFGS, outputs in parallel), switches to FITC above dynmodel.inducing_points,\n"
      "logs the noise, signal-to-noise ratio and objective of each output, and writes the model\n"
      "file atomically. A bad trajectory file fails before training and writes nothing.");
  sub->add_option("SCENARIO", options->scenario, "Scenario file (YAML)")->required();
  addOverrideOption(*sub, options->overrides);
  sub->add_option("--data", options->data, "Trajectory files (CSV, as pilco rollout writes them)")
      ->required()
      ->expected(1, -1);
  sub->add_option("-o,--out", options->out, "Model file to write (YAML)")->required();
  sub->add_option("--init", options->init,
                  "Start from this model's hyper-parameters (and inducing inputs) instead of train.m's start")
      ->check(CLI::ExistingFile);
  sub->add_option("--seed", options->seed, "Seed of the k-means start of the inducing inputs (default: the scenario's)")
      ->check(seedNumber());
  return {sub, [options] { return runTrain(*options); }};
}

}  // namespace pilco::app
