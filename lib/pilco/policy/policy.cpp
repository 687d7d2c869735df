#include "pilco/policy/policy.hpp"

#include "pilco/core/check.hpp"

namespace pilco {

GaussianMap Policy::predict(const Vec& m, const Mat& s, Derivatives derivs) const {
  requireVectorSize(m, inputDim(), "policy: state mean");
  requireGaussian(m, s, "policy: state");
  return doPredict(m, s, derivs);
}

Vec Policy::control(const Vec& x) const {
  requireVectorSize(x, inputDim(), "policy: state");
  requireFinite(x, "policy: state");
  const Index d = inputDim();
  return doPredict(x, Mat::Zero(d, d), Derivatives::None).M;
}

}  // namespace pilco
