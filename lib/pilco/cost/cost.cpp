#include "pilco/cost/cost.hpp"

#include "pilco/core/check.hpp"

namespace pilco {

CostMoments Cost::evaluate(const Vec& m, const Mat& s, Derivatives derivs) const {
  requireVectorSize(m, dim(), "cost state mean");
  requireGaussian(m, s, "cost state");
  return doEvaluate(m, s, derivs);
}

double Cost::pointCost(const Vec& x) const {
  requireVectorSize(x, dim(), "cost state");
  requireFinite(x, "cost state");
  return doEvaluate(x, Mat::Zero(x.size(), x.size()), Derivatives::None).L;
}

}  // namespace pilco
