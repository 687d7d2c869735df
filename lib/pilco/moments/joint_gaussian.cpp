#include "pilco/moments/joint_gaussian.hpp"

#include <cassert>

#include "pilco/core/error.hpp"
#include "pilco/core/vectorize.hpp"

namespace pilco {

JointGaussian::JointGaussian(Index capacity, const Vec& m, const Mat& s, const Mat& dMdTheta,
                             const Mat& dSdTheta)
    : cap_(capacity), n_(m.size()), T_(dMdTheta.cols()) {
  if (capacity < n_) throw InvalidArgument("JointGaussian: capacity below the initial dimension");
  M_.setZero(cap_);
  S_.setZero(cap_, cap_);
  M_.head(n_) = m;
  S_.topLeftCorner(n_, n_) = s;
  if (T_ > 0) {
    assert(dMdTheta.rows() == n_ && dSdTheta.rows() == n_ * n_ && dSdTheta.cols() == T_);
    dM_.setZero(cap_, T_);
    dS_.setZero(cap_ * cap_, T_);
    dM_.topRows(n_) = dMdTheta;
    for (Index c = 0; c < n_; ++c) dS_.middleRows(c * cap_, n_) = dSdTheta.middleRows(c * n_, n_);
  }
}

void JointGaussian::identityRoots(Index D, Index extra, Mat& dMdTheta, Mat& dSdTheta) {
  const Index T = D + D * D + extra;
  dMdTheta.setZero(D, T);
  dSdTheta.setZero(D * D, T);
  for (Index i = 0; i < D; ++i) dMdTheta(i, i) = 1.0;
  for (Index j = 0; j < D; ++j) {
    for (Index i = 0; i < D; ++i) {
      const Index row = vecIndex(i, j, D);
      if (i == j) {
        dSdTheta(row, D + row) = 1.0;
      } else {
        dSdTheta(row, D + vecIndex(i, j, D)) = 0.5;
        dSdTheta(row, D + vecIndex(j, i, D)) = 0.5;
      }
    }
  }
}

Vec JointGaussian::mean(const std::vector<Index>& idx) const { return M_(idx); }

Mat JointGaussian::covariance(const std::vector<Index>& idx) const { return S_(idx, idx); }

std::vector<Index> JointGaussian::append(const std::vector<Index>& idx, const GaussianMap& g,
                                         Index paramOffset) {
  const auto Di = static_cast<Index>(idx.size());
  const Index E = g.M.size();
  if (n_ + E > cap_) throw InvalidArgument("JointGaussian: capacity exceeded");
  if (g.C.rows() != Di || g.C.cols() != E || g.S.rows() != E) {
    throw InvalidArgument("JointGaussian: block output does not fit its input variables");
  }
  // Whatever a block computed enters the next one through here: a non-finite moment is a
  // numerical failure of the chain, not a bad argument of the next block.
  if (!g.M.allFinite() || !g.S.allFinite() || !g.C.allFinite()) {
    throw NumericalError("a block of the prediction produced non-finite moments");
  }
  std::vector<Index> out(static_cast<std::size_t>(E));
  for (Index e = 0; e < E; ++e) out[static_cast<std::size_t>(e)] = n_ + e;

  const Mat Sxi = S_.block(0, 0, n_, cap_)(Eigen::all, idx);  // cov(x, x_I), n x Di
  const Mat Z = Sxi * g.C;                                     // cov(x, y)

  if (T_ > 0) {
    // Derivatives of the block's input moments with respect to the roots.
    const Mat dmi = dM_(idx, Eigen::all);
    Mat dsi(Di * Di, T_);
    for (Index b = 0; b < Di; ++b)
      for (Index a = 0; a < Di; ++a)
        dsi.row(vecIndex(a, b, Di)) = dS_.row(vecIndex(idx[static_cast<std::size_t>(a)], idx[static_cast<std::size_t>(b)], cap_));

    Mat dMy = g.dMdm * dmi + g.dMds * dsi;
    Mat dSy = g.dSdm * dmi + g.dSds * dsi;
    Mat dC = g.dCdm * dmi + g.dCds * dsi;
    if (paramOffset >= 0 && g.dMdp.cols() > 0) {
      const Index P = g.dMdp.cols();
      if (paramOffset + P > T_) throw InvalidArgument("JointGaussian: parameter roots out of range");
      dMy.middleCols(paramOffset, P) += g.dMdp;
      dSy.middleCols(paramOffset, P) += g.dSdp;
      dC.middleCols(paramOffset, P) += g.dCdp;
    }

    // d cov(x, y_e) = sum_j C(j, e) d cov(x, x_{I_j}) + cov(x, x_I) d C(:, e)
    for (Index e = 0; e < E; ++e) {
      Mat dZe = Sxi * dC.middleRows(e * Di, Di);
      for (Index j = 0; j < Di; ++j) {
        dZe += g.C(j, e) * dS_.middleRows(idx[static_cast<std::size_t>(j)] * cap_, n_);
      }
      const Index ye = n_ + e;
      dS_.middleRows(ye * cap_, n_) = dZe;
      for (Index r = 0; r < n_; ++r) dS_.row(ye + r * cap_) = dZe.row(r);
    }
    dM_.middleRows(n_, E) = dMy;
    for (Index b = 0; b < E; ++b)
      for (Index a = 0; a < E; ++a) dS_.row(vecIndex(n_ + a, n_ + b, cap_)) = dSy.row(vecIndex(a, b, E));
  }

  M_.segment(n_, E) = g.M;
  S_.block(0, n_, n_, E) = Z;
  S_.block(n_, 0, E, n_) = Z.transpose();
  S_.block(n_, n_, E, E) = g.S;
  n_ += E;
  return out;
}

void JointGaussian::linearMarginal(const Mat& A, const std::vector<Index>& idx, Vec& M, Mat& S,
                                   Mat& dM, Mat& dS) const {
  const auto Di = static_cast<Index>(idx.size());
  const Index k = A.rows();
  M = A * M_(idx);
  S = A * S_(idx, idx) * A.transpose();
  S = symmetricPart(S);
  if (T_ == 0) {
    dM.resize(0, 0);
    dS.resize(0, 0);
    return;
  }
  dM = A * dM_(idx, Eigen::all);
  Mat dsi(Di * Di, T_);
  for (Index b = 0; b < Di; ++b)
    for (Index a = 0; a < Di; ++a)
      dsi.row(vecIndex(a, b, Di)) = dS_.row(vecIndex(idx[static_cast<std::size_t>(a)], idx[static_cast<std::size_t>(b)], cap_));
  // vec(A X A') = (A kron A) vec(X)
  Mat AA(k * k, Di * Di);
  for (Index b = 0; b < Di; ++b)
    for (Index a = 0; a < Di; ++a)
      for (Index d = 0; d < k; ++d)
        for (Index c = 0; c < k; ++c) AA(vecIndex(c, d, k), vecIndex(a, b, Di)) = A(c, a) * A(d, b);
  dS = AA * dsi;
}

}  // namespace pilco
