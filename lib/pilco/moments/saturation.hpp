#pragma once
// Squashing of unconstrained controls into [-maxU, maxU]:
//   sat(x) = maxU * (9 sin x + sin 3x) / 8,
// the third-order Fourier approximation of a hard limit; its moments under a Gaussian follow
// from those of sin x and sin 3x (see trig.hpp and sinusoids.hpp): with u = x_i, w = x_j,
//   E[sat] = maxU (9 e^{-s_ii/2} sin m_i + e^{-9 s_ii/2} sin 3 m_i) / 8,
//   cov(sat_k, sat_l) = maxU_k maxU_l / 64 * sum over the four pairs (p, q) in {1, 3}^2 of
//                       c_p c_q cov(sin p u, sin q w),  c_1 = 9, c_3 = 1,
//   C(:, k) = s^{-1} cov(x, sat_k) = e_i maxU_k (9 E[cos u] + 3 E[cos 3u]) / 8 (Stein's lemma).
#include <vector>

#include "pilco/core/gaussian_map.hpp"

namespace pilco {

/// gSat: y_k = maxU_k (9 sin x_{i_k} + sin 3 x_{i_k}) / 8 for the chosen indices of x ~ N(m, s).
/// Returns the moments of y (I outputs), C = s^{-1} cov(x, y) (D x I), and with
/// Derivatives::Input (or All) all derivatives with respect to m and s.
/// `maxU` has I entries (or one, used for every index). Validates (m, s), the indices and
/// maxU (finite) and throws InvalidArgument otherwise.
GaussianMap saturate(const Vec& m, const Mat& s, const std::vector<Index>& indices,
                     const Vec& maxU, Derivatives derivs = Derivatives::None);

/// The squashing function at a point, for rollouts: x and maxU of equal size (or maxU of
/// size one).
Vec saturatePoint(const Vec& x, const Vec& maxU);

}  // namespace pilco
