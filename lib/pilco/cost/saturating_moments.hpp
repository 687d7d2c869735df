#pragma once
// The moments of the saturating cost (lossSat), shared by SaturatingCost and DistanceCost.
// Internal to the cost module.
//
// For c(x) = 1 - exp(-(x - z)' W (x - z) / 2), x ~ N(m, s), d = m - z, W = F F' (F is D x r,
// r = rank W) and B_k = I_r + k F' s F:
//   q    = E[1 - c] = det(B_1)^{-1/2} exp(-d' A d / 2),   A   = W (I + sW)^{-1} = F B_1^{-1} F'
//   r2   = E[(1 - c)^2] = det(B_2)^{-1/2} exp(-d' A_2 d / 2),  A_2 = 2W (I + 2sW)^{-1} = 2 F B_2^{-1} F'
//   L    = 1 - q,  S = r2 - q^2 (set to 0 below 1e-12, as in the seed, sec. 3.3.2.1)
//   dL/dm = q (A d)',           dL/ds = q (A - A d d' A) / 2
//   dS/dm = -r2 (A_2 d)' + 2 q^2 (A d)',
//   dS/ds = r2 (A_2 d d' A_2 - A_2) / 2 - q^2 (A d d' A - A)
//   C    = q A d = (dL/dm)',    dC/dm = q (A - A d d' A),
//   dC_i/ds_jk = C_i (A d d' A - A)_jk / 2 - q (A_ij (A d)_k + A_ik (A d)_j) / 2.
// (Sylvester's determinant identity gives det(I + k sW) = det(B_k); working with F avoids
// inverting W and reduces the solves to the rank of W.) The derivatives with respect to s are
// symmetric matrices, which is the symmetric convention of gaussian_map.hpp.
#include <string_view>

#include "pilco/core/gaussian_map.hpp"

namespace pilco::detail {

/// Throws InvalidArgument unless W is square of size n, finite, symmetric and positive
/// semi-definite (relative tolerances as requireGaussian).
void requireSymmetricPsd(const Mat& w, Index n, std::string_view what);

/// A factor F with W = F F' for a symmetric positive semi-definite W; directions with
/// eigenvalue below 1e-14 of the largest are dropped, so F has rank(W) columns.
Mat psdFactor(const Mat& w);

/// lossSat for W = F F' and target z at x ~ N(m, s). L and S always; with derivs also dLdm,
/// dLds, dSdm, dSds; C always and dCdm, dCds with derivs, when `crossCovariance` is set.
CostMoments saturatingMoments(const Mat& factor, const Vec& z, const Vec& m, const Mat& s,
                              Derivatives derivs, bool crossCovariance);

}  // namespace pilco::detail
