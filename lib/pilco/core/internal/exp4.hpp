#pragma once
// The four-wide AVX2 exponential behind fast_exp.hpp, and its eight-wide AVX-512 twin, inline
// so that fused kernels (GP moment matching's pair sums) can apply them to values still in
// registers.
#if defined(__AVX2__) && defined(__FMA__)
#include <cmath>

#include <immintrin.h>

namespace pilco::internal {

// The Taylor coefficients of exp(r), highest degree first (Horner's order).
inline constexpr double kExpTaylor[13] = {1.0 / 479001600.0, 1.0 / 39916800.0, 1.0 / 3628800.0,
                                          1.0 / 362880.0,    1.0 / 40320.0,    1.0 / 5040.0,
                                          1.0 / 720.0,       1.0 / 120.0,      1.0 / 24.0,
                                          1.0 / 6.0,         0.5,              1.0,
                                          1.0};

// exp(x) = 2^k exp(r), k = round(x / ln 2), |r| <= ln(2) / 2, with exp(r) from its Taylor
// series to degree 12 (truncation below 2e-16 relative); 2^k is assembled in the exponent
// bits. Four values at a time.
// exp(x) for x <= 709, finite (the caller's guarantee): without exp4's blends for NaN, +Inf
// and underflow. Below -708 it gives exp(-708) = 3.3e-308 instead of a smaller number or 0, an
// absolute difference that no sum of kernel terms can notice.
inline __attribute__((always_inline)) __m256d exp4Bounded(__m256d x) {
  const __m256d shifter = _mm256_set1_pd(6755399441055744.0);  // 1.5 * 2^52
  const __m256d xc = _mm256_max_pd(x, _mm256_set1_pd(-708.0));
  const __m256d shifted = _mm256_fmadd_pd(xc, _mm256_set1_pd(1.4426950408889634), shifter);
  const __m256d k = _mm256_sub_pd(shifted, shifter);
  __m256d r = _mm256_fnmadd_pd(k, _mm256_set1_pd(6.93147180369123816490e-01), xc);
  r = _mm256_fnmadd_pd(k, _mm256_set1_pd(1.90821492927058770002e-10), r);
  __m256d p = _mm256_set1_pd(kExpTaylor[0]);
  for (int i = 1; i < 13; ++i) p = _mm256_fmadd_pd(p, r, _mm256_set1_pd(kExpTaylor[i]));
  const __m256i bits = _mm256_slli_epi64(
      _mm256_add_epi64(_mm256_castpd_si256(shifted), _mm256_set1_epi64x(1023)), 52);
  return _mm256_mul_pd(p, _mm256_castsi256_pd(bits));
}

// exp8Bounded: exp4Bounded on eight values (AVX-512), the same operations in the same order,
// so that each lane's result is exp4Bounded's bit for bit. For code compiled for AVX-512 or
// inside a function with target("avx512f") (the library's build leaves AVX-512 off and
// chooses such kernels at run time). GCC 12's unmasked forms of max and shift fill an
// undefined register and warn about it, so the zero-masked forms with every lane stand in.
__attribute__((target("avx512f"), always_inline)) inline __m512d exp8Bounded(__m512d x) {
  const __m512d shifter = _mm512_set1_pd(6755399441055744.0);
  const __m512d xc = _mm512_maskz_max_pd(0xFF, x, _mm512_set1_pd(-708.0));
  const __m512d shifted = _mm512_fmadd_pd(xc, _mm512_set1_pd(1.4426950408889634), shifter);
  const __m512d k = _mm512_sub_pd(shifted, shifter);
  __m512d r = _mm512_fnmadd_pd(k, _mm512_set1_pd(6.93147180369123816490e-01), xc);
  r = _mm512_fnmadd_pd(k, _mm512_set1_pd(1.90821492927058770002e-10), r);
  __m512d p = _mm512_set1_pd(kExpTaylor[0]);
  for (int i = 1; i < 13; ++i) p = _mm512_fmadd_pd(p, r, _mm512_set1_pd(kExpTaylor[i]));
  const __m512i bits = _mm512_maskz_slli_epi64(
      0xFF, _mm512_add_epi64(_mm512_castpd_si512(shifted), _mm512_set1_epi64(1023)), 52);
  return _mm512_mul_pd(p, _mm512_castsi512_pd(bits));
}

// exp(x) for any x: 0 below exp(-708), +Inf above exp(709), NaN stays NaN.
inline __attribute__((always_inline)) __m256d exp4(__m256d x) {
  const __m256d lo = _mm256_set1_pd(-708.0);
  const __m256d hi = _mm256_set1_pd(709.0);
  __m256d result = exp4Bounded(_mm256_min_pd(x, hi));
  result = _mm256_blendv_pd(result, _mm256_setzero_pd(), _mm256_cmp_pd(x, lo, _CMP_LT_OQ));
  result = _mm256_blendv_pd(result, _mm256_set1_pd(HUGE_VAL), _mm256_cmp_pd(x, hi, _CMP_GT_OQ));
  return _mm256_blendv_pd(result, x, _mm256_cmp_pd(x, x, _CMP_UNORD_Q));  // NaN stays NaN
}

}  // namespace pilco::internal

#endif
