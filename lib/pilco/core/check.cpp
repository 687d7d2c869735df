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
  // A pivoted LDL' factorisation is much cheaper than an eigen-decomposition; it settles the
  // common positive-definite case. Singular covariances (joint distributions of a variable and
  // a linear function of it) can stop the factorisation early, and get the exact test.
  const Mat sym = 0.5 * (s + s.transpose());
  const Eigen::LDLT<Mat> ldlt(sym);
  double lowest = ldlt.info() == Eigen::Success ? ldlt.vectorD().minCoeff() : -INFINITY;
  if (lowest < 0.0) {
    lowest = Eigen::SelfAdjointEigenSolver<Mat>(sym, Eigen::EigenvaluesOnly).eigenvalues().minCoeff();
  }
  if (lowest < -1e-8 * scale) {
    std::ostringstream o;
    o << name << " covariance is not positive semi-definite (smallest eigenvalue " << lowest << ")";
    throw InvalidArgument(o.str());
  }
}

}  // namespace pilco
