#pragma once
// One-step predictions of a trained dynamics model, to judge it before trusting it: at known
// inputs (a state and a control), the predictive mean and standard deviation of each output
// (the GP's latent variance plus its noise variance), and their agreement with observed
// transitions.
#include <string>
#include <vector>

#include "pilco/gp/gp_model.hpp"

namespace pilco {

struct OneStepPrediction {
  Mat mean;  ///< n x E, in the model's target space (changes for difference targets)
  Mat std;   ///< n x E: sqrt(latent variance + noise variance)
};

/// Predictions at the rows of `inputs` (n x D); FITC when the model has inducing inputs.
OneStepPrediction predictOneStep(const GpModel& model, const Mat& inputs);

/// Agreement of predictions with observed targets, per output.
struct OneStepError {
  double rmse = 0;              ///< root mean squared error of the mean
  double targetStd = 0;         ///< standard deviation of the observed targets (for scale)
  double meanStandardised = 0;  ///< mean of |error| / std: about 0.8 when the std is right
  double nlpd = 0;              ///< mean negative log predictive density (Gaussian)
};
std::vector<OneStepError> oneStepErrors(const OneStepPrediction& prediction, const Mat& targets);

}  // namespace pilco
