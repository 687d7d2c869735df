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
// The kernel derivatives are never formed as n x n x P arrays: with B0 = Kse beta,
// B1 = Kse (beta o X), B2 = Kse (beta o X^2) (o: row-wise product),
//   w' (dK/dlog ell_d) beta = sum_p w_p (x_pd^2 B0_p - 2 x_pd B1_pd + B2_pd) / lambda_d,
//   w' (dK/dx_pd) beta = -(w_p (x_pd B0_p - B1_pd) + beta_p (x_pd (Kse w)_p - (Kse (w o x_d))_p))
//                        / lambda_d,
// and the direct derivatives of F_ab reduce to products of L = diag(beta_a) Q_ab diag(beta_b)
// with n x D matrices, i.e. O(n^2 D) per pair of outputs:
//   dF/d log ell_ad = (1/lambda_ad) sum_pr L_pr (Psi_dd + (zeta_pd - y_prd)^2)   (b: zeta_rd),
//   dF/d x_p = Lambda_a^{-1} sum_r L_pr (y_pr - zeta_p) + Lambda_b^{-1} sum_r L_rp (y_rp - zeta_p).
#include <cmath>
#include <vector>

#include "pilco/core/check.hpp"
#include "pilco/core/cholesky.hpp"
#include "pilco/core/error.hpp"
#include "pilco/core/vectorize.hpp"
#include "pilco/gp/moment_matching.hpp"

namespace pilco {
namespace {

/// Quantities of one output that the derivatives need.
struct OutputTerms {
  Vec lambda;     ///< squared length-scales, D
  double sf2 = 0;
  double sn2 = 0;
  Mat A;          ///< (s + Lambda)^{-1}, D x D
  Mat t;          ///< n x D, row p = (A zeta_p)'
  Vec q;          ///< n
  Vec beta;       ///< n
  Mat kse;        ///< n x n SE kernel matrix without noise
};

/// Column layout of dXdp: [vec(hyp), vec(inputs), vec(targets)].
struct ParamLayout {
  Index D, E, n;
  [[nodiscard]] Index hyp(Index row, Index a) const { return row + a * (D + 2); }
  [[nodiscard]] Index input(Index p, Index d) const { return (D + 2) * E + p + d * n; }
  [[nodiscard]] Index target(Index p, Index a) const { return (D + 2) * E + n * D + p + a * n; }
  [[nodiscard]] Index size() const { return (D + 2) * E + n * D + n * E; }
};

OutputTerms outputTerms(const GpModel& model, const GpPredictor::Output& po, Index a,
                        const Mat& zeta, const Mat& s) {
  const Index D = model.inputDim();
  OutputTerms o;
  o.lambda = (2.0 * model.hyp.col(a).head(D)).array().exp();
  o.sf2 = std::exp(2.0 * model.hyp(D, a));
  o.sn2 = std::exp(2.0 * model.hyp(D + 1, a));
  Mat sl = s;
  sl.diagonal() += o.lambda;
  const Eigen::LLT<Mat> llt(sl);  // s + Lambda is positive definite since Lambda is
  o.A = llt.solve(Mat::Identity(D, D));
  o.A = symmetricPart(o.A);
  const double logDet = 2.0 * llt.matrixLLT().diagonal().array().log().sum();
  const double c = o.sf2 * std::exp(0.5 * (o.lambda.array().log().sum() - logDet));
  o.t = zeta * o.A;
  o.q = c * (-0.5 * (zeta.array() * o.t.array()).rowwise().sum()).exp();
  o.beta = po.beta;
  o.kse = seArdKernel(model.inputs, model.inputs, model.hyp.col(a));
  return o;
}

/// F_ab = beta_a' Q_ab beta_b and its direct derivatives (beta fixed).
struct PairTerms {
  Mat Q;          ///< n x n
  double F = 0;
  Mat dFdX;       ///< n x D
  Vec dFdEllA;    ///< D, w.r.t. log ell_a
  Vec dFdEllB;    ///< D, w.r.t. log ell_b
};

PairTerms pairTerms(const OutputTerms& oa, const OutputTerms& ob, const Mat& zeta, const Mat& s) {
  const Index D = s.rows();
  const Vec iLa = oa.lambda.cwiseInverse();
  const Vec iLb = ob.lambda.cwiseInverse();
  const Mat R = s * (iLa + iLb).asDiagonal() + Mat::Identity(D, D);
  const Eigen::PartialPivLU<Mat> lu(R);
  const Mat psi = symmetricPart(lu.solve(s));
  const double detR = lu.determinant();

  const Mat za = zeta * iLa.asDiagonal();  // rows Lambda_a^{-1} zeta_p
  const Mat zb = zeta * iLb.asDiagonal();
  const Mat U = za * psi;                  // y_pr = U_p + W_r (as rows)
  const Mat W = zb * psi;
  const Vec ea = -0.5 * (zeta.array() * za.array()).rowwise().sum() +
                 0.5 * (za.array() * U.array()).rowwise().sum();
  const Vec eb = -0.5 * (zeta.array() * zb.array()).rowwise().sum() +
                 0.5 * (zb.array() * W.array()).rowwise().sum();

  // Q is the only n x n matrix: built in place, and L = diag(beta_a) Q diag(beta_b) is only
  // used through products with Q.
  PairTerms pt;
  pt.Q.noalias() = U * zb.transpose();
  pt.Q.colwise() += ea;
  pt.Q.rowwise() += (eb.array() + std::log(oa.sf2 * ob.sf2 / std::sqrt(detR))).matrix().transpose();
  pt.Q.array() = pt.Q.array().exp();
  const Vec& ba = oa.beta;
  const Vec& bb = ob.beta;
  const Vec l1 = ba.cwiseProduct(pt.Q * bb);                // L 1
  const Vec l1t = bb.cwiseProduct(pt.Q.transpose() * ba);   // L' 1
  pt.F = l1.sum();
  const Mat LW = (pt.Q * (W.array().colwise() * bb.array()).matrix()).array().colwise() * ba.array();
  const Mat LZ =
      (pt.Q * (zeta.array().colwise() * bb.array()).matrix()).array().colwise() * ba.array();
  const Mat LtU = (pt.Q.transpose() * (U.array().colwise() * ba.array()).matrix()).array().colwise() *
                  bb.array();

  pt.dFdX = ((U - zeta).array().colwise() * l1.array()).matrix() * iLa.asDiagonal() +
            LW * iLa.asDiagonal() +
            ((W - zeta).array().colwise() * l1t.array()).matrix() * iLb.asDiagonal() +
            LtU * iLb.asDiagonal();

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

}  // namespace

GaussianMap meanGpPredictWithParameterDerivatives(const GpModel& model, const Vec& m,
                                                  const Mat& s) {
  model.validate();
  requireVectorSize(m, model.inputDim(), "mean-only GP: input mean");
  requireGaussian(m, s, "mean-only GP: input");

  const GpPredictor predictor(model, GpKind::MeanOnly);
  GaussianMap g = predictor.predict(m, s, Derivatives::Input);

  const Index D = model.inputDim(), E = model.outputDim(), n = model.size();
  const ParamLayout lay{D, E, n};
  const Index P = lay.size();
  const Mat& X = model.inputs;
  const Mat zeta = X.rowwise() - m.transpose();
  const auto& outs = predictor.outputs();
  if (static_cast<Index>(outs.size()) != E) {
    throw NumericalError("mean-only GP: predictor has an unexpected number of outputs");
  }

  std::vector<OutputTerms> terms;
  terms.reserve(static_cast<std::size_t>(E));
  for (Index a = 0; a < E; ++a) {
    terms.push_back(outputTerms(model, outs[static_cast<std::size_t>(a)], a, zeta, s));
  }

  Mat dMdp = Mat::Zero(E, P);
  Mat dSdp = Mat::Zero(E * E, P);
  Mat dCdp = Mat::Zero(D * E, P);
  Vec M(E);

  // Gradients of every output quantity with respect to beta_a: columns [M_a, V(:, a), S(a, :)].
  const Index K = 1 + D + E;
  std::vector<Mat> G(static_cast<std::size_t>(E), Mat::Zero(n, K));

  // Direct parts of M and V.
  for (Index a = 0; a < E; ++a) {
    const OutputTerms& o = terms[static_cast<std::size_t>(a)];
    const Vec bq = o.beta.cwiseProduct(o.q);
    M(a) = bq.sum();
    const Vec V = o.t.transpose() * bq;
    // d log q_p / d log ell_d = 1 - lambda_d A_dd + lambda_d t_pd^2
    Mat gl = o.t.array().square().matrix() * o.lambda.asDiagonal();
    gl.rowwise() += (Vec::Ones(D) - o.lambda.cwiseProduct(o.A.diagonal())).transpose();

    const RowVec dMdEll = bq.transpose() * gl;
    const Mat dVdEll = o.t.transpose() * bq.asDiagonal() * gl;
    for (Index d = 0; d < D; ++d) {
      dMdp(a, lay.hyp(d, a)) = dMdEll(d);
      for (Index i = 0; i < D; ++i) {
        dCdp(i + a * D, lay.hyp(d, a)) = dVdEll(i, d) - 2.0 * o.lambda(d) * o.A(i, d) * V(d);
      }
    }
    dMdp(a, lay.hyp(D, a)) = 2.0 * M(a);
    for (Index i = 0; i < D; ++i) dCdp(i + a * D, lay.hyp(D, a)) = 2.0 * V(i);

    for (Index d = 0; d < D; ++d) {
      for (Index p = 0; p < n; ++p) {
        const Index col = lay.input(p, d);
        dMdp(a, col) = -bq(p) * o.t(p, d);
        for (Index i = 0; i < D; ++i) {
          dCdp(i + a * D, col) = bq(p) * (o.A(i, d) - o.t(p, i) * o.t(p, d));
        }
      }
    }
    G[static_cast<std::size_t>(a)].col(0) = o.q;
    for (Index i = 0; i < D; ++i) {
      G[static_cast<std::size_t>(a)].col(1 + i) = o.q.cwiseProduct(o.t.col(i));
    }
  }

  // Direct parts of S_ab = F_ab - M_a M_b, both rows (a, b) and (b, a).
  for (Index a = 0; a < E; ++a) {
    for (Index b = 0; b <= a; ++b) {
      const OutputTerms& oa = terms[static_cast<std::size_t>(a)];
      const OutputTerms& ob = terms[static_cast<std::size_t>(b)];
      const PairTerms pt = pairTerms(oa, ob, zeta, s);
      RowVec row = -M(b) * dMdp.row(a) - M(a) * dMdp.row(b);
      for (Index d = 0; d < D; ++d) {
        row(lay.hyp(d, a)) += pt.dFdEllA(d);
        row(lay.hyp(d, b)) += pt.dFdEllB(d);
        for (Index p = 0; p < n; ++p) row(lay.input(p, d)) += pt.dFdX(p, d);
      }
      row(lay.hyp(D, a)) += 2.0 * pt.F;
      row(lay.hyp(D, b)) += 2.0 * pt.F;
      dSdp.row(a + b * E) = row;
      dSdp.row(b + a * E) = row;

      if (a == b) {
        G[static_cast<std::size_t>(a)].col(1 + D + a) = 2.0 * (pt.Q * oa.beta - oa.q * M(a));
      } else {
        G[static_cast<std::size_t>(a)].col(1 + D + b) = pt.Q * ob.beta - oa.q * M(b);
        G[static_cast<std::size_t>(b)].col(1 + D + a) = pt.Q.transpose() * oa.beta - ob.q * M(a);
      }
    }
  }

  // Parts through beta_a: dX = w' (dy_a - dK_a beta_a), w = K_a^{-1} dX/dbeta_a.
  for (Index a = 0; a < E; ++a) {
    const OutputTerms& o = terms[static_cast<std::size_t>(a)];
    Mat kn = o.kse;
    kn.diagonal().array() += o.sn2;
    const RobustCholesky chol = robustCholesky(kn);
    const Mat Wt = chol.llt.solve(G[static_cast<std::size_t>(a)]);  // n x K

    const Vec B0 = o.kse * o.beta;
    const Mat B1 = o.kse * (X.array().colwise() * o.beta.array()).matrix();
    const Mat B2 = o.kse * (X.array().square().colwise() * o.beta.array()).matrix();
    const Mat H = (X.array().square().colwise() * B0.array()).matrix() -
                  2.0 * (X.array() * B1.array()).matrix() + B2;
    const Mat WtH = Wt.transpose() * H;  // K x D
    const Mat KW = o.kse * Wt;            // n x K
    Mat WX(n, K * D);                     // [Wt o x_1, ..., Wt o x_D]
    for (Index d = 0; d < D; ++d) {
      WX.middleCols(d * K, K) = Wt.array().colwise() * X.col(d).array();
    }
    const Mat KWX = o.kse * WX;  // n x KD
    const Mat xB = (X.array().colwise() * B0.array()).matrix() - B1;  // x_pd B0_p - B1_pd

    for (Index k = 0; k < K; ++k) {
      RowVec c = RowVec::Zero(P);
      for (Index p = 0; p < n; ++p) c(lay.target(p, a)) = Wt(p, k);
      for (Index d = 0; d < D; ++d) c(lay.hyp(d, a)) = -WtH(k, d) / o.lambda(d);
      c(lay.hyp(D, a)) = -2.0 * Wt.col(k).dot(B0);
      c(lay.hyp(D + 1, a)) = -2.0 * o.sn2 * Wt.col(k).dot(o.beta);
      for (Index d = 0; d < D; ++d) {
        for (Index p = 0; p < n; ++p) {
          c(lay.input(p, d)) =
              (Wt(p, k) * xB(p, d) + o.beta(p) * (X(p, d) * KW(p, k) - KWX(p, d * K + k))) /
              o.lambda(d);
        }
      }
      if (k == 0) {
        dMdp.row(a) += c;
      } else if (k <= D) {
        dCdp.row(k - 1 + a * D) += c;
      } else {
        const Index b = k - 1 - D;
        dSdp.row(a + b * E) += c;
        if (b != a) dSdp.row(b + a * E) += c;
      }
    }
  }

  g.dMdp = std::move(dMdp);
  g.dSdp = std::move(dSdp);
  g.dCdp = std::move(dCdp);
  return g;
}

}  // namespace pilco
