#pragma once
// Squashing of unconstrained controls into [-maxU, maxU]:
//   sat(x) = maxU * (9 sin x + sin 3x) / 8,
// the third-order Fourier approximation of a hard limit; its moments under a Gaussian follow
// from those of sin x and sin 3x (see trig.hpp).
#include <vector>

#include "pilco/core/gaussian_map.hpp"

namespace pilco {

/// gSat: y_k = maxU_k (9 sin x_{i_k} + sin 3 x_{i_k}) / 8 for the chosen indices of x ~ N(m, s).
/// Returns the moments of y (I outputs), C = s^{-1} cov(x, y) (D x I), and with
/// Derivatives::Input (or All) all derivatives with respect to m and s.
GaussianMap saturate(const Vec& m, const Mat& s, const std::vector<Index>& indices,
                     const Vec& maxU, Derivatives derivs = Derivatives::None);

/// The squashing function at a point, for rollouts.
Vec saturatePoint(const Vec& x, const Vec& maxU);

}  // namespace pilco
