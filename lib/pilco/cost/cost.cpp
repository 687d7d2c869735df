#include "pilco/cost/cost.hpp"

#include "pilco/core/check.hpp"

namespace pilco {

CostMoments Cost::evaluate(const Vec& m, const Mat& sIn, Derivatives derivs) const {
  requireVectorSize(m, dim(), "cost state mean");
  Mat repaired;
  const Mat& s = admitGaussian(m, sIn, "cost state", repaired);
  return doEvaluate(m, s, derivs);
}

double Cost::pointCost(const Vec& x) const {
  requireVectorSize(x, dim(), "cost state");
  requireFinite(x, "cost state");
  return doEvaluate(x, Mat::Zero(x.size(), x.size()), Derivatives::None).L;
}

GaussianMap asGaussianMap(const CostMoments& c) {
  GaussianMap g;
  g.M = Vec::Constant(1, c.L);
  g.S = Mat::Constant(1, 1, c.S);
  g.C = c.C;
  g.dMdm = c.dLdm;
  g.dMds = c.dLds;
  g.dSdm = c.dSdm;
  g.dSds = c.dSds;
  g.dCdm = c.dCdm;
  g.dCds = c.dCds;
  return g;
}

}  // namespace pilco
