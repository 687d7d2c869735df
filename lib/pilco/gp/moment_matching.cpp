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

namespace pilco {
namespace {

// Jitter of the inducing-point kernel matrix, as in the original FITC code (absolute).
constexpr double kInducingRidge = 1e-6;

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
  Eigen::ArrayXd invLambda;  // D
};

// Derivatives of a non-central second moment E[f_a f_b] for one pair of outputs.
struct PairTerms {
  double value = 0.0;
  Vec dm;  // D
  Mat ds;  // D x D (symmetric)
};

// Sums over the kernel terms Q(i, j) = exp(u_i + w_j + A_i . B_j) of one pair of outputs,
// weighted by Omega = W .* Q: the total, the row sums r, the column sums c and Omega B.
// Q is formed in blocks of columns and consumed while the block is in cache, so the n x n terms
// are never stored whole; on the diagonal pair (Q and W symmetric) only the blocks on and above
// the diagonal are formed.
struct PairSums {
  double value = 0.0;
  Vec r, c;    // row and column sums of Omega
  Mat OmegaB;  // Omega B, n_a x D
};

constexpr Index kColumnBlock = 64;

// Q(0..rows-1, j0..j0+cols-1) into E (rows x cols).
inline void kernelBlock(const Mat& A, const Mat& B, const Vec& u, const Vec& w, Index rows,
                        Index j0, Index cols, Mat& E) {
  E.resize(rows, cols);
  E.noalias() = A.topRows(rows) * B.middleRows(j0, cols).transpose();
  expWithOffsetsInPlace(E, u.head(rows), w.segment(j0, cols));
}

// Off-diagonal pair: W = beta_a beta_b'.
void offDiagonalSums(const Mat& A, const Mat& B, const Vec& u, const Vec& w, const Vec& betaA,
                     const Vec& betaB, bool derivs, PairSums& out, Mat& E) {
  const Index na = A.rows(), nb = B.rows(), D = A.cols();
  Mat prod, rhs;  // Q [beta_b, diag(beta_b) B]
  if (derivs) {
    prod.setZero(na, D + 1);
    rhs.resize(nb, D + 1);
    rhs.col(0) = betaB;
    rhs.rightCols(D) = betaB.asDiagonal() * B;
    out.c.resize(nb);
  }
  double value = 0.0;
  for (Index j0 = 0; j0 < nb; j0 += kColumnBlock) {
    const Index cols = std::min(kColumnBlock, nb - j0);
    kernelBlock(A, B, u, w, na, j0, cols, E);
    const Vec cBlock = betaB.segment(j0, cols).cwiseProduct(E.transpose() * betaA);
    value += cBlock.sum();
    if (!derivs) continue;
    out.c.segment(j0, cols) = cBlock;
    prod.noalias() += E * rhs.middleRows(j0, cols);
  }
  out.value = value;
  if (!derivs) return;
  out.r = betaA.cwiseProduct(prod.col(0));
  out.OmegaB = betaA.asDiagonal() * prod.rightCols(D);
}

// Diagonal pair: W = beta beta' - K^{-1} (symmetric), A and B from the same output.
void diagonalSums(const Mat& A, const Mat& B, const Vec& u, const Vec& w, const Mat& W,
                  bool derivs, PairSums& out, Mat& E) {
  const Index n = A.rows(), D = A.cols();
  Mat prod, rhs;  // Omega [1, B]
  if (derivs) {
    prod.setZero(n, D + 1);
    rhs.resize(n, D + 1);
    rhs.col(0).setOnes();
    rhs.rightCols(D) = B;
  }
  double value = 0.0;
  for (Index j0 = 0; j0 < n; j0 += kColumnBlock) {
    const Index cols = std::min(kColumnBlock, n - j0);
    const Index rows = j0 + cols;  // rows 0..j0-1 above the diagonal block, then the block
    kernelBlock(A, B, u, w, rows, j0, cols, E);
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
  out.OmegaB = prod.rightCols(D);
}

// E[f_a f_b] = sum_pr W_pr Q_pr with W = beta_a beta_b' for a != b, and W = beta beta' - K^{-1}
// (full, precomputed) on the diagonal pair. With y_pr = R^{-T} z_pr (z as in the header):
//   dE/dm = sum_pr Omega_pr y_pr,
//   dE/ds = sum_pr Omega_pr (y_pr y_pr' - Lambda' R^{-1}) / 2,   Omega = W .* Q,
// and, since z_pr = zs_a(p) + zs_b(r), both reduce to the row sums r and column sums c of Omega
// and the product Omega zs_b: O(n^2 D) in all.
PairTerms pairMoment(const OutputTerms& ta, const OutputTerms& tb, const Vec& betaA,
                     const Vec& betaB, const Mat* weights, const Mat& s, bool derivs, Mat& E) {
  const Eigen::ArrayXd lambdaSum = ta.invLambda + tb.invLambda;
  Mat R = s * lambdaSum.matrix().asDiagonal();
  R.diagonal().array() += 1.0;
  const Eigen::PartialPivLU<Mat> luR(R);
  const Mat Rinv = luR.inverse();
  Mat Xi = Rinv * s;  // R^{-1} s, symmetric
  Xi = 0.5 * (Xi + Xi.transpose());
  const double t = 1.0 / std::sqrt(luR.determinant());

  // exponent(p, r) = logK_a(p) + logK_b(r) + z' Xi z / 2 + log t
  const Mat aXi = ta.zetaScaled * Xi;
  const Vec u = ta.logK + 0.5 * (aXi.array() * ta.zetaScaled.array()).rowwise().sum().matrix();
  const Vec w = (tb.logK + 0.5 * ((tb.zetaScaled * Xi).array() * tb.zetaScaled.array()).rowwise().sum().matrix()).array() + std::log(t);

  PairSums sums;
  if (weights == nullptr) {
    offDiagonalSums(aXi, tb.zetaScaled, u, w, betaA, betaB, derivs, sums, E);
  } else {
    diagonalSums(aXi, tb.zetaScaled, u, w, *weights, derivs, sums, E);
  }
  PairTerms out;
  out.value = sums.value;
  if (!derivs) return out;
  const Vec& r = sums.r;
  const Vec& c = sums.c;
  // y rows: zs R^{-1}; every sum below is a D x D product of n x D factors.
  const Mat AtRA = ta.zetaScaled.transpose() * r.asDiagonal() * ta.zetaScaled;
  const Mat BtCB = tb.zetaScaled.transpose() * c.asDiagonal() * tb.zetaScaled;
  const Mat AtOB = ta.zetaScaled.transpose() * sums.OmegaB;
  out.dm = Rinv.transpose() * (ta.zetaScaled.transpose() * r + tb.zetaScaled.transpose() * c);
  const Mat cross = Rinv.transpose() * AtOB * Rinv;
  out.ds = 0.5 * (Rinv.transpose() * (AtRA + BtCB) * Rinv + cross + cross.transpose());
  out.ds -= 0.5 * out.value * symmetricPart(lambdaSum.matrix().asDiagonal() * Rinv);
  return out;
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

  // 1) Means and s^{-1} cov(x, f).
  std::vector<OutputTerms> terms(static_cast<std::size_t>(E));
  for (Index a = 0; a < E; ++a) {
    const Output& o = out_[static_cast<std::size_t>(a)];
    OutputTerms& tt = terms[static_cast<std::size_t>(a)];
    const Eigen::ArrayXd invEll = (-o.logEll.array()).exp();
    tt.invLambda = invEll.square();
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
  }

  // 2) Non-central second moments, pair by pair; the pairs are independent.
  const Index numPairs = E * (E + 1) / 2;
  std::vector<PairTerms> pairs(static_cast<std::size_t>(numPairs));
  std::vector<std::pair<Index, Index>> index;
  for (Index a = 0; a < E; ++a)
    for (Index b = 0; b <= a; ++b) index.emplace_back(a, b);

  const bool meanOnly = kind_ == GpKind::MeanOnly;
  const auto pairTask = [&](Index k) {
    thread_local Mat block;  // per-thread buffer for a block of kernel terms
    const auto [a, b] = index[static_cast<std::size_t>(k)];
    const Output& oa = out_[static_cast<std::size_t>(a)];
    const Output& ob = out_[static_cast<std::size_t>(b)];
    const Mat* weights = (a == b && !meanOnly) ? &diagWeights_[static_cast<std::size_t>(a)] : nullptr;
    pairs[static_cast<std::size_t>(k)] =
        pairMoment(terms[static_cast<std::size_t>(a)], terms[static_cast<std::size_t>(b)], oa.beta,
                   ob.beta, weights, s, d, block);
  };
  // Threads pay off only once the pairs' n x n terms outweigh handing out the tasks.
  const Index pairWork = out_.front().centres.rows() * out_.back().centres.rows();
  if (pairWork >= 64 * 64) {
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
