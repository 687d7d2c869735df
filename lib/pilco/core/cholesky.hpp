#pragma once
// Cholesky factorisation that recovers from loss of positive definiteness by adding jitter.
#include "pilco/core/types.hpp"

namespace pilco {

struct RobustCholesky {
  Eigen::LLT<Mat> llt;
  double jitter = 0.0;  ///< diagonal jitter that was finally needed (0 when none)
};

/// Factorise a (symmetric) matrix A. If A is not numerically positive definite, retry with
/// jitter 1e-10, 1e-9, ... (relative to the mean diagonal) up to `maxJitter`; throws
/// NumericalError when even that fails or A is not finite.
RobustCholesky robustCholesky(const Mat& a, double maxJitter = 1e-2);

/// A^{-1} from the Cholesky factorisation A = L L': L^{-1} by blocks, then L^{-T} L^{-1} by
/// blocks, about n^3 / 3 flops each where solving A X = I takes 2 n^3. Symmetric exactly.
Mat inverseFromCholesky(const Eigen::LLT<Mat>& llt);

}  // namespace pilco
