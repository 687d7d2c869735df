#include "pilco/policy/policy.hpp"

#include "pilco/core/check.hpp"
#include "pilco/core/error.hpp"

namespace pilco {

GaussianMap Policy::predict(const Vec& m, const Mat& sIn, Derivatives derivs) const {
  requireVectorSize(m, inputDim(), "policy: state mean");
  Mat repaired;
  const Mat& s = admitGaussian(m, sIn, "policy: state", repaired);
  return doPredict(m, s, derivs);
}

GaussianMap Policy::predictWithPullback(const Vec& m, const Mat& sIn, ParameterPullback& pullback) const {
  requireVectorSize(m, inputDim(), "policy: state mean");
  Mat repaired;
  const Mat& s = admitGaussian(m, sIn, "policy: state", repaired);
  return contractsInPullback() ? doPredictWithPullback(m, s, pullback)
                               : Policy::doPredictWithPullback(m, s, pullback);
}

Vec Policy::parameterGradient(const Vec& m, const Mat& s, const Vec& w) const {
  const Index E = outputDim();
  requireVectorSize(w, E + E * E + inputDim() * E, "policy: weights of the output moments");
  ParameterPullback pullback;
  (void)predictWithPullback(m, s, pullback);
  return pullback(w);
}

GaussianMap Policy::doPredictWithPullback(const Vec& m, const Mat& s, ParameterPullback& pullback) const {
  GaussianMap g = doPredict(m, s, Derivatives::All);
  // The Jacobian stacked [dM; dS; dC] (r x P) and contracted in one product.
  Mat jacobian(g.dMdp.rows() + g.dSdp.rows() + g.dCdp.rows(), g.dMdp.cols());
  jacobian << g.dMdp, g.dSdp, g.dCdp;
  pullback = [jacobian = std::move(jacobian)](const Vec& w) -> Vec { return (w.transpose() * jacobian).transpose(); };
  g.dMdp.resize(0, 0);
  g.dSdp.resize(0, 0);
  g.dCdp.resize(0, 0);
  return g;
}

Policy::PointControl Policy::pointControl(const Vec& x) const {
  requireVectorSize(x, inputDim(), "policy: state");
  requireFinite(x, "policy: state");
  PointControl u = doPointControl(x);
  if (!u.mean.allFinite() || !u.variance.allFinite()) {
    throw NumericalError("policy: the control at the state is not finite");
  }
  return u;
}

}  // namespace pilco
