#include "pilco/core/fast_exp.hpp"

#include <cmath>

#if defined(__AVX2__) && defined(__FMA__)
#include <immintrin.h>
#endif

namespace pilco {
namespace {

#if defined(__AVX2__) && defined(__FMA__)

// exp(x) = 2^k exp(r), k = round(x / ln 2), |r| <= ln(2) / 2, with exp(r) from its Taylor
// series to degree 12 (truncation below 2e-16 relative); 2^k is assembled in the exponent
// bits. Four values at a time.
inline __attribute__((always_inline)) __m256d exp4(__m256d x) {
  const __m256d lo = _mm256_set1_pd(-708.0);
  const __m256d hi = _mm256_set1_pd(709.0);
  const __m256d shifter = _mm256_set1_pd(6755399441055744.0);  // 1.5 * 2^52
  const __m256d xc = _mm256_min_pd(_mm256_max_pd(x, lo), hi);
  const __m256d shifted = _mm256_fmadd_pd(xc, _mm256_set1_pd(1.4426950408889634), shifter);
  const __m256d k = _mm256_sub_pd(shifted, shifter);
  __m256d r = _mm256_fnmadd_pd(k, _mm256_set1_pd(6.93147180369123816490e-01), xc);
  r = _mm256_fnmadd_pd(k, _mm256_set1_pd(1.90821492927058770002e-10), r);
  constexpr double c[13] = {1.0 / 479001600.0, 1.0 / 39916800.0, 1.0 / 3628800.0, 1.0 / 362880.0,
                            1.0 / 40320.0,     1.0 / 5040.0,     1.0 / 720.0,     1.0 / 120.0,
                            1.0 / 24.0,        1.0 / 6.0,        0.5,             1.0,
                            1.0};
  __m256d p = _mm256_set1_pd(c[0]);
  for (int i = 1; i < 13; ++i) p = _mm256_fmadd_pd(p, r, _mm256_set1_pd(c[i]));
  const __m256i bits = _mm256_slli_epi64(
      _mm256_add_epi64(_mm256_castpd_si256(shifted), _mm256_set1_epi64x(1023)), 52);
  __m256d result = _mm256_mul_pd(p, _mm256_castsi256_pd(bits));
  result = _mm256_blendv_pd(result, _mm256_setzero_pd(), _mm256_cmp_pd(x, lo, _CMP_LT_OQ));
  result = _mm256_blendv_pd(result, _mm256_set1_pd(HUGE_VAL), _mm256_cmp_pd(x, hi, _CMP_GT_OQ));
  return _mm256_blendv_pd(result, x, _mm256_cmp_pd(x, x, _CMP_UNORD_Q));  // NaN stays NaN
}

#endif

}  // namespace

void expInPlace(double* x, Index n) {
#if defined(__AVX2__) && defined(__FMA__)
  Index i = 0;
  for (; i + 4 <= n; i += 4) _mm256_storeu_pd(x + i, exp4(_mm256_loadu_pd(x + i)));
  if (i < n) {  // the tail through the same kernel, so every entry gets the same rounding
    alignas(32) double tail[4] = {0.0, 0.0, 0.0, 0.0};
    for (Index j = i; j < n; ++j) tail[j - i] = x[j];
    _mm256_store_pd(tail, exp4(_mm256_load_pd(tail)));
    for (Index j = i; j < n; ++j) x[j] = tail[j - i];
  }
#else
  for (Index i = 0; i < n; ++i) x[i] = std::exp(x[i]);
#endif
}

void expWithOffsetsInPlace(Mat& Q, const Vec& u, const Vec& v) {
  const Index rows = Q.rows();
  for (Index j = 0; j < Q.cols(); ++j) {
    double* col = Q.col(j).data();
    const double vj = v(j);
#if defined(__AVX2__) && defined(__FMA__)
    const __m256d vv = _mm256_set1_pd(vj);
    Index i = 0;
    // Four independent packets per iteration hide the latency of the polynomial's FMA chain.
    for (; i + 16 <= rows; i += 16) {
      const __m256d e0 = _mm256_add_pd(_mm256_add_pd(_mm256_loadu_pd(col + i), _mm256_loadu_pd(u.data() + i)), vv);
      const __m256d e1 = _mm256_add_pd(_mm256_add_pd(_mm256_loadu_pd(col + i + 4), _mm256_loadu_pd(u.data() + i + 4)), vv);
      const __m256d e2 = _mm256_add_pd(_mm256_add_pd(_mm256_loadu_pd(col + i + 8), _mm256_loadu_pd(u.data() + i + 8)), vv);
      const __m256d e3 = _mm256_add_pd(_mm256_add_pd(_mm256_loadu_pd(col + i + 12), _mm256_loadu_pd(u.data() + i + 12)), vv);
      const __m256d r0 = exp4(e0);
      const __m256d r1 = exp4(e1);
      const __m256d r2 = exp4(e2);
      const __m256d r3 = exp4(e3);
      _mm256_storeu_pd(col + i, r0);
      _mm256_storeu_pd(col + i + 4, r1);
      _mm256_storeu_pd(col + i + 8, r2);
      _mm256_storeu_pd(col + i + 12, r3);
    }
    for (; i + 4 <= rows; i += 4) {
      const __m256d e = _mm256_add_pd(_mm256_add_pd(_mm256_loadu_pd(col + i), _mm256_loadu_pd(u.data() + i)), vv);
      _mm256_storeu_pd(col + i, exp4(e));
    }
    const Index tail = i;
    for (; i < rows; ++i) col[i] += u(i) + vj;
    expInPlace(col + tail, rows - tail);
#else
    for (Index i = 0; i < rows; ++i) col[i] = std::exp(col[i] + u(i) + vj);
#endif
  }
}

}  // namespace pilco
