#pragma once
// Moments of trigonometric functions of Gaussian variables, exact (no linearisation).
//
// For x ~ N(m, s) and a_k = x_{i_k}:
//   E[sin a] = exp(-s_aa/2) sin m_a,  E[cos a] = exp(-s_aa/2) cos m_a,
// second moments from the product formulas sin a sin b = (cos(a-b) - cos(a+b))/2 etc., with
// V[a +- b] = s_aa + s_bb +- 2 s_ab; written as covariances directly,
//   cov(sin a, sin b) = exp(-(s_aa + s_bb)/2) / 2
//                       * [(exp(s_ab) - 1) cos(m_a - m_b) - (exp(-s_ab) - 1) cos(m_a + m_b)]
// (cos a is sin(a + pi/2)), and by Stein's lemma
//   cov(x, sin a) = s(:, a) E[cos a],  cov(x, cos a) = -s(:, a) E[sin a],
// so C = s^{-1} cov(x, y) has the closed form e_a (rows of the identity) times those means and
// s is never inverted (it may be singular).
//
// Both functions validate (m, s) with requireGaussian, the indices (in [0, D)) and the scale
// (empty: ones; one entry: used for every index; else one entry per index), and throw
// InvalidArgument otherwise. Derivatives::Input and Derivatives::All are the same here (there
// are no parameters): they fill dMdm .. dCds in the symmetric convention of gaussian_map.hpp.
#include <vector>

#include "pilco/core/gaussian_map.hpp"

namespace pilco {

/// gTrig: y = [e_1 sin x_{i_1}; e_1 cos x_{i_1}; e_2 sin x_{i_2}; e_2 cos x_{i_2}; ...]
/// (interleaved per angle, 2I outputs). `scale` (I entries) defaults to ones.
/// Derivatives::Input (or All) fills dMdm .. dCds.
GaussianMap trigAugment(const Vec& m, const Mat& s, const std::vector<Index>& angles,
                        const Vec& scale = Vec(), Derivatives derivs = Derivatives::None);

/// gSin: y_k = e_k sin x_{i_k} (I outputs). `scale` defaults to ones.
GaussianMap sineMoments(const Vec& m, const Mat& s, const std::vector<Index>& indices,
                        const Vec& scale = Vec(), Derivatives derivs = Derivatives::None);

}  // namespace pilco
