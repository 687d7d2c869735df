#include <vector>

#include "pilco/core/check.hpp"
#include "pilco/core/error.hpp"
#include "pilco/core/vectorize.hpp"
#include "pilco/moments/saturation.hpp"
#include "pilco/policy/policy.hpp"

namespace pilco {
namespace {

/// Derivatives of the joint moments of z = [x; v] with respect to one set of variables.
struct JointDerivatives {
  Mat dM;  ///< F x k
  Mat dS;  ///< F^2 x k
};

/// Joint mean [m; Mv] and covariance [[s, s Cv], [Cv' s, Sv]] differentiated along k variables,
/// given the inner policy's derivatives dMv, dSv, dCv along them. `wrt` says whether the
/// variables are m (identity in the x block of the mean), s (identity in the x block of the
/// covariance, and ds Cv in the cross block) or parameters (neither).
enum class Wrt { Mean, Covariance, Params };

JointDerivatives jointDerivatives(Wrt wrt, const Mat& s, const Mat& Cv, const Mat& dMv,
                                  const Mat& dSv, const Mat& dCv) {
  const Index D = s.rows(), E = Cv.cols(), F = D + E, k = dMv.cols();
  JointDerivatives j{Mat::Zero(F, k), Mat::Zero(F * F, k)};
  j.dM.bottomRows(E) = dMv;
  if (wrt == Wrt::Mean) j.dM.topRows(D).setIdentity();

  for (Index c = 0; c < k; ++c) {
    // Cross block q = s Cv: dq = s dCv (+ ds Cv for the covariance, ds = (E_kl + E_lk) / 2).
    Mat dq = s * unvec(dCv.col(c), D, E);
    if (wrt == Wrt::Covariance) {
      const Index kk = c % D, ll = c / D;
      dq.row(kk) += 0.5 * Cv.row(ll);
      dq.row(ll) += 0.5 * Cv.row(kk);
      j.dS(vecIndex(kk, ll, F), c) += 0.5;
      j.dS(vecIndex(ll, kk, F), c) += 0.5;
    }
    for (Index e = 0; e < E; ++e) {
      for (Index i = 0; i < D; ++i) {
        j.dS(vecIndex(i, D + e, F), c) = dq(i, e);
        j.dS(vecIndex(D + e, i, F), c) = dq(i, e);
      }
      for (Index f = 0; f < E; ++f) j.dS(vecIndex(D + e, D + f, F), c) = dSv(vecIndex(e, f, E), c);
    }
  }
  return j;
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
  const Index D = inputDim(), E = outputDim(), F = D + E;
  const GaussianMap v = inner_->predict(m, s, derivs);

  // Joint Gaussian of [x; v]: cov(x, v) = s Cv.
  Vec Mj(F);
  Mj << m, v.M;
  Mat Sj(F, F);
  const Mat q = s * v.C;
  Sj.topLeftCorner(D, D) = s;
  Sj.topRightCorner(D, E) = q;
  Sj.bottomLeftCorner(E, D) = q.transpose();
  Sj.bottomRightCorner(E, E) = v.S;
  std::vector<Index> idx(static_cast<std::size_t>(E));
  for (Index e = 0; e < E; ++e) idx[static_cast<std::size_t>(e)] = D + e;

  const bool input = derivs != Derivatives::None;
  const GaussianMap u =
      saturate(Mj, Sj, idx, maxU_, input ? Derivatives::Input : Derivatives::None);

  // C = s^{-1} cov(x, u) = [I Cv] R with R = Sj^{-1} cov([x; v], u).
  const Mat& R = u.C;
  GaussianMap g;
  g.M = u.M;
  g.S = u.S;
  g.C = R.topRows(D) + v.C * R.bottomRows(E);
  if (!input) return g;

  // Chain rule through the joint moments; dC = [I Cv] dR + dCv R_v.
  const auto chain = [&](const JointDerivatives& j, const Mat& dCv, Mat& dM, Mat& dS, Mat& dC) {
    dM = u.dMdm * j.dM + u.dMds * j.dS;
    dS = u.dSdm * j.dM + u.dSds * j.dS;
    const Mat dR = u.dCdm * j.dM + u.dCds * j.dS;
    dC.resize(D * E, j.dM.cols());
    for (Index c = 0; c < j.dM.cols(); ++c) {
      const Mat dRc = unvec(dR.col(c), F, E);
      const Mat dCc =
          dRc.topRows(D) + v.C * dRc.bottomRows(E) + unvec(dCv.col(c), D, E) * R.bottomRows(E);
      dC.col(c) = vec(dCc);
    }
  };
  chain(jointDerivatives(Wrt::Mean, s, v.C, v.dMdm, v.dSdm, v.dCdm), v.dCdm, g.dMdm, g.dSdm,
        g.dCdm);
  chain(jointDerivatives(Wrt::Covariance, s, v.C, v.dMds, v.dSds, v.dCds), v.dCds, g.dMds,
        g.dSds, g.dCds);
  if (derivs == Derivatives::All) {
    chain(jointDerivatives(Wrt::Params, s, v.C, v.dMdp, v.dSdp, v.dCdp), v.dCdp, g.dMdp,
          g.dSdp, g.dCdp);
  }
  return g;
}

}  // namespace pilco
