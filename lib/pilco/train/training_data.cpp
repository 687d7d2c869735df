#include "pilco/train/training_data.hpp"

#include <algorithm>
#include <cmath>

#include "pilco/core/check.hpp"
#include "pilco/core/counted.hpp"
#include "pilco/core/error.hpp"
#include "pilco/io/number_text.hpp"
#include "pilco/scenario/trajectory.hpp"

namespace pilco {

namespace {

Index column(const TrajectoryTable& table, const std::string& name, const std::string& source) {
  return requireColumn(table, name, source, " (a trajectory needs the observed variables and the controls)");
}

/// Refuses a table with a column the scenario does not know: a trajectory of another scenario
/// whose columns happen to include this one's would otherwise train a model of the wrong plant.
void requireColumnsOfScenario(const Scenario& sc, const TrajectoryTable& table, const std::string& source) {
  const auto known = [&](const std::string& name) {
    const auto in = [&](const std::vector<std::string>& names, const std::string& n) {
      return std::find(names.begin(), names.end(), n) != names.end();
    };
    if (name == "step" || name == "time" || name == "cost") return true;
    if (in(sc.fullStates, name) || in(sc.controls, name)) return true;
    return name.starts_with("latent.") && in(sc.fullStates, name.substr(7));
  };
  for (const std::string& name : table.columns) {
    if (!known(name)) {
      throw InvalidArgument(source + ": column '" + name + "' is not a variable of scenario '" + sc.name +
                            "' (its states: " + spec::joinNames(sc.fullStates) + "; controls: " +
                            spec::joinNames(sc.controls) + "); is this a trajectory of another scenario?");
    }
  }
}

/// Refuses values no measurement of a plant can have, before they reach the GP's arithmetic
/// (where 1e300 squared overflows and training "succeeds" in 0 iterations).
void requireMeasurableValues(const TrajectoryTable& table, const std::vector<Index>& columns,
                             const std::string& source) {
  for (const Index c : columns) {
    for (Index t = 0; t < table.values.rows(); ++t) {
      const double v = table.values(t, c);
      if (!std::isfinite(v) || std::abs(v) > kMaxDataMagnitude) {
        throw InvalidArgument(source + ": data row " + std::to_string(t + 1) + ", column '" +
                              table.columns[static_cast<std::size_t>(c)] + "': " + formatShortest(v) +
                              " is beyond +-1e15, no measurement of a plant; a model cannot be trained on it");
      }
    }
  }
}

}  // namespace

std::vector<std::string> modelInputNames(const Scenario& sc) {
  std::vector<std::string> names = sc.dynamicsInputs;
  names.insert(names.end(), sc.controls.begin(), sc.controls.end());
  return names;
}


TrainingData trainingData(const Scenario& sc, const TrajectoryTable& table,
                          const std::string& source) {
  const Index rows = table.values.rows();
  if (rows < 2) {
    throw InvalidArgument(source + ": " + counted(rows, "row") + "; a trajectory needs at least 2 (one transition)");
  }
  // The observed predicted variables, then the controls.
  requireColumnsOfScenario(sc, table, source);
  requireScenarioTiming(sc, table, source);
  std::vector<Index> stateCols, controlCols;
  for (const auto& name : sc.predicted) stateCols.push_back(column(table, name, source));
  for (const auto& name : sc.controls) controlCols.push_back(column(table, name, source));
  requireMeasurableValues(table, stateCols, source);
  requireMeasurableValues(table, controlCols, source);

  const Index d = static_cast<Index>(sc.predicted.size());
  const Index nIn = static_cast<Index>(sc.layout.dynamicsInputs.size());
  const Index nu = sc.controlDim();
  TrainingData data;
  data.inputNames = modelInputNames(sc);
  data.targetNames = sc.predicted;
  data.inputs.resize(rows - 1, nIn + nu);
  data.targets.resize(rows - 1, d);
  std::vector<bool> difference(static_cast<std::size_t>(d), false);
  for (const Index i : sc.layout.differenceTargets) difference[static_cast<std::size_t>(i)] = true;

  Vec x(d);
  for (Index t = 0; t + 1 < rows; ++t) {
    for (Index i = 0; i < d; ++i) x(i) = table.values(t, stateCols[static_cast<std::size_t>(i)]);
    const Vec aug = augmentPredicted(sc, x);
    for (Index k = 0; k < nIn; ++k) data.inputs(t, k) = aug(sc.layout.dynamicsInputs[static_cast<std::size_t>(k)]);
    for (Index k = 0; k < nu; ++k) data.inputs(t, nIn + k) = table.values(t, controlCols[static_cast<std::size_t>(k)]);
    for (Index i = 0; i < d; ++i) {
      const double next = table.values(t + 1, stateCols[static_cast<std::size_t>(i)]);
      data.targets(t, i) = difference[static_cast<std::size_t>(i)] ? next - aug(i) : next;
    }
  }
  return data;
}

TrainingData trainingData(const Scenario& sc, const std::vector<TrajectoryTable>& tables,
                          const std::vector<std::string>& sources) {
  if (tables.empty()) throw InvalidArgument("no trajectories given");
  if (sources.size() != tables.size()) throw InvalidArgument("trainingData: one source name per table");
  std::vector<TrainingData> parts;
  Index n = 0;
  for (std::size_t k = 0; k < tables.size(); ++k) {
    parts.push_back(trainingData(sc, tables[k], sources[k]));
    n += parts.back().inputs.rows();
  }
  TrainingData all;
  all.inputNames = parts.front().inputNames;
  all.targetNames = parts.front().targetNames;
  all.inputs.resize(n, parts.front().inputs.cols());
  all.targets.resize(n, parts.front().targets.cols());
  Index row = 0;
  for (const auto& p : parts) {
    all.inputs.middleRows(row, p.inputs.rows()) = p.inputs;
    all.targets.middleRows(row, p.targets.rows()) = p.targets;
    row += p.inputs.rows();
  }
  return all;
}

}  // namespace pilco
