#pragma once
// The common engine behind gSin, gTrig and gSat: exact moments of sums of sinusoids of single
// Gaussian variables. Internal to the moments module; the public entry points are in trig.hpp
// and saturation.hpp.
//
// Each output is a sum of terms a_t sin(u_t) with u_t = f_t x_{v_t} + q_t pi/2, x ~ N(m, s).
// With mu_t = f_t m_{v_t} + q_t pi/2, sigma2_t = f_t^2 s_{v_t v_t}, and for two terms t, r
// c_tr = f_t f_r s_{v_t v_r}:
//   E[sin u_t]            = exp(-sigma2_t / 2) sin mu_t
//   cov(sin u_t, sin u_r) = exp(-(sigma2_t + sigma2_r) / 2) / 2
//                           * [expm1(c_tr) cos(mu_t - mu_r) - expm1(-c_tr) cos(mu_t + mu_r)]
// (from sin u sin w = (cos(u - w) - cos(u + w)) / 2 and E[cos w'x] = exp(-w's w / 2) cos w'm;
// the expm1 form avoids the cancellation of E[y y'] - E[y] E[y]' for small variances), and by
// Stein's lemma cov(x, sin u_t) = s(:, v_t) f_t E[cos u_t], so the t-th term adds
// f_t a_t exp(-sigma2_t / 2) cos mu_t to row v_t of C = s^{-1} cov(x, y), without inverting s.
#include <vector>

#include "pilco/core/gaussian_map.hpp"

namespace pilco::detail {

/// One term a * sin(f x_v + q pi/2) of output `output`.
struct SinusoidTerm {
  Index output;
  Index variable;
  double frequency;
  double amplitude;
  int quarterTurns;  ///< phase in multiples of pi/2: 0 gives sin, 1 gives cos
};

/// Moments of y_k = sum of the terms with output k, for k < `outputs`. Expects validated
/// (m, s) and terms whose variables index m. With `derivatives`, fills dMdm .. dCds in the
/// symmetric convention of gaussian_map.hpp.
GaussianMap sinusoidMoments(const Vec& m, const Mat& s, const std::vector<SinusoidTerm>& terms,
                            Index outputs, bool derivatives);

/// Throws InvalidArgument unless every index lies in [0, dim).
void requireIndicesInRange(const std::vector<Index>& indices, Index dim, const char* what);

/// The per-index factors: empty gives ones, one entry is used for every index, otherwise one
/// entry per index. Throws InvalidArgument on a wrong size or a non-finite entry.
Vec expandScale(const Vec& scale, std::size_t count, const char* what);

}  // namespace pilco::detail
