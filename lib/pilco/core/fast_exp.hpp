#pragma once
// A vectorisable exponential for the n x n kernel terms of GP moment matching, where the
// exponentials are the bulk of the work. Accurate to about 2 ulp over the whole double range
// (results below exp(-708) are flushed to zero, above exp(709) they are +Inf; NaN stays NaN).
#include "pilco/core/types.hpp"

namespace pilco {

/// x[i] <- exp(x[i]) for i < n.
void expInPlace(double* x, Index n);

/// Q(i, j) <- exp(Q(i, j) + u(i) + v(j)), the kernel-term exponent with its row and column
/// offsets added in the same pass.
void expWithOffsetsInPlace(Mat& Q, const Vec& u, const Vec& v);

}  // namespace pilco
