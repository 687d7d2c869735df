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
///
/// With `policyPullback` given, the roots at policyParamOffset are instead the policy's output
/// moments themselves, r = U + U^2 + (policy inputs) U of them, stacked [M; vec(S); vec(C)],
/// and *policyPullback receives the contraction of their parameter derivatives
/// (Policy::predictWithPullback). A row w' of (dM, dS) restricted to those roots gives the
/// step's parameter derivatives as policyPullback(w): the split the reverse-mode gradient
/// uses, since r is much smaller than P.
StepResult propagateFromRoots(const Vec& m, const Mat& s, const Mat& dMdTheta,
                              const Mat& dSdTheta, Index policyParamOffset,
                              const StateLayout& layout, const GpPredictor& dynamics,
                              const Policy& policy,
                              Policy::ParameterPullback* policyPullback = nullptr);

/// r, the number of policy output moments (see propagateFromRoots).
Index policyOutputMoments(const StateLayout& layout, const Policy& policy);

}  // namespace pilco::detail
