#include "pilco/gp/gp_model.hpp"

#include <sstream>

#include "pilco/core/check.hpp"
#include "pilco/core/error.hpp"

namespace pilco {

void GpModel::validate() const {
  const Index D = inputs.cols();
  const Index E = targets.cols();
  if (inputs.rows() != targets.rows()) {
    std::ostringstream o;
    o << "GP model: " << inputs.rows() << " training inputs but " << targets.rows()
      << " training targets";
    throw InvalidArgument(o.str());
  }
  if (inputs.rows() == 0 || D == 0 || E == 0) throw InvalidArgument("GP model: no training data");
  requireSize(hyp, D + 2, E, "GP model hyp ((D+2) x E)");
  requireFinite(hyp, "GP model hyp");
  requireFinite(inputs, "GP model training inputs");
  requireFinite(targets, "GP model training targets");
  if (!induce.empty() && induce.size() != 1 && static_cast<Index>(induce.size()) != E) {
    throw InvalidArgument("GP model: inducing inputs must be one shared set or one set per output");
  }
  for (const Mat& u : induce) {
    if (u.rows() > 0) requireSize(u, u.rows(), D, "GP model inducing inputs (np x D)");
    requireFinite(u, "GP model inducing inputs");
  }
  if (!induce.empty()) {
    for (const Mat& u : induce) {
      if (u.rows() != induce.front().rows()) {
        throw InvalidArgument("GP model: every set of inducing inputs must have the same size");
      }
    }
  }
}

Mat seArdKernel(const Mat& a, const Mat& b, const Vec& hypColumn) {
  const Index D = a.cols();
  const Eigen::ArrayXd invEll = (-hypColumn.head(D).array()).exp();
  const Mat as = a.array().rowwise() * invEll.transpose();
  const Mat bs = b.array().rowwise() * invEll.transpose();
  const Vec an = as.rowwise().squaredNorm();
  const Vec bn = bs.rowwise().squaredNorm();
  const double sf2 = std::exp(2.0 * hypColumn(D));
  // |a - b|^2 = |a|^2 + |b|^2 - 2 a.b, one matrix product, is exact to about 1e-16 of |a|^2 +
  // |b|^2: below kExpandedLimit that is below 1e-11 in the exponent. Beyond it (inputs far from
  // the origin in units of a short length-scale) the terms cancel to noise, and the squared
  // differences are summed directly.
  constexpr double kExpandedLimit = 1e5;
  const double size = (an.size() > 0 ? an.maxCoeff() : 0.0) + (bn.size() > 0 ? bn.maxCoeff() : 0.0);
  Mat sq(a.rows(), b.rows());
  if (size < kExpandedLimit) {  // false for NaN and Inf too
    sq.noalias() = -2.0 * as * bs.transpose();
    sq.colwise() += an;
    sq.rowwise() += bn.transpose();
  } else {
    sq.setZero();
    for (Index j = 0; j < b.rows(); ++j)
      for (Index d = 0; d < D; ++d) sq.col(j).array() += (as.col(d).array() - bs(j, d)).square();
  }
  // Rounding can make tiny squared distances negative; clamp so the kernel stays <= sf^2.
  return sf2 * (-0.5 * sq.array().max(0.0)).exp().matrix();
}

}  // namespace pilco
