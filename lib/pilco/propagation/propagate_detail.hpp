#pragma once
// Internal: one propagation step with derivatives carried with respect to arbitrary roots,
// shared by propagate() (roots: the step's m, s and the policy parameters) and value()
// (roots: the policy parameters only, seeded with the previous step's dm/dp and ds/dp).
#include "pilco/propagation/propagate.hpp"

namespace pilco::detail {

struct StepResult {
  Vec M;
  Mat S;
  Mat dM, dS;  ///< D x T and D^2 x T; empty without roots
};

/// dMdTheta (D x T) and dSdTheta (D^2 x T) are the derivatives of (m, s) with respect to the
/// roots (empty: values only). The policy parameters are the roots policyParamOffset ..
/// policyParamOffset + P - 1 (-1: not roots).
StepResult propagateFromRoots(const Vec& m, const Mat& s, const Mat& dMdTheta,
                              const Mat& dSdTheta, Index policyParamOffset,
                              const StateLayout& layout, const GpPredictor& dynamics,
                              const Policy& policy);

}  // namespace pilco::detail
