#include "pilco/core/fast_exp.hpp"

#include <cmath>

#include "pilco/core/internal/exp4.hpp"

namespace pilco {

#if defined(__AVX2__) && defined(__FMA__)
using internal::exp4;
#endif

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
