#include "pilco/core/cholesky.hpp"

#include <sstream>

#include "pilco/core/error.hpp"

namespace pilco {

RobustCholesky robustCholesky(const Mat& a, double maxJitter) {
  if (!a.allFinite()) throw NumericalError("Cholesky: matrix contains NaN or Inf");
  RobustCholesky out;
  out.llt.compute(a);
  if (out.llt.info() == Eigen::Success) return out;
  const double scale = a.rows() > 0 ? std::max(a.diagonal().mean(), 1e-300) : 1.0;
  for (double rel = 1e-10; rel <= maxJitter; rel *= 10.0) {
    Mat b = a;
    b.diagonal().array() += rel * scale;
    out.llt.compute(b);
    if (out.llt.info() == Eigen::Success) {
      out.jitter = rel * scale;
      return out;
    }
  }
  std::ostringstream o;
  o << "Cholesky: " << a.rows() << " x " << a.rows()
    << " matrix is not positive definite even with relative jitter " << maxJitter;
  throw NumericalError(o.str());
}

}  // namespace pilco

namespace pilco {
namespace {

using Block = Eigen::Ref<Mat>;
constexpr Index kSmallBlock = 48;  // below this the blocks are done by dense products

// L <- L^{-1} for the lower triangle of L (the upper triangle is not read and left as it was).
// With L = [A 0; B C]: L^{-1} = [A^{-1} 0; -C^{-1} B A^{-1} C^{-1}].
void invertLowerInPlace(Block l) {
  const Index n = l.rows();
  if (n <= kSmallBlock) {
    Mat inv = Mat::Identity(n, n);
    l.triangularView<Eigen::Lower>().solveInPlace(inv);
    l.triangularView<Eigen::Lower>() = inv;
    return;
  }
  const Index k = n / 2;
  invertLowerInPlace(l.topLeftCorner(k, k));
  invertLowerInPlace(l.bottomRightCorner(n - k, n - k));
  auto b = l.bottomLeftCorner(n - k, k);
  const Mat bAinv = b * l.topLeftCorner(k, k).triangularView<Eigen::Lower>();
  b.noalias() = -(l.bottomRightCorner(n - k, n - k).triangularView<Eigen::Lower>() * bAinv);
}

// For lower triangular M (in the lower triangle of m): the lower triangle of M' M.
// With M = [X 0; Y Z]: M' M = [X'X + Y'Y, Y'Z; Z'Y, Z'Z].
void lowerGramInPlace(Block m) {
  const Index n = m.rows();
  if (n <= kSmallBlock) {
    const Mat t = m.triangularView<Eigen::Lower>();
    const Mat g = t.transpose() * t;
    m.triangularView<Eigen::Lower>() = g;
    return;
  }
  const Index k = n / 2;
  auto y = m.bottomLeftCorner(n - k, k);
  lowerGramInPlace(m.topLeftCorner(k, k));
  m.topLeftCorner(k, k).selfadjointView<Eigen::Lower>().rankUpdate(y.transpose());
  const Mat zty = m.bottomRightCorner(n - k, n - k).triangularView<Eigen::Lower>().transpose() * y;
  y = zty;
  lowerGramInPlace(m.bottomRightCorner(n - k, n - k));
}

}  // namespace

Mat inverseFromCholesky(const Eigen::LLT<Mat>& llt) {
  Mat work = llt.matrixL();
  const Index n = work.rows();
  invertLowerInPlace(work.block(0, 0, n, n));
  lowerGramInPlace(work.block(0, 0, n, n));
  return work.selfadjointView<Eigen::Lower>();
}

}  // namespace pilco
