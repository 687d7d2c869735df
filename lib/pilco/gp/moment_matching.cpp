#include "pilco/gp/moment_matching.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "pilco/core/check.hpp"
#include "pilco/core/cholesky.hpp"
#include "pilco/core/error.hpp"
#include "pilco/core/fast_exp.hpp"
#include "pilco/core/parallel.hpp"
#include "pilco/core/vectorize.hpp"
#include "pilco/gp/internal/pair_sums.hpp"

namespace pilco {
namespace {

// Jitter of the inducing-point kernel matrix, as in the original FITC code (absolute).
constexpr double kInducingRidge = 1e-6;

// Threads pay off once the n_a x n_b terms of a pair outweigh handing out the tasks: from
// 64 x 64 for the values alone, and from 32 x 32 for the values with derivatives, whose D x D
// sums per pair add to each task (at n = 40 the cart-pole's prediction takes 68 instead of
// 78 us on two threads; pilco_bench --call gp).
constexpr Index kParallelWork = 64 * 64;
constexpr Index kParallelPairsWithDerivativesWork = 32 * 32;

GpPredictor::Output fullOutput(const GpModel& model, Index a, bool withUncertainty) {
  GpPredictor::Output out;
  const Index D = model.inputDim();
  const Vec h = model.hyp.col(a);
  out.centres = model.inputs;
  out.logEll = h.head(D);
  out.logSf = h(D);
  Mat K = seArdKernel(model.inputs, model.inputs, h);
  K.diagonal().array() += std::exp(2.0 * h(D + 1));
  const RobustCholesky chol = robustCholesky(K);
  out.beta = chol.llt.solve(model.targets.col(a));
  if (withUncertainty) out.invK = chol.llt.solve(Mat::Identity(K.rows(), K.cols()));
  return out;
}

// FITC posterior in the inducing space: with Kmm = L L', V = L^{-1} Kmn,
// Gamma = diag(Knn - Qnn) + sn^2 and A = I + V Gamma^{-1} V', the FITC predictive mean is
// k_m(x)' beta with beta = L^{-T} A^{-1} V Gamma^{-1} y, and its variance
// k(x,x) - k_m(x)' (Kmm^{-1} - B^{-1}) k_m(x) with B^{-1} = L^{-T} A^{-1} L^{-1}.
GpPredictor::Output sparseOutput(const GpModel& model, Index a) {
  GpPredictor::Output out;
  const Index D = model.inputDim();
  const Vec h = model.hyp.col(a);
  const Mat& induce = model.induce[std::min<std::size_t>(static_cast<std::size_t>(a), model.induce.size() - 1)];
  const Index np = induce.rows();
  out.centres = induce;
  out.logEll = h.head(D);
  out.logSf = h(D);
  const double sf2 = std::exp(2.0 * h(D));
  const double sn2 = std::exp(2.0 * h(D + 1));

  Mat Kmm = seArdKernel(induce, induce, h);
  Kmm.diagonal().array() += kInducingRidge;
  const Mat Kmn = seArdKernel(induce, model.inputs, h);
  const RobustCholesky cholKmm = robustCholesky(Kmm);
  const auto L = cholKmm.llt.matrixL();
  const Mat V = L.solve(Kmn);
  const Eigen::ArrayXd gamma = sf2 - V.colwise().squaredNorm().transpose().array() + sn2;
  const Mat Vs = V.array().rowwise() / gamma.sqrt().transpose();  // V Gamma^{-1/2}
  Mat A = Vs * Vs.transpose();
  A.diagonal().array() += 1.0;
  const RobustCholesky cholA = robustCholesky(A);
  const Vec w = V * (model.targets.col(a).array() / gamma).matrix();
  out.beta = L.transpose().solve(cholA.llt.solve(w));
  // Kmm^{-1} - B^{-1} = L^{-T} (I - A^{-1}) L^{-1}
  Mat middle = -cholA.llt.solve(Mat::Identity(np, np));
  middle.diagonal().array() += 1.0;
  const Mat Linv = L.solve(Mat::Identity(np, np));
  out.invK = Linv.transpose() * middle * Linv;
  out.invK = 0.5 * (out.invK + out.invK.transpose());
  return out;
}

}  // namespace

GpPredictor::GpPredictor(const GpModel& model, GpKind kind) : kind_(kind) {
  model.validate();
  if (kind_ == GpKind::Sparse && !model.sparse()) kind_ = GpKind::Full;
  D_ = model.inputDim();
  E_ = model.outputDim();
  out_.reserve(static_cast<std::size_t>(E_));
  for (Index a = 0; a < E_; ++a) {
    switch (kind_) {
      case GpKind::Full: out_.push_back(fullOutput(model, a, true)); break;
      case GpKind::MeanOnly: out_.push_back(fullOutput(model, a, false)); break;
      case GpKind::Sparse: out_.push_back(sparseOutput(model, a)); break;
    }
    if (kind_ != GpKind::MeanOnly) {
      const Output& o = out_.back();
      diagWeights_.push_back(o.beta * o.beta.transpose() - o.invK);
    }
  }
}

Mat GpPredictor::mean(const Mat& x) const {
  requireSize(x, x.rows(), D_, "GP test inputs");
  requireFinite(x, "GP test inputs");
  Mat out(x.rows(), E_);
  for (Index a = 0; a < E_; ++a) {
    const Output& o = out_[static_cast<std::size_t>(a)];
    Vec h(D_ + 1);
    h << o.logEll, o.logSf;
    out.col(a) = seArdKernel(x, o.centres, h) * o.beta;
  }
  return out;
}

namespace {

// Per-output quantities of the mean step, kept for the covariance step.
struct OutputTerms {
  Mat zeta;          // n x D, centres - m'
  Mat zetaScaled;    // n x D, zeta Lambda^{-1}
  Vec logK;          // n, 2 log sf - |zeta Lambda^{-1/2}|^2 / 2
  Mat T;             // n x D, rows ((s + Lambda)^{-1} zeta_p)'
  Vec lb;            // n, beta_p q_p
  Mat A;             // D x D, (s + Lambda)^{-1}
  Eigen::ArrayXd lambda;     // D, squared length-scales
  Eigen::ArrayXd invLambda;  // D
  double logSf = 0;
  const Mat* centres = nullptr;  // n x D
};

// Derivatives of a non-central second moment E[f_a f_b] for one pair of outputs.
struct PairTerms {
  double value = 0.0;
  Vec dm;  // D
  Mat ds;  // D x D (symmetric)
};

// Sums over the kernel terms Q(i, j) of one pair of outputs, weighted by Omega = W .* Q: the
// total, the row sums r, the column sums c and Omega Z (Z: the second output's inputs, scaled).
// Q is formed in blocks of columns and consumed while the block is in cache, so the n x n terms
// are never stored whole; on the diagonal pair (Q and W symmetric) only the blocks on and above
// the diagonal are formed.
struct PairSums {
  double value = 0.0;
  Vec r, c;    // row and column sums of Omega
  Mat OmegaZ;  // Omega Z, n_a x D
};

constexpr Index kColumnBlock = 64;

// The exponent of Q(i, j) = E[k_a(x, x_i) k_b(x, x_j)] for x ~ N(m, s), in one of two forms.
//  Separable: u_i + w_j + A_i . B_j, one matrix product per block. Its three terms are each of
//    the size of |zeta / ell|^2 and cancel to the exponent, so this is exact only while they
//    are moderate.
//  Direct (the product of the two Gaussians, then its expectation):
//      c0 - |(x_a,i - x_b,j) o g|^2 / 2 - |L^{-1} (alpha o zeta_a,i + (1 - alpha) o zeta_b,j)|^2 / 2,
//    g = (Lambda_a + Lambda_b)^{-1/2}, alpha = Lambda_b / (Lambda_a + Lambda_b) in [0, 1],
//    L L' = s + (Lambda_a^{-1} + Lambda_b^{-1})^{-1}, x the centres and zeta = x - m. Both parts
//    are sums of squares of differences formed before scaling and squaring: no cancellation at
//    any length-scale (centres closer than a length-scale keep their digits), O(n^2 D) per pair.
struct PairExponent {
  bool separable = true;
  Mat A, B;  // separable: n_a x D, n_b x D
  Vec u, w;
  const Mat* xa = nullptr;  // direct: the centres, n_a x D and n_b x D
  const Mat* xb = nullptr;
  Eigen::ArrayXd g;
  Mat pa, pb;  // direct: rows (L^{-1} (alpha o zeta_a,i))' and (L^{-1} ((1 - alpha) o zeta_b,j))'
  double c0 = 0;

  // Q(0..rows-1, j0..j0+cols-1) into E (rows x cols).
  void block(Index rows, Index j0, Index cols, Mat& E) const {
    E.resize(rows, cols);
    if (separable) {
      E.noalias() = A.topRows(rows) * B.middleRows(j0, cols).transpose();
      expWithOffsetsInPlace(E, u.head(rows), w.segment(j0, cols));
      return;
    }
    E.setZero();
    const Index D = g.size();
    for (Index j = 0; j < cols; ++j) {
      auto e = E.col(j).array();
      for (Index k = 0; k < D; ++k) {
        e += ((xa->col(k).head(rows).array() - (*xb)(j0 + j, k)) * g(k)).square();
        e += (pa.col(k).head(rows).array() + pb(j0 + j, k)).square();
      }
      e = c0 - 0.5 * e;
    }
    expInPlace(E.data(), E.size());
  }
};

// Terms of the separable form below this size lose less than about 1e-11 of the exponent, so
// of each kernel term's relative accuracy.
constexpr double kSeparableLimit = 1e5;

// Off-diagonal pair: W = beta_a beta_b'.
void offDiagonalSums(const PairExponent& q, const Mat& Z, const Vec& betaA, const Vec& betaB,
                     bool derivs, PairSums& out, Mat& E) {
  // Z is the exponent's B on the separable path, so the fused pass gives Omega Z as well.
  if (q.separable && internal::fusedSeparableSums(q.A, q.u, q.B, q.w, betaA, betaB, derivs,
                                                  out.value, out.r, out.c, out.OmegaZ)) {
    return;
  }
  const Index na = betaA.size(), nb = betaB.size(), D = Z.cols();
  Mat prod, rhs;  // Q [beta_b, diag(beta_b) Z]
  if (derivs) {
    prod.setZero(na, D + 1);
    rhs.resize(nb, D + 1);
    rhs.col(0) = betaB;
    rhs.rightCols(D) = betaB.asDiagonal() * Z;
    out.c.resize(nb);
  }
  double value = 0.0;
  for (Index j0 = 0; j0 < nb; j0 += kColumnBlock) {
    const Index cols = std::min(kColumnBlock, nb - j0);
    q.block(na, j0, cols, E);
    const Vec cBlock = betaB.segment(j0, cols).cwiseProduct(E.transpose() * betaA);
    value += cBlock.sum();
    if (!derivs) continue;
    out.c.segment(j0, cols) = cBlock;
    prod.noalias() += E * rhs.middleRows(j0, cols);
  }
  out.value = value;
  if (!derivs) return;
  out.r = betaA.cwiseProduct(prod.col(0));
  out.OmegaZ = betaA.asDiagonal() * prod.rightCols(D);
}

// Diagonal pair: W = beta beta' - K^{-1} (symmetric), both sides from the same output.
void diagonalSums(const PairExponent& q, const Mat& Z, const Mat& W, bool derivs, PairSums& out,
                  Mat& E) {
  if (q.separable && internal::fusedSymmetricSums(q.A, q.u, q.B, q.w, W, derivs, out.value, out.r,
                                                  out.OmegaZ)) {
    out.c = out.r;
    return;
  }
  const Index n = Z.rows(), D = Z.cols();
  Mat prod, rhs;  // Omega [1, Z]
  if (derivs) {
    prod.setZero(n, D + 1);
    rhs.resize(n, D + 1);
    rhs.col(0).setOnes();
    rhs.rightCols(D) = Z;
  }
  double value = 0.0;
  for (Index j0 = 0; j0 < n; j0 += kColumnBlock) {
    const Index cols = std::min(kColumnBlock, n - j0);
    const Index rows = j0 + cols;  // rows 0..j0-1 above the diagonal block, then the block
    q.block(rows, j0, cols, E);
    E.array() *= W.block(0, j0, rows, cols).array();
    const double above = E.topRows(j0).sum();
    value += E.sum() + above;  // the part above the diagonal block stands for its mirror too
    if (!derivs) continue;
    prod.topRows(rows).noalias() += E * rhs.middleRows(j0, cols);
    if (j0 > 0) prod.middleRows(j0, cols).noalias() += E.topRows(j0).transpose() * rhs.topRows(j0);
  }
  out.value = value;
  if (!derivs) return;
  out.r = prod.col(0);
  out.c = out.r;
  out.OmegaZ = prod.rightCols(D);
}

// E[f_a f_b] = sum_pr W_pr Q_pr with W = beta_a beta_b' for a != b, and W = beta beta' - K^{-1}
// (full, precomputed) on the diagonal pair. With R = s (Lambda_a^{-1} + Lambda_b^{-1}) + I and
// y_pr = R^{-T} (Lambda_a^{-1} zeta_p + Lambda_b^{-1} zeta_r) = Y_a zeta_p + Y_b zeta_r:
//   dE/dm = sum_pr Omega_pr y_pr,
//   dE/ds = sum_pr Omega_pr (y_pr y_pr' - (Lambda_a^{-1} + Lambda_b^{-1}) R^{-1}) / 2,   Omega = W .* Q,
// which reduce to the row sums r and column sums c of Omega and the product Omega zeta_b:
// O(n^2 D) in all. Y_a = R^{-T} Lambda_a^{-1} stays of the size of s^{-1} however small the
// length-scales, where zeta Lambda^{-1} alone would overflow.
// Storage of one pair's intermediate terms, kept per thread: the many predictions of a policy
// evaluation reuse it instead of allocating it for every pair of every step (the products
// themselves are the same).
struct PairWorkspace {
  Eigen::ArrayXd lambdaSum;
  Mat R, Rinv, Xi;
  Eigen::PartialPivLU<Mat> luR;
  Vec quadA;
  PairExponent q;
  PairSums sums;
  Mat E;  // a block of kernel terms
};

void pairMoment(const OutputTerms& ta, const OutputTerms& tb, const Vec& betaA, const Vec& betaB,
                const Mat* weights, const Mat& s, bool derivs, PairWorkspace& ws, PairTerms& out) {
  ws.lambdaSum = ta.invLambda + tb.invLambda;
  const Eigen::ArrayXd& lambdaSum = ws.lambdaSum;
  ws.R = s * lambdaSum.matrix().asDiagonal();
  ws.R.diagonal().array() += 1.0;
  ws.luR.compute(ws.R);
  const Eigen::PartialPivLU<Mat>& luR = ws.luR;
  ws.Rinv = luR.inverse();
  const Mat& Rinv = ws.Rinv;
  // log |R|^{-1/2}: as the original computes it on the separable path (the covariances of
  // nearly known outputs are differences of terms 1e8 times their size, so even this rounding
  // shows in the last digits the reference vectors check); from the factors on the direct path,
  // where |R| itself overflows (|R| > 0: R is similar to I + Lambda^{1/2} s Lambda^{1/2}).
  const auto logTFactors = [&] { return -0.5 * luR.matrixLU().diagonal().array().abs().log().sum(); };
  const double det = luR.determinant();
  const double logT = std::isfinite(det) && det > 0 ? std::log(1.0 / std::sqrt(det)) : logTFactors();
  PairExponent& q = ws.q;
  {
    Mat& Xi = ws.Xi;
    Xi.noalias() = Rinv * s;  // R^{-1} s, symmetric
    Xi = 0.5 * (Xi + Xi.transpose());
    q.A.noalias() = ta.zetaScaled * Xi;
    ws.quadA = 0.5 * (q.A.array() * ta.zetaScaled.array()).rowwise().sum().matrix();
    const Vec& quadA = ws.quadA;
    const Vec quadB = 0.5 * ((tb.zetaScaled * Xi).array() * tb.zetaScaled.array()).rowwise().sum().matrix();
    q.u = ta.logK + quadA;
    q.w = (tb.logK + quadB).array() + logT;
    q.B = tb.zetaScaled;
    // The size of the terms before they cancel.
    const double scale = ta.logK.cwiseAbs().maxCoeff() + quadA.cwiseAbs().maxCoeff() +
                         tb.logK.cwiseAbs().maxCoeff() + quadB.cwiseAbs().maxCoeff() +
                         q.A.rowwise().norm().maxCoeff() * q.B.rowwise().norm().maxCoeff();
    q.separable = scale < kSeparableLimit;  // false for NaN and Inf too
  }
  if (!q.separable) {
    const Eigen::ArrayXd lsum = ta.lambda + tb.lambda;
    q.g = lsum.rsqrt();
    const Eigen::ArrayXd alpha = tb.lambda / lsum;
    Mat sc = s;
    sc.diagonal() += (ta.lambda * alpha).matrix();  // Lambda_a Lambda_b / (Lambda_a + Lambda_b)
    const Eigen::LLT<Mat> llt(sc);
    if (llt.info() != Eigen::Success) throw NumericalError("GP prediction: s + Lambda_c is not positive definite");
    q.xa = ta.centres;
    q.xb = tb.centres;
    q.pa = llt.matrixL().solve(alpha.matrix().asDiagonal() * ta.zeta.transpose()).transpose();
    q.pb = llt.matrixL().solve((1.0 - alpha).matrix().asDiagonal() * tb.zeta.transpose()).transpose();
    q.c0 = 2.0 * ta.logSf + 2.0 * tb.logSf + logTFactors();
    q.A.resize(0, 0);
    q.B.resize(0, 0);
  }

  // The derivative sums need Omega times the second output's scaled inputs: zeta Lambda^{-1}
  // (separable form, as R^{-T} multiplies it below) or zeta (direct form, where
  // zeta Lambda^{-1} may overflow and Y = R^{-T} Lambda^{-1} is formed first).
  const Mat& Z = q.separable ? tb.zetaScaled : tb.zeta;
  PairSums& sums = ws.sums;
  if (weights == nullptr) {
    offDiagonalSums(q, Z, betaA, betaB, derivs, sums, ws.E);
  } else {
    diagonalSums(q, Z, *weights, derivs, sums, ws.E);
  }
  out.value = sums.value;
  if (!derivs) return;
  const Vec& r = sums.r;
  const Vec& c = sums.c;
  // Every sum below is a D x D product of n x D factors.
  if (q.separable) {
    const Mat& za = ta.zetaScaled;
    const Mat& zb = tb.zetaScaled;
    const Mat AtRA = za.transpose() * r.asDiagonal() * za;
    const Mat BtCB = zb.transpose() * c.asDiagonal() * zb;
    const Mat cross = Rinv.transpose() * (za.transpose() * sums.OmegaZ) * Rinv;
    out.dm = Rinv.transpose() * (za.transpose() * r + zb.transpose() * c);
    out.ds = 0.5 * (Rinv.transpose() * (AtRA + BtCB) * Rinv + cross + cross.transpose());
  } else {
    const Mat Ya = Rinv.transpose() * ta.invLambda.matrix().asDiagonal();
    const Mat Yb = Rinv.transpose() * tb.invLambda.matrix().asDiagonal();
    const Mat ArA = ta.zeta.transpose() * r.asDiagonal() * ta.zeta;
    const Mat BcB = tb.zeta.transpose() * c.asDiagonal() * tb.zeta;
    const Mat cross = Ya * (ta.zeta.transpose() * sums.OmegaZ) * Yb.transpose();
    out.dm = Ya * (ta.zeta.transpose() * r) + Yb * (tb.zeta.transpose() * c);
    out.ds = 0.5 * (Ya * ArA * Ya.transpose() + Yb * BcB * Yb.transpose() + cross + cross.transpose());
  }
  out.ds -= 0.5 * out.value * symmetricPart(lambdaSum.matrix().asDiagonal() * Rinv);
}

}  // namespace

GaussianMap GpPredictor::predict(const Vec& m, const Mat& sIn, Derivatives derivs) const {
  requireVectorSize(m, D_, "GP test input mean");
  Mat repaired;
  const Mat& s = admitGaussian(m, sIn, "GP test input", repaired);
  const bool d = derivs != Derivatives::None;
  const Index D = D_, E = E_;

  GaussianMap g;
  g.M.resize(E);
  g.S.resize(E, E);
  g.C.resize(D, E);
  if (d) {
    g.dMdm.setZero(E, D);
    g.dMds.setZero(E, D * D);
    g.dCdm.setZero(D * E, D);
    g.dCds.setZero(D * E, D * D);
    g.dSdm.setZero(E * E, D);
    g.dSds.setZero(E * E, D * D);
  }

  // 1) Means and s^{-1} cov(x, f), output by output (each writes only its own rows).
  // Reused from one prediction to the next (the tasks use the caller's, as for the pairs below).
  thread_local std::vector<OutputTerms> termsStorage;
  std::vector<OutputTerms>& terms = termsStorage;
  terms.resize(static_cast<std::size_t>(E));
  const auto outputTask = [&](Index a) {
    const Output& o = out_[static_cast<std::size_t>(a)];
    OutputTerms& tt = terms[static_cast<std::size_t>(a)];
    const Eigen::ArrayXd invEll = (-o.logEll.array()).exp();
    tt.invLambda = invEll.square();
    // Kept within [1e-300, 1e300] so that g and alpha of the direct pair exponent stay defined
    // (log ell < -345 or > 345, where Lambda_a + Lambda_b would be 0 or inf). Beyond 1e300 a
    // basis function is constant in that input to double precision (it changes by
    // exp(-zeta^2 / 2e300)), so the upper bound changes nothing else.
    tt.lambda = (2.0 * o.logEll.array()).exp().max(1e-300).min(1e300);
    tt.logSf = o.logSf;
    tt.centres = &o.centres;
    tt.zeta = o.centres.rowwise() - m.transpose();
    const Mat in = tt.zeta.array().rowwise() * invEll.transpose();
    Mat B = invEll.matrix().asDiagonal() * s * invEll.matrix().asDiagonal();
    B.diagonal().array() += 1.0;
    const Eigen::LLT<Mat> cholB(B);
    if (cholB.info() != Eigen::Success) throw NumericalError("GP prediction: I + L^-1 s L^-1 is not positive definite");
    const Mat tIn = cholB.solve(in.transpose()).transpose();  // in B^{-1}
    const Eigen::ArrayXd l = (-0.5 * (in.array() * tIn.array()).rowwise().sum()).exp();
    tt.T = tIn.array().rowwise() * invEll.transpose();
    const double logDetB = 2.0 * cholB.matrixLLT().diagonal().array().log().sum();
    const double c = std::exp(2.0 * o.logSf - 0.5 * logDetB);
    tt.lb = (l * o.beta.array()).matrix() * c;
    tt.zetaScaled = tt.zeta.array().rowwise() * tt.invLambda.transpose();
    tt.logK = (2.0 * o.logSf - 0.5 * in.rowwise().squaredNorm().array()).matrix();

    g.M(a) = tt.lb.sum();
    g.C.col(a) = tt.T.transpose() * tt.lb;

    if (d) {
      tt.A = invEll.matrix().asDiagonal() * cholB.solve(Mat(invEll.matrix().asDiagonal())) ;
      tt.A = 0.5 * (tt.A + tt.A.transpose());
      const Mat TlT = tt.T.transpose() * tt.lb.asDiagonal() * tt.T;
      g.dMdm.row(a) = g.C.col(a).transpose();
      const Mat dMds = 0.5 * (TlT - g.M(a) * tt.A);
      g.dMds.row(a) = vec(dMds).transpose();
      g.dCdm.middleRows(a * D, D) = 2.0 * dMds;
      // dV_i/ds_kl = -(A_ik V_l + A_il V_k)/2 + sum_p lb_p t_pi t_pk t_pl / 2 - V_i A_kl / 2
      const Vec& Va = g.C.col(a);
      for (Index i = 0; i < D; ++i) {
        const Mat third = tt.T.transpose() * (tt.lb.array() * tt.T.col(i).array()).matrix().asDiagonal() * tt.T;
        Mat dVi = 0.5 * third - 0.5 * Va(i) * tt.A;
        dVi -= 0.5 * (tt.A.row(i).transpose() * Va.transpose() + Va * tt.A.row(i));
        g.dCds.row(i + a * D) = vec(dVi).transpose();
      }
    }
  };
  // With derivatives each output's D x D x D sums are worth a thread from kParallelWork terms
  // of a pair on.
  const Index pairWork = out_.front().centres.rows() * out_.back().centres.rows();
  if (d && pairWork >= kParallelWork) {
    parallelFor(E, outputTask);
  } else {
    for (Index a = 0; a < E; ++a) outputTask(a);
  }

  // 2) Non-central second moments, pair by pair; the pairs are independent.
  const Index numPairs = E * (E + 1) / 2;
  // Reused, as the pairs' workspaces. Named through a local reference: the tasks below refer
  // to the caller's vector, where a thread_local named in them would be each thread's own.
  thread_local std::vector<PairTerms> pairsStorage;
  std::vector<PairTerms>& pairs = pairsStorage;
  pairs.resize(static_cast<std::size_t>(numPairs));
  std::vector<std::pair<Index, Index>> index;
  for (Index a = 0; a < E; ++a)
    for (Index b = 0; b <= a; ++b) index.emplace_back(a, b);

  const bool meanOnly = kind_ == GpKind::MeanOnly;
  const auto pairTask = [&](Index k) {
    thread_local PairWorkspace workspace;
    const auto [a, b] = index[static_cast<std::size_t>(k)];
    const Output& oa = out_[static_cast<std::size_t>(a)];
    const Output& ob = out_[static_cast<std::size_t>(b)];
    const Mat* weights = (a == b && !meanOnly) ? &diagWeights_[static_cast<std::size_t>(a)] : nullptr;
    pairMoment(terms[static_cast<std::size_t>(a)], terms[static_cast<std::size_t>(b)], oa.beta,
               ob.beta, weights, s, d, workspace, pairs[static_cast<std::size_t>(k)]);
  };
  if (pairWork >= (d ? kParallelPairsWithDerivativesWork : kParallelWork)) {
    parallelFor(numPairs, pairTask);
  } else {
    for (Index k = 0; k < numPairs; ++k) pairTask(k);
  }


  for (Index k = 0; k < numPairs; ++k) {
    const auto [a, b] = index[static_cast<std::size_t>(k)];
    const PairTerms& pt = pairs[static_cast<std::size_t>(k)];
    double value = pt.value;
    if (a == b) value += meanOnly ? kMeanOnlyVariance : std::exp(2.0 * out_[static_cast<std::size_t>(a)].logSf);
    const double cov = value - g.M(a) * g.M(b);
    g.S(a, b) = cov;
    g.S(b, a) = cov;
    if (d) {
      const RowVec dm = pt.dm.transpose() - g.M(a) * g.dMdm.row(b) - g.M(b) * g.dMdm.row(a);
      const RowVec ds = vec(pt.ds).transpose() - g.M(a) * g.dMds.row(b) - g.M(b) * g.dMds.row(a);
      g.dSdm.row(vecIndex(a, b, E)) = dm;
      g.dSdm.row(vecIndex(b, a, E)) = dm;
      g.dSds.row(vecIndex(a, b, E)) = ds;
      g.dSds.row(vecIndex(b, a, E)) = ds;
    }
  }
  if (!g.M.allFinite() || !g.S.allFinite() || !g.C.allFinite()) {
    throw NumericalError("GP prediction produced non-finite moments");
  }
  // S = E[f f'] - M M' cancels: its rounding is relative to the size of the terms summed,
  // about (sum_p |beta_p q_p|)^2, not to S, which can be far smaller (an RBF policy at a nearly
  // known state). The joint covariance of [x; f] must stay positive semi-definite, i.e. the
  // part of S that x does not explain, S - C' s C, must; within that rounding it is repaired;
  // beyond it, the prediction has lost definiteness.
  double cancelled = 0;
  for (Index a = 0; a < E; ++a) {
    const double terms1 = terms[static_cast<std::size_t>(a)].lb.cwiseAbs().sum();
    cancelled = std::max({cancelled, g.S(a, a) + g.M(a) * g.M(a), terms1 * terms1});
  }
  const Mat explained = g.C.transpose() * s * g.C;
  Mat unexplained = g.S - explained;
  if (repairComputedCovariance(unexplained, cancelled, "GP prediction output")) {
    g.S = explained + unexplained;
    g.S = 0.5 * (g.S + g.S.transpose());
  }
  return g;
}

GaussianMap gpPredict(const GpModel& model, GpKind kind, const Vec& m, const Mat& s,
                      Derivatives derivs) {
  return GpPredictor(model, kind).predict(m, s, derivs);
}

}  // namespace pilco
