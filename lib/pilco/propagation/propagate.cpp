#include "pilco/propagation/propagate.hpp"

#include <algorithm>
#include <sstream>

#include "pilco/core/check.hpp"
#include "pilco/core/error.hpp"
#include "pilco/moments/joint_gaussian.hpp"
#include "pilco/moments/trig.hpp"
#include "pilco/propagation/internal/propagate_detail.hpp"

namespace pilco {
namespace {

void requireIndices(const std::vector<Index>& idx, Index bound, const char* what) {
  std::vector<Index> sorted = idx;
  std::sort(sorted.begin(), sorted.end());
  if (std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end()) {
    throw InvalidArgument(std::string("state layout: ") + what + " has a repeated index");
  }
  for (Index i : idx) {
    if (i < 0 || i >= bound) {
      std::ostringstream o;
      o << "state layout: " << what << " index " << i << " is outside 0.." << bound - 1;
      throw InvalidArgument(o.str());
    }
  }
}

}  // namespace

void StateLayout::validate(Index controlDim, Index gpInputDim, Index gpOutputDim,
                           Index policyInputDim) const {
  if (stateDim <= 0) throw InvalidArgument("state layout: the state has no variables");
  const Index augmented = stateDim + 2 * static_cast<Index>(angles.size());
  requireIndices(angles, stateDim, "angles");
  requireIndices(policyInputs, augmented, "policy inputs");
  requireIndices(dynamicsInputs, augmented, "dynamics inputs");
  requireIndices(differenceTargets, stateDim, "difference targets");
  std::ostringstream o;
  if (static_cast<Index>(policyInputs.size()) != policyInputDim) {
    o << "state layout: " << policyInputs.size() << " policy inputs but the policy takes "
      << policyInputDim;
  } else if (static_cast<Index>(dynamicsInputs.size()) + controlDim != gpInputDim) {
    o << "state layout: " << dynamicsInputs.size() << " dynamics inputs plus " << controlDim
      << " controls, but the dynamics model takes " << gpInputDim << " inputs";
  } else if (gpOutputDim != stateDim) {
    o << "state layout: the dynamics model predicts " << gpOutputDim << " outputs for "
      << stateDim << " state variables";
  }
  if (!o.str().empty()) throw InvalidArgument(o.str());
}

namespace detail {

Index policyOutputMoments(const StateLayout& layout, const Policy& policy) {
  const Index U = policy.outputDim();
  return U + U * U + static_cast<Index>(layout.policyInputs.size()) * U;
}

StepResult propagateFromRoots(const Vec& m, const Mat& sIn, const Mat& dMdTheta,
                              const Mat& dSdTheta, Index policyParamOffset,
                              const StateLayout& layout, const GpPredictor& dynamics,
                              const Policy& policy, Policy::ParameterPullback* policyPullback) {
  // The state covariance of the previous step carries its rounding: repaired once, here, so
  // that the joint and every block see the same matrix.
  Mat repaired;
  const Mat& s = admitGaussian(m, sIn, "state", repaired);
  const Index D0 = layout.stateDim;
  const Index Da = static_cast<Index>(layout.angles.size());
  const Index U = policy.outputDim();
  const Index E = dynamics.outputDim();
  const Index capacity = D0 + 2 * Da + U + E;
  const bool derivs = dMdTheta.cols() > 0;
  const Derivatives inputDerivs = derivs ? Derivatives::Input : Derivatives::None;
  const Derivatives policyDerivs =
      derivs ? (policyParamOffset >= 0 ? Derivatives::All : Derivatives::Input) : Derivatives::None;

  JointGaussian joint(capacity, m, s, dMdTheta, dSdTheta);
  std::vector<Index> state(static_cast<std::size_t>(D0));
  for (Index i = 0; i < D0; ++i) state[static_cast<std::size_t>(i)] = i;

  // 1) sin/cos of the angles
  if (Da > 0) joint.append(state, trigAugment(m, s, layout.angles, Vec(), inputDerivs));

  // 2) control distribution (the policy sees the predicted state itself, as the original does)
  GaussianMap u;
  if (policyPullback != nullptr && policyDerivs == Derivatives::All) {
    // The output moments become roots: identity derivatives; the parameter derivatives are
    // taken later, contracted, by the pullback.
    u = policy.predictWithPullback(joint.mean(layout.policyInputs), joint.covariance(layout.policyInputs),
                                   *policyPullback);
    const Index r = policyOutputMoments(layout, policy), UU = U * U, CU = r - U - UU;
    u.dMdp.setZero(U, r);
    u.dSdp.setZero(UU, r);
    u.dCdp.setZero(CU, r);
    u.dMdp.leftCols(U).setIdentity();
    u.dSdp.middleCols(U, UU).setIdentity();
    u.dCdp.rightCols(CU).setIdentity();
  } else {
    u = policy.predict(joint.mean(layout.policyInputs), joint.covariance(layout.policyInputs), policyDerivs);
  }
  const std::vector<Index> control =
      joint.append(layout.policyInputs, u, policyDerivs == Derivatives::All ? policyParamOffset : -1);

  // 3) GP prediction of the targets from the dynamics inputs and the control
  std::vector<Index> gpInputs = layout.dynamicsInputs;
  gpInputs.insert(gpInputs.end(), control.begin(), control.end());
  const std::vector<Index> delta =
      joint.append(gpInputs, dynamics.predict(joint.mean(gpInputs), joint.covariance(gpInputs), inputDerivs));

  // 4) next state: targets, plus the current state where the targets are differences
  std::vector<Index> sum = delta;
  sum.insert(sum.end(), state.begin(), state.end());
  Mat A = Mat::Zero(D0, E + D0);
  A.leftCols(E).setIdentity();
  for (Index i : layout.differenceTargets) A(i, E + i) = 1.0;

  StepResult out;
  joint.linearMarginal(A, sum, out.M, out.S, out.dM, out.dS);
  if (!out.M.allFinite() || !out.S.allFinite()) {
    throw NumericalError("propagation produced a non-finite state distribution");
  }
  return out;
}

}  // namespace detail

StepPrediction propagate(const Vec& m, const Mat& sIn, const StateLayout& layout,
                         const GpPredictor& dynamics, const Policy& policy, Derivatives derivs) {
  layout.validate(policy.outputDim(), dynamics.inputDim(), dynamics.outputDim(), policy.inputDim());
  requireVectorSize(m, layout.stateDim, "state mean");
  const Mat& s = sIn;
  const Index D0 = layout.stateDim;
  const Index P = derivs == Derivatives::All ? policy.numParams() : 0;

  Mat dM0, dS0;
  if (derivs != Derivatives::None) JointGaussian::identityRoots(D0, P, dM0, dS0);
  const detail::StepResult r = detail::propagateFromRoots(
      m, s, dM0, dS0, derivs == Derivatives::All ? D0 + D0 * D0 : -1, layout, dynamics, policy);

  StepPrediction out;
  out.M = r.M;
  out.S = r.S;
  if (derivs != Derivatives::None) {
    out.dMdm = r.dM.leftCols(D0);
    out.dSdm = r.dS.leftCols(D0);
    out.dMds = r.dM.middleCols(D0, D0 * D0);
    out.dSds = r.dS.middleCols(D0, D0 * D0);
    if (P > 0) {
      out.dMdp = r.dM.rightCols(P);
      out.dSdp = r.dS.rightCols(P);
    }
  }
  return out;
}

GaussianMap asGaussianMap(const StepPrediction& step) {
  GaussianMap g;
  g.M = step.M;
  g.S = step.S;
  g.dMdm = step.dMdm;
  g.dSdm = step.dSdm;
  g.dMds = step.dMds;
  g.dSds = step.dSds;
  g.dMdp = step.dMdp;
  g.dSdp = step.dSdp;
  return g;
}

}  // namespace pilco
