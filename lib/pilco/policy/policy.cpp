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
  return doPredictWithPullback(m, s, pullback);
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
  const Index E = outputDim(), EE = E * E;
  pullback = [E, EE, dM = std::move(g.dMdp), dS = std::move(g.dSdp), dC = std::move(g.dCdp)](const Vec& w) {
    Vec out(dM.cols());
    out.noalias() = dM.transpose() * w.head(E);
    out.noalias() += dS.transpose() * w.segment(E, EE);
    out.noalias() += dC.transpose() * w.tail(w.size() - E - EE);
    return out;
  };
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
