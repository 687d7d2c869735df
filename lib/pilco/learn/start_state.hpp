#pragma once
// The start distribution of policy evaluation: x_0 over the predicted variables
// (indices.state), from the scenario's start distribution over the ODE states.
//
// Predicted ODE states take their mean and (independent) variance directly. Predicted
// augmented variables (e.g. the unicycle's position in its own frame) are nonlinear functions
// of the ODE state; their moments are those of the degree-3 spherical cubature rule (2n points
// m +- sqrt(n) sigma_i e_i over the n ODE states with non-zero std), which is exact for the
// ODE states themselves and for any augmented variable that is linear or quadratic in them.
// The rule is deterministic, so the same scenario always gives the same start.
#include "pilco/core/types.hpp"
#include "pilco/scenario/scenario.hpp"

namespace pilco {

struct StartDistribution {
  Mat means;       ///< D x K: one column per start mean (start.mean, then start.extra_means)
  Mat covariance;  ///< D x D, shared by all start means (computed at the first one)
};

StartDistribution predictionStart(const Scenario& scenario);

}  // namespace pilco
