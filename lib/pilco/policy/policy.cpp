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
