#pragma once
// The predicted state and cost distribution over the horizon as a CSV table (README, "File
// formats"): one row per step t = 0..H with
//   step, time, mean.<v> for each predicted variable v, cov.<v>.<w> for each pair v <= w (in
//   indices.state order; cov.<v>.<v> is the variance), cost_mean, cost_std
#include <vector>

#include "pilco/io/trajectory_file.hpp"
#include "pilco/propagation/value.hpp"
#include "pilco/scenario/scenario.hpp"

namespace pilco {

TrajectoryTable predictionTable(const Scenario& scenario, const Trajectory& prediction);

}  // namespace pilco
