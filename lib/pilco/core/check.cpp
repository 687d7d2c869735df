#include "pilco/core/check.hpp"

#include <cmath>
#include <sstream>

#include "pilco/core/error.hpp"

namespace pilco {
namespace {

std::string shape(const Mat& a) {
  std::ostringstream o;
  o << a.rows() << " x " << a.cols();
  return o.str();
}

}  // namespace

void requireFinite(const Mat& a, std::string_view what) {
  if (!a.allFinite()) {
    throw InvalidArgument(std::string(what) + " contains NaN or Inf");
  }
}

void requireSize(const Mat& a, Index rows, Index cols, std::string_view what) {
  if (a.rows() != rows || a.cols() != cols) {
    std::ostringstream o;
    o << what << " must be " << rows << " x " << cols << ", got " << shape(a);
    throw InvalidArgument(o.str());
  }
}

void requireVectorSize(const Vec& v, Index n, std::string_view what) {
  if (v.size() != n) {
    std::ostringstream o;
    o << what << " must have " << n << " entries, got " << v.size();
    throw InvalidArgument(o.str());
  }
}

void requireGaussian(const Vec& m, const Mat& s, std::string_view what) {
  const std::string name(what);
  requireFinite(m, name + " mean");
  requireSize(s, m.size(), m.size(), name + " covariance");
  requireFinite(s, name + " covariance");
  const double scale = std::max(1.0, s.diagonal().cwiseAbs().maxCoeff());
  const double asym = (s - s.transpose()).cwiseAbs().maxCoeff();
  if (asym > 1e-9 * scale) {
    std::ostringstream o;
    o << name << " covariance is not symmetric (max |s - s'| = " << asym << ")";
    throw InvalidArgument(o.str());
  }
  if (s.size() == 0) return;
  // A pivoted LDL' factorisation is much cheaper than an eigen-decomposition and exposes a
  // negative curvature direction as a negative pivot.
  const Eigen::LDLT<Mat> ldlt(0.5 * (s + s.transpose()));
  const double lowest = ldlt.vectorD().minCoeff();
  if (ldlt.info() != Eigen::Success || lowest < -1e-8 * scale) {
    std::ostringstream o;
    o << name << " covariance is not positive semi-definite (smallest pivot " << lowest << ")";
    throw InvalidArgument(o.str());
  }
}

}  // namespace pilco
