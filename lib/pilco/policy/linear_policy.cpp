#include "pilco/core/check.hpp"
#include "pilco/core/vectorize.hpp"
#include "pilco/policy/policy.hpp"

namespace pilco {

LinearPolicy::LinearPolicy(Mat w, Vec b) : w_(std::move(w)), b_(std::move(b)) {
  requireVectorSize(b_, w_.rows(), "linear policy: bias (one entry per row of the weights)");
  requireFinite(w_, "linear policy: weights");
  requireFinite(b_, "linear policy: bias");
}

Vec LinearPolicy::params() const {
  Vec p(numParams());
  p << b_, vec(w_);
  return p;
}

void LinearPolicy::setParams(const Vec& p) {
  requireVectorSize(p, numParams(), "linear policy: parameters");
  requireFinite(p, "linear policy: parameters");
  const Index E = w_.rows(), D = w_.cols();
  b_ = p.head(E);
  w_ = unvec(p.tail(E * D), E, D);
}

Policy::PointControl LinearPolicy::doPointControl(const Vec& x) const {
  PointControl u;
  u.mean = b_;
  u.mean.noalias() += w_ * x;
  u.variance = Vec::Zero(b_.size());
  return u;
}

GaussianMap LinearPolicy::doPredict(const Vec& m, const Mat& s, Derivatives derivs) const {
  const Index E = w_.rows(), D = w_.cols();
  GaussianMap g;
  g.M = w_ * m + b_;
  g.S = symmetricPart(w_ * s * w_.transpose());
  g.C = w_.transpose();
  if (derivs == Derivatives::None) return g;

  g.dMdm = w_;
  g.dSdm = Mat::Zero(E * E, D);
  g.dCdm = Mat::Zero(D * E, D);
  g.dMds = Mat::Zero(E, D * D);
  g.dCds = Mat::Zero(D * E, D * D);
  // S_ab = w_a' s w_b; symmetric form: (w_ai w_bj + w_aj w_bi) / 2 in column (i, j).
  g.dSds.resize(E * E, D * D);
  for (Index j = 0; j < D; ++j)
    for (Index i = 0; i < D; ++i)
      for (Index b = 0; b < E; ++b)
        for (Index a = 0; a < E; ++a)
          g.dSds(vecIndex(a, b, E), vecIndex(i, j, D)) =
              0.5 * (w_(a, i) * w_(b, j) + w_(a, j) * w_(b, i));
  if (derivs != Derivatives::All) return g;

  // Parameters [b; vec(w)]: column E + c + d*E is w(c, d).
  const Index P = numParams();
  g.dMdp = Mat::Zero(E, P);
  g.dSdp = Mat::Zero(E * E, P);
  g.dCdp = Mat::Zero(D * E, P);
  g.dMdp.leftCols(E).setIdentity();
  const Mat ws = w_ * s;  // dS_ab / dw_cd = [a == c] (w s)_bd + [b == c] (w s)_ad
  for (Index d = 0; d < D; ++d) {
    for (Index c = 0; c < E; ++c) {
      const Index col = E + vecIndex(c, d, E);
      g.dMdp(c, col) = m(d);
      for (Index b = 0; b < E; ++b) {
        g.dSdp(vecIndex(c, b, E), col) += ws(b, d);
        g.dSdp(vecIndex(b, c, E), col) += ws(b, d);
      }
      g.dCdp(vecIndex(d, c, D), col) = 1.0;  // C = w'
    }
  }
  return g;
}

}  // namespace pilco
