#pragma once
// Argument validation for the public entry points of blocks. Every check throws
// InvalidArgument with a message naming the argument and what was expected, except where a
// computed covariance has lost definiteness: that is a NumericalError.
#include <string_view>

#include "pilco/core/types.hpp"

namespace pilco {

/// The largest magnitude of a measured value pilco trains on: beyond any state or control of a
/// physical plant in SI units, and where double precision no longer resolves the differences
/// between data points that a GP model is made of.
inline constexpr double kMaxDataMagnitude = 1e15;

void requireFinite(const Mat& a, std::string_view what);
void requireSize(const Mat& a, Index rows, Index cols, std::string_view what);
void requireVectorSize(const Vec& v, Index n, std::string_view what);

/// A covariance given by the caller (a start distribution, a noise covariance): square,
/// matching the mean, finite, symmetric and positive semi-definite up to a small relative
/// tolerance (moment-matched covariances are often singular). InvalidArgument otherwise.
void requireGaussian(const Vec& m, const Mat& s, std::string_view what);

/// Relative size of the rounding a computed covariance may carry: asymmetry and negative
/// eigenvalues down to -kCovarianceRounding * (largest variance) - kCovarianceFloor.
inline constexpr double kCovarianceRounding = 1e-7;
inline constexpr double kCovarianceFloor = 1e-10;

/// A covariance the library computed (the input of a block inside a chain of predictions).
/// Shape and finiteness are checked as by requireGaussian (InvalidArgument). Asymmetry and
/// negative eigenvalues within rounding are repaired: the matrix is symmetrised and its
/// negative eigenvalues are lifted to zero. A negative eigenvalue beyond rounding is a real
/// loss of definiteness and throws NumericalError. Returns `s` itself when it needs no repair,
/// else `repaired`, which then holds the repaired matrix.
[[nodiscard]] const Mat& admitGaussian(const Vec& m, const Mat& s, std::string_view what,
                                       Mat& repaired);

/// Repairs a covariance in place that a block has just computed as the difference of larger
/// quantities (E[f f'] - M M'): `scale` is the size of what was cancelled; eigenvalues down to
/// -kCovarianceRounding * scale - kCovarianceFloor are lifted to zero. Beyond that,
/// NumericalError. Returns true when the matrix was changed.
bool repairComputedCovariance(Mat& s, double scale, std::string_view what);

}  // namespace pilco
