#include <algorithm>
#include <cmath>
#include <vector>

#include "pilco/core/check.hpp"
#include "pilco/core/error.hpp"
#include "pilco/core/vectorize.hpp"
#include "pilco/moments/saturation.hpp"
#include "pilco/policy/policy.hpp"

namespace pilco {
namespace {

/// Sensitivities of the saturation's outputs X (r = numel(X) rows), regrouped by what the
/// inner policy moves. The joint moments of z = [x; v] are
///   Mj = [m; Mv],  Sj = [[s, s Cv], [Cv' s, Sv]],
/// so with Ym = dX/dMj (r x F) and Ys = dX/dSj (r x F^2, symmetric form), a perturbation
/// (dm, ds, dMv, dSv, dCv) moves X by
///   dx dm + dv dMv + cross vec(dCv) + vv vec(dSv) + xx vec(ds),
///   dx = Ym(:, x),  dv = Ym(:, v),  vv(:, (e, f)) = Ys(:, (D+e, D+f)),
///   cross(:, (j, e)) = sum_i Yc(:, (i, e)) s_ij,  Yc(:, (i, e)) = Ys(:, (i, D+e)) + Ys(:, (D+e, i)),
///   xx(:, (k, l)) = (Ys(:, (k, l)) + Ys(:, (l, k))) / 2
///                   + sum_e (Yc(:, (k, e)) Cv_le + Yc(:, (l, e)) Cv_ke) / 2,
/// the last sum being the direct dependence of the cross block s Cv on s (in the symmetric form
/// ds = (E_kl + E_lk) / 2). This is the chain rule through Sj without forming dSj, whose
/// F^2 x k columns are mostly zeros or copies. z = [dv, cross, vv] multiplies the stacked
/// inner derivatives [dMv; dCv; dSv].
struct Sensitivity {
  Mat dx;  ///< r x D
  Mat z;   ///< r x (E + DE + E^2)
  Mat xx;  ///< r x D^2
};

Sensitivity sensitivity(const Mat& Ym, const Mat& Ys, const Mat& s, const Mat& Cv) {
  const Index D = s.rows(), E = Cv.cols(), F = D + E, r = Ym.rows();
  Sensitivity y;
  y.dx = Ym.leftCols(D);
  y.z.resize(r, E + D * E + E * E);
  y.z.leftCols(E) = Ym.rightCols(E);
  Mat Yc(r, D * E);
  for (Index e = 0; e < E; ++e) {
    for (Index i = 0; i < D; ++i) {
      Yc.col(vecIndex(i, e, D)) = Ys.col(vecIndex(i, D + e, F)) + Ys.col(vecIndex(D + e, i, F));
    }
    y.z.middleCols(E + e * D, D).noalias() = Yc.middleCols(e * D, D) * s;
    for (Index f = 0; f < E; ++f) {
      y.z.col(E + D * E + vecIndex(e, f, E)) = Ys.col(vecIndex(D + e, D + f, F));
    }
  }
  y.xx.resize(r, D * D);
  for (Index l = 0; l < D; ++l) {
    for (Index k = 0; k < D; ++k) {
      auto col = y.xx.col(vecIndex(k, l, D));
      col = 0.5 * (Ys.col(vecIndex(k, l, F)) + Ys.col(vecIndex(l, k, F)));
      for (Index e = 0; e < E; ++e) {
        col += 0.5 * (Cv(l, e) * Yc.col(vecIndex(k, e, D)) + Cv(k, e) * Yc.col(vecIndex(l, e, D)));
      }
    }
  }
  return y;
}

/// T Y for the map T: vec(dR) -> vec(dR(x, :) + Cv dR(v, :)) of an F x E matrix dR, applied to
/// the rows of a derivative block Y (FE x k), giving DE x k.
Mat projectRows(const Mat& Y, const Mat& Cv) {
  const Index D = Cv.rows(), E = Cv.cols(), F = D + E;
  Mat out(D * E, Y.cols());
  for (Index e = 0; e < E; ++e) {
    out.middleRows(e * D, D) = Y.middleRows(e * F, D);
    out.middleRows(e * D, D).noalias() += Cv * Y.middleRows(e * F + D, E);
  }
  return out;
}

/// [dM; dS; dC] = z [dMv; dCv; dSv] (z: r x q, r = E + E^2 + DE) without forming the stacked
/// operands. The inner dimension q is tiny while k can be large, so the product is taken
/// transposed (k x r, long columns) and split into the three blocks afterwards.
void chainProduct(const Mat& z, const Mat& dMv, const Mat& dSv, const Mat& dCv, Mat& dM,
                  Mat& dS, Mat& dC) {
  const Index E = dMv.rows(), EE = dSv.rows(), DE = dCv.rows();
  Mat t(dMv.cols(), z.rows());
  t.noalias() = dMv.transpose() * z.leftCols(E).transpose();
  t.noalias() += dCv.transpose() * z.middleCols(E, DE).transpose();
  t.noalias() += dSv.transpose() * z.rightCols(EE).transpose();
  dM = t.leftCols(E).transpose();
  dS = t.middleCols(E, EE).transpose();
  dC = t.rightCols(DE).transpose();
}

/// The saturation of the joint Gaussian of [x; v] (x ~ N(m, s), v the inner policy's moments):
/// cov(x, v) = s Cv.
GaussianMap saturateJoint(const Vec& m, const Mat& s, const GaussianMap& v, const Vec& maxU,
                          Derivatives derivs) {
  const Index D = m.size(), E = v.M.size(), F = D + E;
  Vec Mj(F);
  Mj << m, v.M;
  Mat Sj(F, F);
  Sj.topLeftCorner(D, D) = s;
  Sj.topRightCorner(D, E).noalias() = s * v.C;
  Sj.bottomLeftCorner(E, D) = Sj.topRightCorner(D, E).transpose();
  Sj.bottomRightCorner(E, E) = v.S;
  std::vector<Index> idx(static_cast<std::size_t>(E));
  for (Index e = 0; e < E; ++e) idx[static_cast<std::size_t>(e)] = D + e;
  return saturate(Mj, Sj, idx, maxU, derivs);
}

/// The chain rule's sensitivities of the outputs (rows [M (E); S (E^2); C (DE)]) to the joint
/// moments, for the saturation `u` of the joint built from s and the inner policy's Cv.
/// dC = [I Cv] dR + dCv R_v: the first term is the chain rule for T dR (projectRows); the
/// second, vec(dCv R_v) (block e' of rows gets sum_e R_v(e, e') dCv(block e)), is linear in dCv
/// and joins the cross columns of z.
Sensitivity outputSensitivity(const GaussianMap& u, const Mat& s, const Mat& Cv) {
  const Index D = s.rows(), E = Cv.cols(), F = D + E;
  Mat Ym(E + E * E + D * E, F), Ys(Ym.rows(), F * F);
  Ym << u.dMdm, u.dSdm, projectRows(u.dCdm, Cv);
  Ys << u.dMds, u.dSds, projectRows(u.dCds, Cv);
  Sensitivity y = sensitivity(Ym, Ys, s, Cv);
  const Mat& R = u.C;
  const Index rowC = E + E * E;
  for (Index e2 = 0; e2 < E; ++e2) {
    for (Index e = 0; e < E; ++e) {
      y.z.block(rowC + e2 * D, E + e * D, D, D).diagonal().array() += R(D + e, e2);
    }
  }
  return y;
}

/// The moments of u = sat(v) from those of the inner policy's v at x ~ N(m, s); with `z`, also
/// the chain rule's sensitivities to the inner moments (Sensitivity::z), which the contraction
/// of the parameter derivatives needs.
GaussianMap squash(const Vec& m, const Mat& s, const GaussianMap& v, const Vec& maxU, Derivatives derivs,
                   Mat* z) {
  const Index D = m.size(), E = maxU.size();
  if (!v.M.allFinite() || !v.S.allFinite() || !v.C.allFinite()) {
    throw NumericalError("squashed policy: the inner policy produced non-finite moments");
  }
  const bool input = derivs != Derivatives::None;
  const GaussianMap u = saturateJoint(m, s, v, maxU, input ? Derivatives::Input : Derivatives::None);

  // C = s^{-1} cov(x, u) = [I Cv] R with R = Sj^{-1} cov([x; v], u).
  const Mat& R = u.C;
  GaussianMap g;
  g.M = u.M;
  g.S = u.S;
  g.C = R.topRows(D);
  g.C.noalias() += v.C * R.bottomRows(E);
  if (!input) return g;

  // Chain rule through the joint moments, for the three outputs at once.
  Sensitivity y = outputSensitivity(u, s, v.C);
  // Direct dependence on m and s through the x blocks of the joint moments.
  const auto addDirect = [&](const Mat& direct, Mat& dM, Mat& dS, Mat& dC) {
    dM += direct.topRows(E);
    dS += direct.middleRows(E, E * E);
    dC += direct.bottomRows(D * E);
  };
  chainProduct(y.z, v.dMdm, v.dSdm, v.dCdm, g.dMdm, g.dSdm, g.dCdm);
  addDirect(y.dx, g.dMdm, g.dSdm, g.dCdm);
  chainProduct(y.z, v.dMds, v.dSds, v.dCds, g.dMds, g.dSds, g.dCds);
  addDirect(y.xx, g.dMds, g.dSds, g.dCds);
  if (derivs == Derivatives::All) {
    chainProduct(y.z, v.dMdp, v.dSdp, v.dCdp, g.dMdp, g.dSdp, g.dCdp);
  }
  if (z != nullptr) *z = std::move(y.z);
  return g;
}

}  // namespace

SquashedPolicy::SquashedPolicy(std::unique_ptr<Policy> inner, Vec maxU)
    : inner_(std::move(inner)), maxU_(std::move(maxU)) {
  if (!inner_) throw InvalidArgument("squashed policy: the inner policy is missing");
  requireVectorSize(maxU_, inner_->outputDim(),
                    "squashed policy: maxU (one amplitude per control dimension)");
  requireFinite(maxU_, "squashed policy: maxU");
}

SquashedPolicy::SquashedPolicy(const SquashedPolicy& other)
    : Policy(other), inner_(other.inner_->clone()), maxU_(other.maxU_) {}

GaussianMap SquashedPolicy::doPredict(const Vec& m, const Mat& s, Derivatives derivs) const {
  return squash(m, s, inner_->predict(m, s, derivs), maxU_, derivs, nullptr);
}

GaussianMap SquashedPolicy::doPredictWithPullback(const Vec& m, const Mat& s, ParameterPullback& pullback) const {
  ParameterPullback inner;
  const GaussianMap v = inner_->predictWithPullback(m, s, inner);
  Mat z;
  GaussianMap g = squash(m, s, v, maxU_, Derivatives::Input, &z);
  const Index E = outputDim(), EE = E * E, DE = inputDim() * E;
  // w' z has the order of z's columns, [Mv; Cv; Sv]; the inner policy's weights are [M; S; C].
  pullback = [E, EE, DE, z = std::move(z), inner = std::move(inner)](const Vec& w) {
    const Vec wz = z.transpose() * w;
    Vec innerWeights(E + EE + DE);
    innerWeights << wz.head(E), wz.tail(EE), wz.segment(E, DE);
    return inner(innerWeights);
  };
  return g;
}

// For v ~ N(mu, sigma^2), E[sin(k v)] = exp(-k^2 sigma^2 / 2) sin(k mu) and likewise for cos, so
// with u = a sin v + b sin 3v (a = 9 maxU / 8, b = maxU / 8) and the products written as sums,
//   E[u]   = a e1 sin mu + b e9 sin 3mu,                     e_k = exp(-k sigma^2 / 2),
//   E[u^2] = a^2 (1 - e4 cos 2mu) / 2 + a b (e4 cos 2mu - e16 cos 4mu) + b^2 (1 - e36 cos 6mu) / 2.
Policy::PointControl SquashedPolicy::doPointControl(const Vec& x) const {
  const PointControl v = inner_->pointControl(x);
  PointControl u;
  u.mean.resize(outputDim());
  u.variance.resize(outputDim());
  for (Index e = 0; e < outputDim(); ++e) {
    const double mu = v.mean(e), var = v.variance(e);
    const double a = 9.0 * maxU_(e) / 8.0, b = maxU_(e) / 8.0;
    const auto decay = [var](double k) { return std::exp(-0.5 * k * var); };
    const double mean = a * decay(1) * std::sin(mu) + b * decay(9) * std::sin(3 * mu);
    const double c2 = decay(4) * std::cos(2 * mu);
    const double second = 0.5 * a * a * (1 - c2) + a * b * (c2 - decay(16) * std::cos(4 * mu)) +
                          0.5 * b * b * (1 - decay(36) * std::cos(6 * mu));
    u.mean(e) = mean;
    u.variance(e) = std::max(0.0, second - mean * mean);
  }
  return u;
}

}  // namespace pilco
