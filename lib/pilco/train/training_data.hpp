#pragma once
// The training set of the dynamics model from trajectories (the seed's trainDynModel, section
// 7.1.4): for every transition t -> t+1 of every trajectory,
//   input  = the scenario's dynamics inputs at the observed state x_t (state variables and the
//            sin/cos of angles, in indices.dynamics_inputs order), followed by the controls u_t;
//   target = the predicted variables at x_{t+1} (indices.state order), minus their value at x_t
//            for the variables learned as differences (indices.difference_targets).
#include <string>
#include <vector>

#include "pilco/io/trajectory_file.hpp"
#include "pilco/scenario/scenario.hpp"

namespace pilco {

struct TrainingData {
  Mat inputs;   ///< n x (dynamics inputs + controls)
  Mat targets;  ///< n x predicted variables
  std::vector<std::string> inputNames, targetNames;
};

/// The names of the model's inputs (dynamics inputs, then the controls) and outputs.
std::vector<std::string> modelInputNames(const Scenario& scenario);

/// Transitions of one trajectory table (a file written by `pilco rollout`, or recorded on a
/// real system in that format: the observed columns named as the scenario's variables and the
/// controls named u or u1, u2, ...; other columns are ignored). `source` names it in messages.
/// Throws InvalidArgument when a needed column is missing or the table has fewer than 2 rows.
TrainingData trainingData(const Scenario& scenario, const TrajectoryTable& table,
                          const std::string& source);

/// All transitions of several trajectories, stacked in order.
TrainingData trainingData(const Scenario& scenario, const std::vector<TrajectoryTable>& tables,
                          const std::vector<std::string>& sources);

}  // namespace pilco
