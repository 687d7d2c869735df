#pragma once
// Argument validation for the public entry points of blocks. Every check throws
// InvalidArgument with a message naming the argument and what was expected.
#include <string_view>

#include "pilco/core/types.hpp"

namespace pilco {

void requireFinite(const Mat& a, std::string_view what);
void requireSize(const Mat& a, Index rows, Index cols, std::string_view what);
void requireVectorSize(const Vec& v, Index n, std::string_view what);

/// A covariance: square, matching the mean, finite, symmetric and positive semi-definite
/// (up to a small relative tolerance; moment-matched covariances are often singular).
void requireGaussian(const Vec& m, const Mat& s, std::string_view what);

}  // namespace pilco
