#pragma once
// The dynamics model of a scenario to and from model files (io/model_file.hpp): the training
// settings from the scenario's dynmodel block, the file contents of a trained model, and a
// model read back, checked against the scenario (its inputs must be the dynamics inputs and
// controls, its outputs the predicted variables).
#include <string>

#include "pilco/gp/gp_model.hpp"
#include "pilco/io/model_file.hpp"
#include "pilco/scenario/scenario.hpp"
#include "pilco/train/gp_training.hpp"

namespace pilco {

/// Training settings from the scenario's dynmodel block (and its seed).
GpTrainingSettings trainingSettings(const Scenario& scenario);

/// The model file of a training result.
ModelFileData modelFileData(const Scenario& scenario, const GpTrainingResult& result);

/// The GP model in a model file. Throws InvalidArgument naming `source` when its inputs or
/// outputs are not the scenario's.
GpModel gpModelFromFile(const Scenario& scenario, const ModelFileData& data, const std::string& source);

}  // namespace pilco
