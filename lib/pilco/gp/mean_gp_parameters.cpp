// gp2d: derivatives of the mean-only GP's moments with respect to its own parameters
// (log-hyper-parameters, training inputs, training targets). The values and the derivatives
// with respect to the input distribution come from GpPredictor; this file adds dXdp.
//
// Notation for output a (n training points x_p, zeta_p = x_p - m, Lambda_a = diag(lambda_a),
// lambda_a = ell_a^2, Kse_a the SE kernel matrix, K_a = Kse_a + sn_a^2 I, beta_a = K_a^{-1} y_a):
//   A_a = (s + Lambda_a)^{-1},  t_ap = A_a zeta_p,
//   q_ap = sf_a^2 |Lambda_a|^{1/2} |s + Lambda_a|^{-1/2} exp(-zeta_p' t_ap / 2),
//   M_a = sum_p beta_ap q_ap,   V_a = sum_p beta_ap q_ap t_ap,
//   S_ab = F_ab - M_a M_b (+ 1e-6 on the diagonal),  F_ab = beta_a' Q_ab beta_b.
// With Psi = (s (Lambda_a^{-1} + Lambda_b^{-1}) + I)^{-1} s (symmetric) and
// y_pr = Psi (Lambda_a^{-1} zeta_p + Lambda_b^{-1} zeta_r):
//   log Q_ab(p, r) = log(sf_a^2 sf_b^2) - log|R|/2 - zeta_p' Lambda_a^{-1} zeta_p / 2
//                    - zeta_r' Lambda_b^{-1} zeta_r / 2 + (Lambda_a^{-1} zeta_p + ...)' y_pr / 2.
//
// Every derivative is a direct part (beta held fixed) plus the part through beta:
//   d beta_a = K_a^{-1} (d y_a - d K_a beta_a),
// so for an output quantity X with g = dX/d beta_a and w = K_a^{-1} g,
//   dX = w' d y_a - w' dK_a beta_a.
// The kernel derivatives are never formed as n x n x P arrays: with Kd_d = Kse o (x_d 1' - 1 x_d')
// (the kernel times the differences of the training inputs, kept per model),
//   w' (dK/dlog ell_d) beta = sum_pq w_p Kse_pq (x_pd - x_qd)^2 beta_q / lambda_d = w' H_d / lambda_d,
//   w' (dK/dx_pd) beta = -(w_p (Kd_d beta)_p + beta_p (Kd_d w)_p) / lambda_d,
// with the differences taken before the products: expanded (x_pd^2 (Kse beta)_p - ...) they
// cancel where Kse is nearly diagonal (short length-scales), and the direct derivatives of
// F_ab reduce to products of L = diag(beta_a) Q_ab diag(beta_b) with n x D matrices, i.e.
// O(n^2 D) per pair of outputs:
//   dF/d log ell_ad = (1/lambda_ad) sum_pr L_pr (Psi_dd + (zeta_pd - y_prd)^2)   (b: zeta_rd),
//   dF/d x_p = Lambda_a^{-1} sum_r L_pr (y_pr - zeta_p) + Lambda_b^{-1} sum_r L_rp (y_rp - zeta_p).
//
// Everything that depends on the model alone (the predictor, Kse, K^{-1}, Kd_d and
// H_d = Kd_d-weighted differences times beta) is computed once per model and kept in a small
// per-thread cache keyed by the model's values, so the many predictions of one policy
// evaluation (one per time step) share it; any change of the values recomputes it.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <memory>
#include <vector>

#include "pilco/core/check.hpp"
#include "pilco/core/cholesky.hpp"
#include "pilco/core/error.hpp"
#include "pilco/core/fast_exp.hpp"
#include "pilco/core/vectorize.hpp"
#include "pilco/gp/moment_matching.hpp"

namespace pilco {
namespace {

/// Quantities of one output that depend on the model only.
struct ModelTerms {
  Vec logEll;        ///< log length-scales, D
  Vec lambda;        ///< squared length-scales, D (infinite for a length-scale beyond 1e154)
  double sf2 = 0;
  double sn2 = 0;
  Vec beta;          ///< n, the predictor's K^{-1} y
  Mat kse;           ///< n x n SE kernel matrix without noise
  Mat invK;          ///< n x n, K^{-1} of K = Kse + sn^2 I (from its Cholesky factor)
  Vec B0;            ///< Kse beta
  /// Per input d, Kse o (x_d 1' - 1 x_d'): the kernel weighted by the differences of the
  /// training inputs. The derivatives through the length-scales and inputs are sums of kernel
  /// terms times such differences; written as x_pd (Kse v)_p - (Kse (v o x_d))_p they cancel
  /// at short length-scales, where Kse is nearly diagonal and both parts are x_pd Kse_pp v_p,
  /// and the cancellation, divided by lambda_d, swamps the result.
  std::vector<Mat> kd;
  Mat xB;            ///< n x D, sum_q Kse_pq beta_q (x_pd - x_qd)
  Mat H;             ///< n x D, sum_q Kse_pq beta_q (x_pd - x_qd)^2
};

/// The model-only part of the computation, with the values it was computed from.
struct ModelCache {
  Mat hyp, inputs, targets;
  std::vector<Mat> induce;
  std::unique_ptr<GpPredictor> predictor;
  std::vector<ModelTerms> terms;
};

bool sameValues(const Mat& a, const Mat& b) {
  return a.rows() == b.rows() && a.cols() == b.cols() &&
         (a.size() == 0 ||
          std::memcmp(a.data(), b.data(), static_cast<std::size_t>(a.size()) * sizeof(double)) == 0);
}

bool sameModel(const ModelCache& c, const GpModel& model) {
  if (!c.predictor || c.induce.size() != model.induce.size()) return false;
  for (std::size_t i = 0; i < c.induce.size(); ++i) {
    if (!sameValues(c.induce[i], model.induce[i])) return false;
  }
  return sameValues(c.hyp, model.hyp) && sameValues(c.inputs, model.inputs) &&
         sameValues(c.targets, model.targets);
}

ModelTerms modelTerms(const GpModel& model, const GpPredictor::Output& po, Index a) {
  const Index D = model.inputDim();
  const Mat& X = model.inputs;
  ModelTerms o;
  o.logEll = model.hyp.col(a).head(D);
  o.lambda = (2.0 * o.logEll).array().exp();
  o.sf2 = std::exp(2.0 * model.hyp(D, a));
  o.sn2 = std::exp(2.0 * model.hyp(D + 1, a));
  o.beta = po.beta;
  o.kse = seArdKernel(X, X, model.hyp.col(a));
  Mat kn = o.kse;
  kn.diagonal().array() += o.sn2;
  const RobustCholesky chol = robustCholesky(kn);
  o.invK = symmetricPart(chol.llt.solve(Mat::Identity(kn.rows(), kn.cols())));
  o.B0.noalias() = o.kse * o.beta;
  const Index n = X.rows();
  o.kd.resize(static_cast<std::size_t>(D));
  o.xB.resize(n, D);
  o.H.resize(n, D);
  for (Index d = 0; d < D; ++d) {
    Mat& kd = o.kd[static_cast<std::size_t>(d)];
    kd.resize(n, n);
    for (Index q = 0; q < n; ++q)
      kd.col(q) = o.kse.col(q).cwiseProduct((X.col(d).array() - X(q, d)).matrix());
    o.xB.col(d).noalias() = kd * o.beta;
    o.H.col(d).setZero();
    for (Index q = 0; q < n; ++q)
      o.H.col(d) += (o.beta(q) * kd.col(q).array() * (X.col(d).array() - X(q, d))).matrix();
  }
  return o;
}

/// The cached model-only terms for `model`, recomputed when its values differ from the cached
/// ones. Per thread, so concurrent predictions (also of different models) never share state;
/// the reference stays valid until the next call on the same thread.
const ModelCache& modelCache(const GpModel& model) {
  thread_local ModelCache cache;
  if (sameModel(cache, model)) return cache;
  cache.predictor.reset();  // invalid until complete (construction may throw)
  model.validate();
  auto predictor = std::make_unique<GpPredictor>(model, GpKind::MeanOnly);
  const auto& outs = predictor->outputs();
  if (static_cast<Index>(outs.size()) != model.outputDim()) {
    throw NumericalError("mean-only GP: predictor has an unexpected number of outputs");
  }
  std::vector<ModelTerms> terms;
  terms.reserve(outs.size());
  for (Index a = 0; a < model.outputDim(); ++a) {
    terms.push_back(modelTerms(model, outs[static_cast<std::size_t>(a)], a));
  }
  cache.hyp = model.hyp;
  cache.inputs = model.inputs;
  cache.targets = model.targets;
  cache.induce = model.induce;
  cache.terms = std::move(terms);
  cache.predictor = std::move(predictor);
  return cache;
}

/// Quantities of one output at the input distribution. They are computed in the coordinates
/// scaled by the length-scales, B = I + L^{-1} s L^{-1} (L = diag(ell)), so that they stay
/// finite where the mathematics does: a length-scale so long that ell^2 overflows makes the
/// kernel constant along that input, with A, t and q finite, and the products of lambda with
/// them, which the derivatives need, are formed from the scaled terms instead.
struct InputTerms {
  Mat A;     ///< (s + Lambda)^{-1} = L^{-1} B^{-1} L^{-1}, D x D
  Mat Binv;  ///< B^{-1}; lambda_i A_ij lambda_j = ell_i Binv_ij ell_j
  Mat t;     ///< n x D, row p = (A zeta_p)'
  Mat tl;    ///< n x D, t L (row p = (B^{-1} L^{-1} zeta_p)'): lambda_d t_pd^2 = tl_pd^2
  Vec q;     ///< n
  Vec bq;    ///< n, beta o q
  Vec invEll;  ///< D, 1 / ell
};

InputTerms inputTerms(const ModelTerms& o, const Mat& zeta, const Mat& s) {
  const Index D = s.rows();
  InputTerms it;
  it.invEll = (-o.logEll.array()).exp().matrix();
  Mat B = it.invEll.asDiagonal() * s * it.invEll.asDiagonal();
  B.diagonal().array() += 1.0;
  const Eigen::LLT<Mat> llt(B);  // I + L^{-1} s L^{-1} is positive definite
  if (llt.info() != Eigen::Success) throw NumericalError("mean-only GP: I + L^-1 s L^-1 is not positive definite");
  it.Binv = symmetricPart(llt.solve(Mat::Identity(D, D)));
  it.A = it.invEll.asDiagonal() * it.Binv * it.invEll.asDiagonal();
  const double logDetB = 2.0 * llt.matrixLLT().diagonal().array().log().sum();
  const double c = o.sf2 * std::exp(-0.5 * logDetB);  // sf^2 |Lambda|^{1/2} |s + Lambda|^{-1/2}
  const Mat zetaScaled = zeta * it.invEll.asDiagonal();
  it.tl.noalias() = zetaScaled * it.Binv;
  it.t = it.tl * it.invEll.asDiagonal();
  it.q = c * (-0.5 * (zetaScaled.array() * it.tl.array()).rowwise().sum()).exp();
  it.bq = o.beta.cwiseProduct(it.q);
  return it;
}

/// F_ab = beta_a' Q_ab beta_b and its direct derivatives (beta fixed).
struct PairTerms {
  double F = 0;
  Mat dFdX;     ///< n x D
  Vec dFdEllA;  ///< D, w.r.t. log ell_a
  Vec dFdEllB;  ///< D, w.r.t. log ell_b
  Vec Qbb;      ///< Q beta_b
  Vec Qtba;     ///< Q' beta_a
};

// Terms of the separable form below this size lose less than about 1e-11 of the exponent (as in
// moment_matching.cpp).
constexpr double kSeparableLimit = 1e5;

PairTerms directPairTerms(const ModelTerms& oa, const ModelTerms& ob, const Mat& X, const Mat& zeta,
                          const Mat& s);

PairTerms pairTerms(const ModelTerms& oa, const ModelTerms& ob, const Mat& X, const Mat& zeta, const Mat& s) {
  const Index D = s.rows(), n = zeta.rows();
  const bool same = &oa == &ob;  // a == b: Q is symmetric, and the b-side terms equal the a-side
  const Vec iLa = oa.lambda.cwiseInverse();
  const Vec iLb = ob.lambda.cwiseInverse();
  Mat R = s * (iLa + iLb).asDiagonal();
  R.diagonal().array() += 1.0;
  const Eigen::PartialPivLU<Mat> lu(R);
  const Mat psi = symmetricPart(lu.solve(s));
  const double detR = lu.determinant();

  const Mat za = zeta * iLa.asDiagonal();  // rows Lambda_a^{-1} zeta_p
  const Mat U = za * psi;                  // y_pr = U_p + W_r (as rows)
  const Vec ea = -0.5 * (zeta.array() * za.array()).rowwise().sum() +
                 0.5 * (za.array() * U.array()).rowwise().sum();
  Mat zbOwn, WOwn;
  Vec ebOwn;
  if (!same) {
    zbOwn = zeta * iLb.asDiagonal();
    WOwn = zbOwn * psi;
    ebOwn = -0.5 * (zeta.array() * zbOwn.array()).rowwise().sum() +
            0.5 * (zbOwn.array() * WOwn.array()).rowwise().sum();
  }
  const Mat& zb = same ? za : zbOwn;
  const Mat& W = same ? U : WOwn;
  const Vec& eb = same ? ea : ebOwn;
  // The separable exponent ea_p + eb_r + U_p . zb_r and the expanded sums below cancel terms of
  // the size of |zeta / ell|^2; where those are large (short length-scales, inputs far from the
  // centres) the pair is summed term by term instead.
  const double size = ea.cwiseAbs().maxCoeff() + eb.cwiseAbs().maxCoeff() +
                      U.rowwise().norm().maxCoeff() * zb.rowwise().norm().maxCoeff() +
                      (zeta.rowwise().norm().maxCoeff() + U.rowwise().norm().maxCoeff()) *
                          std::max(iLa.maxCoeff(), iLb.maxCoeff()) * zeta.rowwise().norm().maxCoeff();
  if (!(size < kSeparableLimit) || !std::isfinite(detR) || !(detR > 0)) return directPairTerms(oa, ob, X, zeta, s);

  // Q is the only n x n matrix; L = diag(beta_a) Q diag(beta_b) is only used through products
  // with Q.
  Mat Q(n, n);
  Q.noalias() = U * zb.transpose();
  const Vec ebc = (eb.array() + std::log(oa.sf2 * ob.sf2 / std::sqrt(detR))).matrix();
  expWithOffsetsInPlace(Q, ea, ebc);

  const Vec& ba = oa.beta;
  const Vec& bb = ob.beta;
  PairTerms pt;
  pt.Qbb.noalias() = Q * bb;
  if (same) {
    pt.Qtba = pt.Qbb;
  } else {
    pt.Qtba.noalias() = Q.transpose() * ba;
  }
  const Vec l1 = ba.cwiseProduct(pt.Qbb);    // L 1
  const Vec l1t = bb.cwiseProduct(pt.Qtba);  // L' 1
  pt.F = l1.sum();
  // LZ = L zeta, LW = L W = LZ Lambda_b^{-1} Psi (W = zeta Lambda_b^{-1} Psi), LtU = L' U;
  // with a == b, L is symmetric and LtU = LW.
  Mat LZ(n, D);
  LZ.noalias() = Q * (zeta.array().colwise() * bb.array()).matrix();
  LZ = LZ.array().colwise() * ba.array();
  Mat LW(n, D);
  LW.noalias() = LZ * (iLb.asDiagonal() * psi);
  Mat LtUOwn;
  if (!same) {
    LtUOwn.noalias() = Q.transpose() * (U.array().colwise() * ba.array()).matrix();
    LtUOwn = LtUOwn.array().colwise() * bb.array();
  }
  const Mat& LtU = same ? LW : LtUOwn;

  pt.dFdX = ((U - zeta).array().colwise() * l1.array() + LW.array()).matrix() * iLa.asDiagonal() +
            ((W - zeta).array().colwise() * l1t.array() + LtU.array()).matrix() * iLb.asDiagonal();

  pt.dFdEllA.resize(D);
  pt.dFdEllB.resize(D);
  for (Index d = 0; d < D; ++d) {
    const auto z = zeta.col(d).array();
    const auto u = U.col(d).array();
    const auto w = W.col(d).array();
    const double yy = (l1.array() * u.square()).sum() + (l1t.array() * w.square()).sum() +
                      2.0 * U.col(d).dot(LW.col(d));
    const double sumA = (l1.array() * z.square()).sum() -
                        2.0 * ((l1.array() * z * u).sum() + zeta.col(d).dot(LW.col(d))) + yy;
    const double sumB = (l1t.array() * z.square()).sum() -
                        2.0 * (U.col(d).dot(LZ.col(d)) + (l1t.array() * z * w).sum()) + yy;
    pt.dFdEllA(d) = iLa(d) * (psi(d, d) * pt.F + sumA);
    pt.dFdEllB(d) = iLb(d) * (psi(d, d) * pt.F + sumB);
  }
  return pt;
}

// The pair term by term, in forms without cancellation (the prediction's direct pair exponent):
// with Lambda_c = (Lambda_a^{-1} + Lambda_b^{-1})^{-1}, S_c = s + Lambda_c, g^2 = 1 / (lambda_a +
// lambda_b), alpha = lambda_b / (lambda_a + lambda_b) and Delta = x_r - x_p,
//   log Q_pr = log(sf_a^2 sf_b^2) - log|R| / 2 - |g o Delta|^2 / 2
//              - |S_c^{-1/2} (alpha o zeta_p + (1 - alpha) o zeta_r)|^2 / 2,
//   Lambda_a^{-1} (y_pr - zeta_p) = (diag(g^2) - diag(alpha) S_c^{-1} diag(1 - alpha)) Delta
//                                   - diag(alpha) S_c^{-1} zeta_p,
//   Lambda_b^{-1} (y_pr - zeta_r) = -(diag(g^2) - diag(1 - alpha) S_c^{-1} diag(alpha)) Delta
//                                   - diag(1 - alpha) S_c^{-1} zeta_r,
//   Lambda_a^{-1} Psi = diag(alpha) S_c^{-1} s (and 1 - alpha for b),
// (from R^{-1} = Lambda_c S_c^{-1} and Psi = R^{-1} s): every factor is bounded by the input
// distribution's scale, and the differences of the centres are formed before any scaling.
// O(n^2 D^2) per pair: only where the separable form would lose its digits.
PairTerms directPairTerms(const ModelTerms& oa, const ModelTerms& ob, const Mat& X, const Mat& zeta,
                          const Mat& s) {
  const Index D = s.rows(), n = zeta.rows();
  // Within [1e-300, 1e300] so that g and alpha stay defined (as the prediction keeps them).
  const Eigen::ArrayXd la = oa.lambda.array().max(1e-300).min(1e300);
  const Eigen::ArrayXd lb = ob.lambda.array().max(1e-300).min(1e300);
  const Eigen::ArrayXd lsum = la + lb;
  const Eigen::ArrayXd g2 = lsum.inverse();
  const Eigen::ArrayXd alpha = lb / lsum;
  const Eigen::ArrayXd beta1 = 1.0 - alpha;
  Mat Sc = s;
  Sc.diagonal() += (la * alpha).matrix();
  const Eigen::LLT<Mat> llt(Sc);
  if (llt.info() != Eigen::Success) throw NumericalError("mean-only GP: s + Lambda_c is not positive definite");
  const Mat ScInv = symmetricPart(llt.solve(Mat::Identity(D, D)));
  // log|R| = log|S_c| - sum log Lambda_c
  const double logDetR = 2.0 * llt.matrixLLT().diagonal().array().log().sum() - (la * alpha).log().sum();
  const double c0 = std::log(oa.sf2 * ob.sf2) - 0.5 * logDetR;
  const Mat Ma = Mat(g2.matrix().asDiagonal()) - alpha.matrix().asDiagonal() * ScInv * beta1.matrix().asDiagonal();
  const Mat Mb = Ma.transpose();
  const Mat taz = zeta * ScInv * alpha.matrix().asDiagonal();  // rows (diag(alpha) S_c^{-1} zeta_p)'
  const Mat tbz = zeta * ScInv * beta1.matrix().asDiagonal();
  const auto Lc = llt.matrixL();
  const Mat pa = Lc.solve(alpha.matrix().asDiagonal() * zeta.transpose()).transpose();  // rows S_c^{-1/2}-whitened
  const Mat pb = Lc.solve(beta1.matrix().asDiagonal() * zeta.transpose()).transpose();
  const Vec ScInvS = (ScInv * s).diagonal();
  const Eigen::ArrayXd hA = alpha * ScInvS.array();
  const Eigen::ArrayXd hB = beta1 * ScInvS.array();

  const Vec& ba = oa.beta;
  const Vec& bb = ob.beta;
  PairTerms pt;
  pt.dFdX.setZero(n, D);
  pt.dFdEllA.setZero(D);
  pt.dFdEllB.setZero(D);
  pt.Qbb.setZero(n);
  pt.Qtba.setZero(n);
  Vec delta(D), ua(D), ub(D);
  for (Index r = 0; r < n; ++r) {
    for (Index p = 0; p < n; ++p) {
      delta = (X.row(r) - X.row(p)).transpose();
      const double e = c0 - 0.5 * (g2 * delta.array().square()).sum() - 0.5 * (pa.row(p) + pb.row(r)).squaredNorm();
      const double q = std::exp(e);
      pt.Qbb(p) += q * bb(r);
      pt.Qtba(r) += q * ba(p);
      const double L = ba(p) * q * bb(r);
      if (L == 0.0) continue;
      pt.F += L;
      ua.noalias() = Ma * delta;
      ua -= taz.row(p).transpose();
      ub.noalias() = -(Mb * delta);
      ub -= tbz.row(r).transpose();
      pt.dFdX.row(p) += L * ua.transpose();
      pt.dFdX.row(r) += L * ub.transpose();
      pt.dFdEllA.array() += L * (hA + ua.array().square() * la);
      pt.dFdEllB.array() += L * (hB + ub.array().square() * lb);
    }
  }
  return pt;
}

/// What the parameter Jacobian and its contraction both start from: the model's cached terms,
/// the admitted input covariance, the inputs centred on the mean and each output's input terms,
/// with the layout of the parameter vector [vec(hyp), vec(inputs), vec(targets)].
struct AtInput {
  const ModelCache* cache = nullptr;
  Mat s;
  Mat zeta;
  std::vector<InputTerms> in;
  Index D = 0, E = 0, n = 0;
  Index inputCol0 = 0, targetCol0 = 0, size = 0;
  [[nodiscard]] Index hypCol(Index row, Index a) const { return row + a * (D + 2); }
};

AtInput atInput(const GpModel& model, const Vec& m, const Mat& sIn) {
  AtInput at;
  at.cache = &modelCache(model);  // validates the model when it is new
  requireVectorSize(m, model.inputDim(), "mean-only GP: input mean");
  Mat repaired;
  at.s = admitGaussian(m, sIn, "mean-only GP: input", repaired);
  at.D = model.inputDim();
  at.E = model.outputDim();
  at.n = model.size();
  at.inputCol0 = (at.D + 2) * at.E;
  at.targetCol0 = at.inputCol0 + at.n * at.D;
  at.size = at.targetCol0 + at.n * at.E;
  at.zeta = model.inputs.rowwise() - m.transpose();
  at.in.reserve(static_cast<std::size_t>(at.E));
  for (const ModelTerms& o : at.cache->terms) at.in.push_back(inputTerms(o, at.zeta, at.s));
  return at;
}

/// The columns of G (gradients with respect to beta) of S(a, b) and S(b, a): with
/// S_ab = beta_a' Q_ab beta_b - M_a M_b, dS_ab / dbeta_a = Q_ab beta_b - q_a M_b.
void setCovarianceGradients(const PairTerms& pt, const std::vector<InputTerms>& in, const Vec& M, Index D,
                            Index a, Index b, std::vector<Mat>& G) {
  const Vec& qa = in[static_cast<std::size_t>(a)].q;
  const Vec& qb = in[static_cast<std::size_t>(b)].q;
  if (a == b) {
    G[static_cast<std::size_t>(a)].col(1 + D + a) = 2.0 * (pt.Qbb - qa * M(a));
  } else {
    G[static_cast<std::size_t>(a)].col(1 + D + b) = pt.Qbb - qa * M(b);
    G[static_cast<std::size_t>(b)].col(1 + D + a) = pt.Qtba - qb * M(a);
  }
}

}  // namespace

GaussianMap meanGpPredictWithParameterDerivatives(const GpModel& model, const Vec& m,
                                                  const Mat& sIn) {
  const AtInput at = atInput(model, m, sIn);
  const Mat& s = at.s;
  const Mat& zeta = at.zeta;
  const std::vector<InputTerms>& in = at.in;
  const std::vector<ModelTerms>& terms = at.cache->terms;
  GaussianMap g = at.cache->predictor->predict(m, s, Derivatives::Input);

  const Index D = at.D, E = at.E, n = at.n, inputCol0 = at.inputCol0, targetCol0 = at.targetCol0, P = at.size;
  const auto hypCol = [&](Index row, Index a) { return at.hypCol(row, a); };
  const Mat& X = model.inputs;

  Mat dMdp = Mat::Zero(E, P);
  Mat dSdp = Mat::Zero(E * E, P);
  Mat dCdp = Mat::Zero(D * E, P);
  Vec M(E);

  // Gradients of every output quantity with respect to beta_a: columns [M_a, V(:, a), S(a, :)].
  const Index K = 1 + D + E;
  std::vector<Mat> G(static_cast<std::size_t>(E), Mat(n, K));

  // Direct parts of M and V.
  for (Index a = 0; a < E; ++a) {
    const InputTerms& it = in[static_cast<std::size_t>(a)];
    const Vec& bq = it.bq;
    M(a) = bq.sum();
    const Vec V = it.t.transpose() * bq;
    const Vec Vl = it.tl.transpose() * bq;  // L V
    // d log q_p / d log ell_d = 1 - lambda_d A_dd + lambda_d t_pd^2 = 1 - Binv_dd + tl_pd^2
    Mat gl = it.tl.array().square().matrix();
    gl.rowwise() += (Vec::Ones(D) - it.Binv.diagonal()).transpose();

    const RowVec dMdEll = bq.transpose() * gl;
    const Mat dVdEll = it.t.transpose() * (gl.array().colwise() * bq.array()).matrix();
    for (Index d = 0; d < D; ++d) {
      dMdp(a, hypCol(d, a)) = dMdEll(d);
      for (Index i = 0; i < D; ++i) {
        // lambda_d A_id V_d = (1 / ell_i) Binv_id (ell_d V_d)
        dCdp(i + a * D, hypCol(d, a)) = dVdEll(i, d) - 2.0 * it.invEll(i) * it.Binv(i, d) * Vl(d);
      }
    }
    dMdp(a, hypCol(D, a)) = 2.0 * M(a);
    for (Index i = 0; i < D; ++i) dCdp(i + a * D, hypCol(D, a)) = 2.0 * V(i);

    for (Index d = 0; d < D; ++d) {
      for (Index p = 0; p < n; ++p) {
        const Index col = inputCol0 + p + d * n;
        const double btd = bq(p) * it.t(p, d);
        dMdp(a, col) = -btd;
        for (Index i = 0; i < D; ++i) dCdp(i + a * D, col) = bq(p) * it.A(i, d) - btd * it.t(p, i);
      }
    }
    Mat& Ga = G[static_cast<std::size_t>(a)];
    Ga.col(0) = it.q;
    Ga.middleCols(1, D) = it.t.array().colwise() * it.q.array();
  }

  // Direct parts of S_ab = F_ab - M_a M_b, both rows (a, b) and (b, a).
  for (Index a = 0; a < E; ++a) {
    for (Index b = 0; b <= a; ++b) {
      const ModelTerms& oa = terms[static_cast<std::size_t>(a)];
      const ModelTerms& ob = terms[static_cast<std::size_t>(b)];
      const PairTerms pt = pairTerms(oa, ob, X, zeta, s);
      RowVec row = -M(b) * dMdp.row(a) - M(a) * dMdp.row(b);
      for (Index d = 0; d < D; ++d) {
        row(hypCol(d, a)) += pt.dFdEllA(d);
        row(hypCol(d, b)) += pt.dFdEllB(d);
        row.segment(inputCol0 + d * n, n) += pt.dFdX.col(d).transpose();
      }
      row(hypCol(D, a)) += 2.0 * pt.F;
      row(hypCol(D, b)) += 2.0 * pt.F;
      dSdp.row(a + b * E) = row;
      dSdp.row(b + a * E) = row;

      setCovarianceGradients(pt, in, M, D, a, b, G);
    }
  }

  // Parts through beta_a: dX = w' (dy_a - dK_a beta_a), w = K_a^{-1} dX/dbeta_a.
  for (Index a = 0; a < E; ++a) {
    const ModelTerms& o = terms[static_cast<std::size_t>(a)];
    const Mat& Ga = G[static_cast<std::size_t>(a)];
    Mat Wt(n, K);  // K^{-1} G: one product with the cached inverse instead of two solves
    Wt.noalias() = o.invK * Ga;
    Mat WtH(K, D);
    WtH.noalias() = Wt.transpose() * o.H;
    Mat KdW(n, K * D);  // [kd_1 Wt, ..., kd_D Wt]: sum_q Kse_pq (x_pd - x_qd) Wt_qk
    for (Index d = 0; d < D; ++d) KdW.middleCols(d * K, K).noalias() = o.kd[static_cast<std::size_t>(d)] * Wt;
    const Vec WtB0 = Wt.transpose() * o.B0;
    const Vec WtBeta = Wt.transpose() * o.beta;

    for (Index k = 0; k < K; ++k) {
      // The row(s) of dXdp that quantity k of G feeds: M_a, V(k-1, a) or S(a, b) and S(b, a).
      Index row0 = 0, row1 = -1;
      Mat* dst = nullptr;
      if (k == 0) {
        dst = &dMdp;
        row0 = a;
      } else if (k <= D) {
        dst = &dCdp;
        row0 = k - 1 + a * D;
      } else {
        const Index b = k - 1 - D;
        dst = &dSdp;
        row0 = a + b * E;
        if (b != a) row1 = b + a * E;
      }
      const auto add = [&](Index col, double v) {
        (*dst)(row0, col) += v;
        if (row1 >= 0) (*dst)(row1, col) += v;
      };
      for (Index p = 0; p < n; ++p) add(targetCol0 + p + a * n, Wt(p, k));
      for (Index d = 0; d < D; ++d) add(hypCol(d, a), -WtH(k, d) / o.lambda(d));
      add(hypCol(D, a), -2.0 * WtB0(k));
      add(hypCol(D + 1, a), -2.0 * o.sn2 * WtBeta(k));
      for (Index d = 0; d < D; ++d) {
        const double il = 1.0 / o.lambda(d);
        for (Index p = 0; p < n; ++p) {
          add(inputCol0 + p + d * n,
              (Wt(p, k) * o.xB(p, d) + o.beta(p) * KdW(p, d * K + k)) * il);
        }
      }
    }
  }

  g.dMdp = std::move(dMdp);
  g.dSdp = std::move(dSdp);
  g.dCdp = std::move(dCdp);
  return g;
}

Vec meanGpParameterGradient(const GpModel& model, const Vec& m, const Mat& sIn, const Vec& wM,
                            const Mat& wS, const Mat& wC) {
  const AtInput at = atInput(model, m, sIn);
  const Mat& s = at.s;
  const Mat& zeta = at.zeta;
  const std::vector<InputTerms>& in = at.in;
  const std::vector<ModelTerms>& terms = at.cache->terms;
  const Index D = at.D, E = at.E, n = at.n, inputCol0 = at.inputCol0;
  const auto hypCol = [&](Index row, Index a) { return at.hypCol(row, a); };
  const Mat& X = model.inputs;
  requireVectorSize(wM, E, "mean-only GP: weights of M");
  requireSize(wS, E, E, "mean-only GP: weights of S");
  requireSize(wC, D, E, "mean-only GP: weights of C");
  Vec M(E);
  for (Index a = 0; a < E; ++a) M(a) = in[static_cast<std::size_t>(a)].bq.sum();

  Vec grad = Vec::Zero(at.size);
  auto inputGrad = grad.segment(inputCol0, n * D);  // column-major n x D
  // sum_ab wS_ab dS_ab = sum_ab wS_ab dF_ab - sum_a dM_a sum_b (wS_ab + wS_ba) M_b: the direct
  // parts of M enter with these weights.
  const Mat wSym = wS + wS.transpose();
  const Vec cM = wM - wSym * M;

  // Weights of the columns of G_a (gradients with respect to beta_a: [M_a, V(:, a), S(a, :)]).
  const Index K = 1 + D + E;
  std::vector<Vec> omega(static_cast<std::size_t>(E), Vec(K));
  std::vector<Mat> G(static_cast<std::size_t>(E), Mat(n, K));

  // Direct parts of M and V (= C).
  for (Index a = 0; a < E; ++a) {
    const InputTerms& it = in[static_cast<std::size_t>(a)];
    const Vec& bq = it.bq;
    const Vec wc = wC.col(a);
    const Vec V = it.t.transpose() * bq;
    const Vec Vl = it.tl.transpose() * bq;
    Mat gl = it.tl.array().square().matrix();
    gl.rowwise() += (Vec::Ones(D) - it.Binv.diagonal()).transpose();
    const RowVec dMdEll = bq.transpose() * gl;
    // sum_i wc_i dV_i/dlog ell_d = sum_p bq_p gl_pd (t wc)_p
    const Vec tw = it.t * wc;
    const RowVec dVwdEll = (bq.cwiseProduct(tw)).transpose() * gl;
    const Vec invEllW = it.invEll.cwiseProduct(wc);
    for (Index d = 0; d < D; ++d) {
      grad(hypCol(d, a)) += cM(a) * dMdEll(d) + dVwdEll(d) - 2.0 * invEllW.dot(it.Binv.col(d)) * Vl(d);
    }
    grad(hypCol(D, a)) += 2.0 * cM(a) * M(a) + 2.0 * wc.dot(V);
    // dM/dx_pd = -bq_p t_pd; dV_i/dx_pd = bq_p A_id - bq_p t_pd t_pi
    const RowVec Aw = wc.transpose() * it.A;
    for (Index d = 0; d < D; ++d) {
      inputGrad.segment(d * n, n).array() +=
          bq.array() * (Aw(d) - it.t.col(d).array() * (cM(a) + tw.array()));
    }
    Mat& Ga = G[static_cast<std::size_t>(a)];
    Ga.col(0) = it.q;
    Ga.middleCols(1, D) = it.t.array().colwise() * it.q.array();
    Vec& om = omega[static_cast<std::size_t>(a)];
    om(0) = wM(a);
    om.segment(1, D) = wc;
  }

  // Direct parts of F_ab (rows (a, b) and (b, a) are equal).
  for (Index a = 0; a < E; ++a) {
    for (Index b = 0; b <= a; ++b) {
      const ModelTerms& oa = terms[static_cast<std::size_t>(a)];
      const ModelTerms& ob = terms[static_cast<std::size_t>(b)];
      const PairTerms pt = pairTerms(oa, ob, X, zeta, s);
      const double w = a == b ? wS(a, a) : wSym(a, b);
      for (Index d = 0; d < D; ++d) {
        grad(hypCol(d, a)) += w * pt.dFdEllA(d);
        grad(hypCol(d, b)) += w * pt.dFdEllB(d);
        inputGrad.segment(d * n, n) += w * pt.dFdX.col(d);
      }
      grad(hypCol(D, a)) += 2.0 * w * pt.F;
      grad(hypCol(D, b)) += 2.0 * w * pt.F;

      setCovarianceGradients(pt, in, M, D, a, b, G);
      omega[static_cast<std::size_t>(a)](1 + D + b) = w;
      omega[static_cast<std::size_t>(b)](1 + D + a) = w;
    }
  }

  // Parts through beta_a: g' dbeta_a = w' (dy_a - dK_a beta_a), w = K_a^{-1} G_a omega_a.
  for (Index a = 0; a < E; ++a) {
    const ModelTerms& o = terms[static_cast<std::size_t>(a)];
    const Vec ga = G[static_cast<std::size_t>(a)] * omega[static_cast<std::size_t>(a)];
    Vec w(n);
    w.noalias() = o.invK * ga;
    grad.segment(at.targetCol0 + a * n, n) += w;
    const RowVec wH = w.transpose() * o.H;
    for (Index d = 0; d < D; ++d) grad(hypCol(d, a)) -= wH(d) / o.lambda(d);
    grad(hypCol(D, a)) -= 2.0 * w.dot(o.B0);
    grad(hypCol(D + 1, a)) -= 2.0 * o.sn2 * w.dot(o.beta);
    Vec kdw(n);
    for (Index d = 0; d < D; ++d) {
      kdw.noalias() = o.kd[static_cast<std::size_t>(d)] * w;
      inputGrad.segment(d * n, n).array() +=
          (w.array() * o.xB.col(d).array() + o.beta.array() * kdw.array()) / o.lambda(d);
    }
  }
  return grad;
}

}  // namespace pilco
