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
