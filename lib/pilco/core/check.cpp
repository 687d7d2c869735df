#include "pilco/core/check.hpp"

#include <algorithm>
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

namespace {

/// Smallest eigenvalue of a symmetric matrix. A pivoted LDL' factorisation is much cheaper
/// than an eigen-decomposition and settles the common positive-definite case; singular
/// covariances (joint distributions of a variable and a linear function of it) can stop the
/// factorisation early, and get the exact test.
double lowestEigenvalue(const Mat& sym) {
  const Eigen::LDLT<Mat> ldlt(sym);
  if (ldlt.info() == Eigen::Success && ldlt.vectorD().minCoeff() >= 0.0) return 0.0;
  return Eigen::SelfAdjointEigenSolver<Mat>(sym, Eigen::EigenvaluesOnly).eigenvalues().minCoeff();
}

void requireShape(const Vec& m, const Mat& s, const std::string& name) {
  requireFinite(m, name + " mean");
  requireSize(s, m.size(), m.size(), name + " covariance");
  requireFinite(s, name + " covariance");
}

double largestVariance(const Mat& s) {
  return s.size() == 0 ? 0.0 : s.diagonal().cwiseAbs().maxCoeff();
}

/// Negative eigenvalues this close to zero (relative to the largest variance) are the rounding
/// of any factorisation; they are left as they are.
constexpr double kMachineRounding = 1e-14;

/// Lifts the negative eigenvalues of the symmetric matrix `sym` to zero.
Mat liftedToPsd(const Mat& sym) {
  const Eigen::SelfAdjointEigenSolver<Mat> eig(sym);
  const Mat& v = eig.eigenvectors();
  Mat out = v * eig.eigenvalues().cwiseMax(0.0).asDiagonal() * v.transpose();
  return 0.5 * (out + out.transpose());
}

/// max |s - s'|; InvalidArgument naming the covariance when it exceeds `tolerance`.
double requireNearlySymmetric(const Mat& s, double tolerance, const std::string& name) {
  const double asym = (s - s.transpose()).cwiseAbs().maxCoeff();
  if (asym > tolerance) {
    std::ostringstream o;
    o << name << " covariance is not symmetric (max |s - s'| = " << asym << ")";
    throw InvalidArgument(o.str());
  }
  return asym;
}

[[noreturn]] void throwIndefinite(const std::string& name, double lowest, double scale) {
  std::ostringstream o;
  o << name << " covariance lost positive definiteness (smallest eigenvalue " << lowest
    << ", largest variance " << scale << ")";
  throw NumericalError(o.str());
}

}  // namespace

void requireGaussian(const Vec& m, const Mat& s, std::string_view what) {
  const std::string name(what);
  requireShape(m, s, name);
  const double scale = std::max(1.0, largestVariance(s));
  requireNearlySymmetric(s, 1e-9 * scale, name);
  if (s.size() == 0) return;
  const double lowest = lowestEigenvalue(0.5 * (s + s.transpose()));
  if (lowest < -1e-8 * scale) {
    std::ostringstream o;
    o << name << " covariance is not positive semi-definite (smallest eigenvalue " << lowest << ")";
    throw InvalidArgument(o.str());
  }
}

const Mat& admitGaussian(const Vec& m, const Mat& s, std::string_view what, Mat& repaired) {
  const std::string name(what);
  requireShape(m, s, name);
  if (s.size() == 0) return s;
  const double scale = largestVariance(s);
  const double tolerance = kCovarianceRounding * scale + kCovarianceFloor;
  const double asym = requireNearlySymmetric(s, tolerance, name);
  const bool symmetric = asym == 0.0;
  const Mat* sym = &s;
  if (!symmetric) {
    repaired = 0.5 * (s + s.transpose());
    sym = &repaired;
  }
  const double lowest = lowestEigenvalue(*sym);
  if (lowest >= -kMachineRounding * scale) return *sym;
  if (lowest < -tolerance) throwIndefinite(name, lowest, scale);
  repaired = liftedToPsd(*sym);
  return repaired;
}

bool repairComputedCovariance(Mat& s, double scale, std::string_view what) {
  if (s.size() == 0) return false;
  const double asym = (s - s.transpose()).cwiseAbs().maxCoeff();
  if (asym > 0.0) s = 0.5 * (s + s.transpose());
  const double lowest = lowestEigenvalue(s);
  if (lowest >= -kMachineRounding * largestVariance(s)) return asym > 0.0;
  const double tolerance = kCovarianceRounding * std::max(scale, largestVariance(s)) + kCovarianceFloor;
  if (lowest < -tolerance) throwIndefinite(std::string(what), lowest, scale);
  s = liftedToPsd(s);
  return true;
}

}  // namespace pilco
