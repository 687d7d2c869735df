// `pilco predict SCENARIO --model MODEL (--data FILE... | --inputs FILE)`: one-step predictions
// of a trained dynamics model, to judge it before trusting it: on held-out trajectories (the
// error of each predicted variable's next state), or at given inputs.
#include <algorithm>
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "command.hpp"
#include "logging.hpp"
#include "options.hpp"
#include "output_paths.hpp"
#include "pilco/core/error.hpp"
#include "pilco/gp/evidence.hpp"
#include "pilco/io/model_file.hpp"
#include "pilco/io/trajectory_file.hpp"
#include "pilco/scenario/scenario.hpp"
#include "pilco/train/model_io.hpp"
#include "pilco/train/one_step.hpp"
#include "pilco/train/training_data.hpp"

namespace pilco::app {

namespace {

constexpr const char* kDescription = "One-step predictions of a trained dynamics model";

struct PredictOptions {
  std::string scenario;
  std::vector<std::string> overrides;  ///< --set PATH=VALUE
  std::string model;
  std::vector<std::string> data;
  std::string inputs;
  std::string out;
};


void emit(const TrajectoryTable& table, const std::string& out) {
  if (out.empty() || out == "-") {
    std::cout << formatCsv(table);
  } else {
    writeCsv(out, table);
  }
}

int runPredict(const PredictOptions& options) {
  if (options.data.empty() == options.inputs.empty()) {
    throw InvalidArgument("give either --data (held-out trajectories) or --inputs (a table of inputs)");
  }
  if (!options.out.empty() && options.out != "-") {
    std::vector<NamedPath> inputs{{"SCENARIO", options.scenario}, {"--model", options.model}, {"--inputs", options.inputs}};
    for (const auto& file : options.data) inputs.push_back({"--data", file});
    const NamedPath out{"--out", options.out};
    refuseOutputThatIsAnInput(out, inputs);
    requireWritableFile(out);
  }
  const Scenario sc = loadScenario(options.scenario, options.overrides);
  const GpModel model = gpModelFromFile(sc, readModelFile(options.model), options.model);
  const auto names = modelInputNames(sc);

  if (!options.inputs.empty()) {
    const TrajectoryTable in = readCsv(options.inputs);
    Mat x(in.values.rows(), static_cast<Index>(names.size()));
    for (std::size_t k = 0; k < names.size(); ++k) {
      x.col(static_cast<Index>(k)) = in.values.col(requireColumn(in, names[k], options.inputs));
    }
    const OneStepPrediction p = predictOneStep(model, x);
    TrajectoryTable table;
    table.comments = {"pilco predict: model " + options.model + " at the inputs of " + options.inputs,
                      "the model's targets: the change of each variable learned as a difference, "
                      "else its next value; std includes the noise"};
    for (const auto& n : sc.predicted) {
      table.columns.push_back(n + ".mean");
      table.columns.push_back(n + ".std");
    }
    table.values.resize(x.rows(), 2 * static_cast<Index>(sc.predicted.size()));
    for (Index a = 0; a < p.mean.cols(); ++a) {
      table.values.col(2 * a) = p.mean.col(a);
      table.values.col(2 * a + 1) = p.std.col(a);
    }
    emit(table, options.out);
    return kSuccess;
  }

  // Held-out trajectories: next-state predictions against the observed next states.
  std::vector<TrajectoryTable> tables;
  for (const auto& f : options.data) tables.push_back(readCsv(f));
  const TrainingData data = trainingData(sc, tables, options.data);
  const OneStepPrediction p = predictOneStep(model, data.inputs);
  const auto errors = oneStepErrors(p, data.targets);

  std::vector<bool> difference(sc.predicted.size(), false);
  for (const Index i : sc.layout.differenceTargets) difference[static_cast<std::size_t>(i)] = true;
  TrajectoryTable table;
  table.comments = {"pilco predict: one-step predictions of model " + options.model,
                    "row: a transition t -> t+1 of trajectory (1-based, in --data order); "
                    "observed and predicted next state; std includes the noise"};
  table.columns = {"trajectory", "step"};
  for (const auto& n : sc.predicted) {
    table.columns.push_back(n + ".observed");
    table.columns.push_back(n + ".mean");
    table.columns.push_back(n + ".std");
  }
  table.values.resize(data.inputs.rows(), static_cast<Index>(table.columns.size()));
  Index row = 0;
  for (std::size_t k = 0; k < tables.size(); ++k) {
    const TrajectoryTable& t = tables[k];
    std::vector<Index> cols;
    for (const auto& n : sc.predicted) cols.push_back(requireColumn(t, n, options.data[k]));
    for (Index s = 0; s + 1 < t.values.rows(); ++s, ++row) {
      table.values(row, 0) = static_cast<double>(k + 1);
      table.values(row, 1) = static_cast<double>(s);
      for (std::size_t a = 0; a < cols.size(); ++a) {
        const double base = difference[a] ? t.values(s, cols[a]) : 0.0;
        const Index c = 2 + 3 * static_cast<Index>(a);
        table.values(row, c) = t.values(s + 1, cols[a]);
        table.values(row, c + 1) = base + p.mean(row, static_cast<Index>(a));
        table.values(row, c + 2) = p.std(row, static_cast<Index>(a));
      }
    }
  }
  if (!options.out.empty()) writeCsv(options.out, table);

  std::printf("one-step prediction error on %ld held-out transitions (model %s)\n",
              static_cast<long>(data.inputs.rows()), options.model.c_str());
  // A sparse model's predictions widen where its inducing inputs do not reach: how much, here.
  const bool sparse = !model.induce.empty();
  const Vec uncovered = sparse ? inducingCoverageGap(model.induce, data.inputs, model.hyp) : Vec();
  std::printf("%-14s %12s %12s %14s %12s%s\n", "variable", "rmse", "target std", "mean |z|", "nlpd",
              sparse ? "    uncovered" : "");
  for (std::size_t a = 0; a < errors.size(); ++a) {
    const auto& e = errors[a];
    std::printf("%-14s %12.4g %12.4g %14.3f %12.4f", sc.predicted[a].c_str(), e.rmse, e.targetStd,
                e.meanStandardised, e.nlpd);
    if (sparse) std::printf(" %11.1f%%", 100.0 * std::max(uncovered(static_cast<Index>(a)), 0.0));
    std::printf("\n");
  }
  std::printf("(rmse of the next state; target std: spread of the model's targets; mean |z|: mean of\n"
              " |error| / predicted std, about 0.8 when the predicted spread is right; nlpd: mean\n"
              " negative log predictive density%s)\n",
              sparse ? ";\n uncovered: the share of each output's prior variance that the FITC model's inducing\n"
                       " inputs leave unexplained at these inputs, which FITC adds to its predicted variance"
                     : "");
  return kSuccess;
}

}  // namespace

Command setupPredict(CLI::App& parent) {
  auto options = std::make_shared<PredictOptions>();
  auto* sub = parent.add_subcommand("predict", kDescription);
  sub->footer(
      "With --data: predicts every transition of held-out trajectory files one step ahead and\n"
      "prints the error of each predicted variable (rmse, standardised error, nlpd); --out\n"
      "writes the predictions (observed, mean, std per variable) as CSV.\n"
      "With --inputs: predicts the model's targets at the rows of a CSV file whose columns are\n"
      "named as the model's inputs (the dynamics inputs, then the controls), to --out or stdout.");
  sub->add_option("SCENARIO", options->scenario, "Scenario file (YAML)")->required();
  addOverrideOption(*sub, options->overrides);
  sub->add_option("--model", options->model, "Model file (YAML, from pilco train)")->required()->check(CLI::ExistingFile);
  sub->add_option("--data", options->data, "Held-out trajectory files (CSV)")->expected(1, -1);
  sub->add_option("--inputs", options->inputs, "CSV file of model inputs")->check(CLI::ExistingFile);
  sub->add_option("-o,--out", options->out, "Write the predictions (CSV, atomically)");
  return {sub, [options] { return runPredict(*options); }};
}

}  // namespace pilco::app
