#pragma once
// One step of approximate inference (seed, section 7.1.2): from a Gaussian state x_t ~ N(m, s)
// to the Gaussian approximation of x_{t+1}:
//  1. augment the state with sin/cos of its angles (trigAugment);
//  2. compute the control distribution from the policy inputs (policy.predict);
//  3. predict the GP dynamics model's outputs from the dynamics inputs and the control;
//  4. x_{t+1} = f-output, plus x_t for the variables learned as differences.
// Each stage appends its output to one joint Gaussian over [x; trig; u; delta] (JointGaussian),
// which carries the cross-covariances and the derivatives through the chain rule.
#include <vector>

#include "pilco/core/gaussian_map.hpp"
#include "pilco/gp/moment_matching.hpp"
#include "pilco/policy/policy.hpp"

namespace pilco {

/// Index sets of a scenario, 0-based, as the original's plant.angi/poli/dyni/difi.
/// policyInputs and dynamicsInputs index the augmented state [x; sin x_a1; cos x_a1; ...].
struct StateLayout {
  Index stateDim = 0;                    ///< D, the number of state variables
  std::vector<Index> angles;             ///< state variables that are angles
  std::vector<Index> policyInputs;       ///< into the augmented state
  std::vector<Index> dynamicsInputs;     ///< into the augmented state (the control follows)
  std::vector<Index> differenceTargets;  ///< state variables the GP predicts as differences

  /// Throws InvalidArgument when an index is out of range or repeated.
  void validate(Index controlDim, Index gpInputDim, Index gpOutputDim, Index policyInputDim) const;
};

/// Distribution of the next state and its derivatives with respect to the current state's
/// mean and covariance and to the policy parameters (layouts as in gaussian_map.hpp).
struct StepPrediction {
  Vec M;
  Mat S;
  Mat dMdm, dSdm, dMds, dSds, dMdp, dSdp;
};

/// One propagation step. Derivatives::All fills every derivative; Input skips d/dp.
StepPrediction propagate(const Vec& m, const Mat& s, const StateLayout& layout,
                         const GpPredictor& dynamics, const Policy& policy,
                         Derivatives derivs = Derivatives::None);

/// The step in the GaussianMap shape of the gradient checker (it has no C block).
GaussianMap asGaussianMap(const StepPrediction& step);

}  // namespace pilco
