#include "pilco/learn/prediction_table.hpp"

#include <string>

namespace pilco {

TrajectoryTable predictionTable(const Scenario& scenario, const Trajectory& prediction) {
  const auto& names = scenario.predicted;
  const auto D = static_cast<Index>(names.size());
  TrajectoryTable table;
  table.columns = {"step", "time"};
  for (const auto& v : names) table.columns.push_back("mean." + v);
  for (Index i = 0; i < D; ++i)
    for (Index j = i; j < D; ++j)
      table.columns.push_back("cov." + names[static_cast<std::size_t>(i)] + "." +
                              names[static_cast<std::size_t>(j)]);
  table.columns.emplace_back("cost_mean");
  table.columns.emplace_back("cost_std");

  const auto rows = static_cast<Index>(prediction.means.size());
  table.values.resize(rows, static_cast<Index>(table.columns.size()));
  for (Index t = 0; t < rows; ++t) {
    const auto k = static_cast<std::size_t>(t);
    Index c = 0;
    table.values(t, c++) = static_cast<double>(t);
    table.values(t, c++) = static_cast<double>(t) * scenario.simulator.dt;
    for (Index i = 0; i < D; ++i) table.values(t, c++) = prediction.means[k](i);
    for (Index i = 0; i < D; ++i)
      for (Index j = i; j < D; ++j) table.values(t, c++) = prediction.covariances[k](i, j);
    table.values(t, c++) = prediction.costMean[k];
    table.values(t, c++) = prediction.costStd[k];
  }
  table.comments = {"pilco prediction of scenario " + scenario.name +
                        ": state distribution (means, covariances) and immediate cost per step",
                    "start: N(start.mean, start.std^2) over indices.state"};
  return table;
}

}  // namespace pilco
