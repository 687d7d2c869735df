#include "pilco/gp/internal/pair_sums.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <vector>

#include "pilco/core/internal/exp4.hpp"
#include "pilco/gp/moment_matching.hpp"  // the kernels' width, chosen for the process

namespace pilco {

namespace {

bool cpuHasAvx512() {
#if defined(__AVX2__) && defined(__FMA__)
  static const bool has = __builtin_cpu_supports("avx512f");
  return has;
#else
  return false;
#endif
}

std::atomic<bool>& wideChoice() {
  static std::atomic<bool> wide{cpuHasAvx512()};
  return wide;
}

}  // namespace

bool widePairKernelsAvailable() { return cpuHasAvx512(); }

bool widePairKernels() { return wideChoice().load(std::memory_order_relaxed); }

const char* pairKernelsName() {
#if defined(__AVX2__) && defined(__FMA__)
  return widePairKernels() ? "AVX-512, eight rows at a time" : "AVX2, four rows at a time";
#else
  return "blocked";
#endif
}

void setWidePairKernels(bool wide) { wideChoice().store(wide && cpuHasAvx512(), std::memory_order_relaxed); }

}  // namespace pilco

namespace pilco::internal {

#if defined(__AVX2__) && defined(__FMA__)
namespace {

// The operands laid out for the kernel, per thread so that their storage is reused.
struct Workspace {
  std::vector<double> a;     // A by columns, rows padded to a multiple of 4 (zeros)
  std::vector<double> u;     // u, padded with -1e300 so that padded terms are exp(...) = 0
  std::vector<double> ba;    // betaA, padded with zeros
  std::vector<double> rhs;   // per j: betaB_j, betaB_j B_j (D + 1 values), or betaB_j alone
  std::vector<double> b;     // B by rows
  std::vector<double> w;     // w
  std::vector<double> cacc;  // per j: four partial column sums
  std::vector<double> prod;  // (D + 1) columns of na4 rows: sum_j Q(i, j) rhs_j
};

inline double horizontalSum(__m256d v) {
  const __m128d s = _mm_add_pd(_mm256_castpd256_pd128(v), _mm256_extractf128_pd(v, 1));
  return _mm_cvtsd_f64(_mm_add_sd(s, _mm_unpackhi_pd(s, s)));
}

// The exponentials of four columns j, j + 1, j + 2, j + 3 for the rows held in ai and ui: four
// independent chains, so that their latencies overlap. emax keeps the largest exponent: the
// bounded exponential is exact only up to 709, so a larger one sends the pair to the blocked
// path.
template <int D>
inline __attribute__((always_inline)) void exponent4(const __m256d (&ai)[D], __m256d ui, const double* b,
                                                     const double* w, Index j, __m256d (&q)[4],
                                                     __m256d& emax) {
  __m256d e[4];
  for (int t = 0; t < 4; ++t) e[t] = _mm256_add_pd(ui, _mm256_broadcast_sd(w + j + t));
  for (int k = 0; k < D; ++k)
    for (int t = 0; t < 4; ++t) e[t] = _mm256_fmadd_pd(ai[k], _mm256_broadcast_sd(b + (j + t) * D + k), e[t]);
  for (int t = 0; t < 4; ++t) emax = _mm256_max_pd(emax, e[t]);
  for (int t = 0; t < 4; ++t) q[t] = internal::exp4Bounded(e[t]);
}

// exponent4 for eight rows (AVX-512): per lane the same operations in the same order.
template <int D>
__attribute__((target("avx512f"), always_inline)) inline void exponent8(const __m512d (&ai)[D], __m512d ui,
                                                                       const double* b, const double* w, Index j,
                                                                       __m512d (&q)[4], __m512d& emax) {
  __m512d e[4];
  for (int t = 0; t < 4; ++t) e[t] = _mm512_add_pd(ui, _mm512_set1_pd(w[j + t]));
  for (int k = 0; k < D; ++k)
    for (int t = 0; t < 4; ++t) e[t] = _mm512_fmadd_pd(ai[k], _mm512_set1_pd(b[(j + t) * D + k]), e[t]);
  for (int t = 0; t < 4; ++t) emax = _mm512_maskz_max_pd(0xFF, emax, e[t]);
  for (int t = 0; t < 4; ++t) q[t] = internal::exp8Bounded(e[t]);
}

__attribute__((target("avx512f"), always_inline)) inline __m256d lowHalf(__m512d v) {
  return _mm512_maskz_extractf64x4_pd(0xF, v, 0);  // not the cast: GCC 12 defines it by the unmasked form
}
__attribute__((target("avx512f"), always_inline)) inline __m256d highHalf(__m512d v) {
  return _mm512_maskz_extractf64x4_pd(0xF, v, 1);  // GCC 12's unmasked form warns (as in exp8Bounded)
}

// Whether every lane's largest exponent is within the bounded exponential's range (a NaN is not).
inline bool withinExpRange(const double* lanes, int count) {
  return std::all_of(lanes, lanes + count, [](double e) { return e <= 709.0; });
}

// Four rows i at a time; for each, every column j: the exponent from D products, its
// exponential, and the terms' contributions to the row sums (kept in registers over j) and to
// the column sums (four partial sums per j in memory). The columns are padded to a multiple of
// four (with zero weights), so that they go four at a time.
template <int D>
bool kernel(Index na4, Index nb4, Workspace& ws, bool derivs, double& value) {
  const double* a = ws.a.data();
  const double* b = ws.b.data();
  const double* w = ws.w.data();
  const double* rhs = ws.rhs.data();
  double* cacc = ws.cacc.data();
  __m256d total = _mm256_setzero_pd();
  __m256d emax = _mm256_set1_pd(-HUGE_VAL);
  for (Index i0 = 0; i0 < na4; i0 += 4) {
    __m256d ai[D];
    for (int k = 0; k < D; ++k) ai[k] = _mm256_loadu_pd(a + k * na4 + i0);
    const __m256d ui = _mm256_loadu_pd(ws.u.data() + i0);
    const __m256d bai = _mm256_loadu_pd(ws.ba.data() + i0);
    __m256d q[4];
    if (!derivs) {
      // The same additions in the same order as p[0] below: J alone equals J with its
      // gradient bit for bit, which the policy search's lazy gradient relies on.
      __m256d acc = _mm256_setzero_pd();
      for (Index j = 0; j < nb4; j += 4) {
        exponent4<D>(ai, ui, b, w, j, q, emax);
        for (int t = 0; t < 4; ++t) acc = _mm256_fmadd_pd(q[t], _mm256_broadcast_sd(rhs + j + t), acc);
      }
      total = _mm256_fmadd_pd(bai, acc, total);
      continue;
    }
    __m256d p[D + 1];
    for (int k = 0; k <= D; ++k) p[k] = _mm256_setzero_pd();
    for (Index j = 0; j < nb4; j += 4) {
      exponent4<D>(ai, ui, b, w, j, q, emax);
      for (int t = 0; t < 4; ++t) {
        double* cj = cacc + 4 * (j + t);
        _mm256_storeu_pd(cj, _mm256_fmadd_pd(bai, q[t], _mm256_loadu_pd(cj)));
        const double* rj = rhs + (j + t) * (D + 1);
        for (int k = 0; k <= D; ++k) p[k] = _mm256_fmadd_pd(q[t], _mm256_broadcast_sd(rj + k), p[k]);
      }
    }
    for (int k = 0; k <= D; ++k) _mm256_storeu_pd(ws.prod.data() + k * na4 + i0, p[k]);
    total = _mm256_fmadd_pd(bai, p[0], total);
  }
  value = horizontalSum(total);
  alignas(32) double m[4];
  _mm256_store_pd(m, emax);
  return withinExpRange(m, 4);
}

// kernel for eight rows at a time (AVX-512), na8 a multiple of 8. Each row's sums take the same
// operations in the same order as in kernel, and the sums over rows (value, column sums) take
// the two halves of eight rows in turn, as kernel takes two blocks of four: the results are
// kernel's bit for bit. The padding rows (u = -1e300, betaA = 0) add exact zeros.
template <int D>
__attribute__((target("avx512f"))) bool kernelWide(Index na8, Index nb4, Workspace& ws, bool derivs,
                                                    double& value) {
  const double* a = ws.a.data();
  const double* b = ws.b.data();
  const double* w = ws.w.data();
  const double* rhs = ws.rhs.data();
  double* cacc = ws.cacc.data();
  __m256d total = _mm256_setzero_pd();
  __m512d emax = _mm512_set1_pd(-HUGE_VAL);
  for (Index i0 = 0; i0 < na8; i0 += 8) {
    __m512d ai[D];
    for (int k = 0; k < D; ++k) ai[k] = _mm512_loadu_pd(a + k * na8 + i0);
    const __m512d ui = _mm512_loadu_pd(ws.u.data() + i0);
    const __m256d baLow = _mm256_loadu_pd(ws.ba.data() + i0), baHigh = _mm256_loadu_pd(ws.ba.data() + i0 + 4);
    __m512d q[4];
    if (!derivs) {
      __m512d acc = _mm512_setzero_pd();
      for (Index j = 0; j < nb4; j += 4) {
        exponent8<D>(ai, ui, b, w, j, q, emax);
        for (int t = 0; t < 4; ++t) acc = _mm512_fmadd_pd(q[t], _mm512_set1_pd(rhs[j + t]), acc);
      }
      total = _mm256_fmadd_pd(baLow, lowHalf(acc), total);
      total = _mm256_fmadd_pd(baHigh, highHalf(acc), total);
      continue;
    }
    __m512d p[D + 1];
    for (int k = 0; k <= D; ++k) p[k] = _mm512_setzero_pd();
    for (Index j = 0; j < nb4; j += 4) {
      exponent8<D>(ai, ui, b, w, j, q, emax);
      for (int t = 0; t < 4; ++t) {
        double* cj = cacc + 4 * (j + t);
        const __m256d low = _mm256_fmadd_pd(baLow, lowHalf(q[t]), _mm256_loadu_pd(cj));
        _mm256_storeu_pd(cj, _mm256_fmadd_pd(baHigh, highHalf(q[t]), low));
        const double* rj = rhs + (j + t) * (D + 1);
        for (int k = 0; k <= D; ++k) p[k] = _mm512_fmadd_pd(q[t], _mm512_set1_pd(rj[k]), p[k]);
      }
    }
    for (int k = 0; k <= D; ++k) _mm512_storeu_pd(ws.prod.data() + k * na8 + i0, p[k]);
    total = _mm256_fmadd_pd(baLow, lowHalf(p[0]), total);
    total = _mm256_fmadd_pd(baHigh, highHalf(p[0]), total);
  }
  value = horizontalSum(total);
  alignas(64) double m[8];
  _mm512_store_pd(m, emax);
  return withinExpRange(m, 8);
}

template <int D>
bool run(const Mat& A, const Vec& u, const Mat& B, const Vec& w, const Vec& betaA, const Vec& betaB,
         bool derivs, double& value, Vec& r, Vec& c, Mat& OmegaB) {
  thread_local Workspace ws;
  const bool wide = widePairKernels();
  const Index rowBlock = wide ? 8 : 4;
  const Index na = A.rows(), nb = B.rows();
  // The rows padded to the kernel's block (4 or 8); the columns go four at a time.
  const Index nar = (na + rowBlock - 1) / rowBlock * rowBlock, nb4 = (nb + 3) / 4 * 4;
  ws.a.assign(static_cast<std::size_t>(nar * D), 0.0);
  ws.u.assign(static_cast<std::size_t>(nar), -1e300);
  ws.ba.assign(static_cast<std::size_t>(nar), 0.0);
  for (int k = 0; k < D; ++k)
    for (Index i = 0; i < na; ++i) ws.a[static_cast<std::size_t>(k * nar + i)] = A(i, k);
  for (Index i = 0; i < na; ++i) {
    ws.u[static_cast<std::size_t>(i)] = u(i);
    ws.ba[static_cast<std::size_t>(i)] = betaA(i);
  }
  ws.w.assign(static_cast<std::size_t>(nb4), -1e300);  // padded columns: exp(...) = 0
  for (Index j = 0; j < nb; ++j) ws.w[static_cast<std::size_t>(j)] = w(j);
  ws.b.assign(static_cast<std::size_t>(nb4 * D), 0.0);
  for (Index j = 0; j < nb; ++j)
    for (int k = 0; k < D; ++k) ws.b[static_cast<std::size_t>(j * D + k)] = B(j, k);
  // The column offset w_j stays in the exponent (as a factor exp(w_j) of the weights it could
  // overflow where the whole term does not).
  const int width = derivs ? D + 1 : 1;
  ws.rhs.assign(static_cast<std::size_t>(nb4 * width), 0.0);  // padded columns weigh zero
  for (Index j = 0; j < nb; ++j) {
    const double weight = betaB(j);
    double* rj = ws.rhs.data() + j * width;
    rj[0] = weight;
    if (derivs)
      for (int k = 0; k < D; ++k) rj[k + 1] = weight * B(j, k);
  }
  if (derivs) {
    ws.cacc.assign(static_cast<std::size_t>(4 * nb4), 0.0);
    ws.prod.resize(static_cast<std::size_t>(nar * (D + 1)));
  }
  if (!(wide ? kernelWide<D>(nar, nb4, ws, derivs, value) : kernel<D>(nar, nb4, ws, derivs, value))) return false;
  if (!derivs) return true;
  r.resize(na);
  OmegaB.resize(na, D);
  for (Index i = 0; i < na; ++i) {
    r(i) = betaA(i) * ws.prod[static_cast<std::size_t>(i)];
    for (int k = 0; k < D; ++k) OmegaB(i, k) = betaA(i) * ws.prod[static_cast<std::size_t>((k + 1) * nar + i)];
  }
  c.resize(nb);
  for (Index j = 0; j < nb; ++j) {
    const double* cj = ws.cacc.data() + 4 * j;
    c(j) = ((cj[0] + cj[1]) + (cj[2] + cj[3])) * ws.rhs[static_cast<std::size_t>(j * width)];
  }
  return true;
}

// The mirrored terms of one tile above the diagonal (rows i0..i0+3 in the lanes of om[t], t the
// column j + t): transposed, so that the columns are the lanes, and added to the sums of the
// columns j..j+3, row by row; with derivs also weighted by the rows' B.
template <int D>
inline __attribute__((always_inline)) void addMirrored(const __m256d (&om)[4], const double* b, Index i0, Index j,
                                                       Index n4, bool derivs, double* colacc) {
  const __m256d t0 = _mm256_unpacklo_pd(om[0], om[1]), t1 = _mm256_unpackhi_pd(om[0], om[1]);
  const __m256d t2 = _mm256_unpacklo_pd(om[2], om[3]), t3 = _mm256_unpackhi_pd(om[2], om[3]);
  const __m256d rows[4] = {_mm256_permute2f128_pd(t0, t2, 0x20), _mm256_permute2f128_pd(t1, t3, 0x20),
                           _mm256_permute2f128_pd(t0, t2, 0x31), _mm256_permute2f128_pd(t1, t3, 0x31)};
  double* c0 = colacc + j;
  __m256d acc = _mm256_loadu_pd(c0);
  for (int s = 0; s < 4; ++s) acc = _mm256_add_pd(acc, rows[s]);
  _mm256_storeu_pd(c0, acc);
  if (!derivs) return;
  for (int k = 0; k < D; ++k) {
    double* ck = colacc + (k + 1) * n4 + j;
    __m256d acck = _mm256_loadu_pd(ck);
    for (int s = 0; s < 4; ++s) acck = _mm256_fmadd_pd(rows[s], _mm256_broadcast_sd(b + (i0 + s) * D + k), acck);
    _mm256_storeu_pd(ck, acck);
  }
}

// The diagonal pair: Omega = W .* Q with W and Q symmetric, so only the terms on and above the
// diagonal are formed, in 4 x 4 tiles: rows i0..i0+3 (lanes) against columns j..j+3. The tile on
// the diagonal holds both orientations of its terms and adds into its rows' sums only. A tile
// above it adds into its rows' sums (in registers over j) and, for the mirrored terms, into its
// columns' sums: transposed, so that the columns are the lanes, and added once per tile to D + 1
// four-wide accumulators of the column block. The row sums r then give the value, in the same
// order with or without the derivative sums.
template <int D>
bool symmetricKernel(Index n, Index n4, const double* W, Workspace& ws, bool derivs) {
  const double* a = ws.a.data();
  const double* b = ws.b.data();
  const double* w = ws.w.data();
  const int width = derivs ? D + 1 : 1;
  double* colacc = ws.cacc.data();  // width x n4: the mirrored sums, by column
  __m256d emax = _mm256_set1_pd(-HUGE_VAL);
  for (Index i0 = 0; i0 < n4; i0 += 4) {
    __m256d ai[D];
    for (int k = 0; k < D; ++k) ai[k] = _mm256_loadu_pd(a + k * n4 + i0);
    const __m256d ui = _mm256_loadu_pd(ws.u.data() + i0);
    // Rows past n (the last block's padding) read no weights.
    const Index valid = std::min<Index>(4, n - i0);
    const __m256i mask = _mm256_cmpgt_epi64(_mm256_set1_epi64x(valid), _mm256_setr_epi64x(0, 1, 2, 3));
    __m256d p[D + 1];
    for (int k = 0; k <= D; ++k) p[k] = _mm256_setzero_pd();
    __m256d q[4], om[4];
    for (Index j = i0; j < n4; j += 4) {
      exponent4<D>(ai, ui, b, w, j, q, emax);
      for (int t = 0; t < 4; ++t) {
        const Index jj = j + t;
        // Padded columns have no weights.
        om[t] = jj < n ? _mm256_mul_pd(q[t], _mm256_maskload_pd(W + jj * n + i0, mask)) : _mm256_setzero_pd();
        p[0] = _mm256_add_pd(p[0], om[t]);
        if (derivs)
          for (int k = 0; k < D; ++k) p[k + 1] = _mm256_fmadd_pd(om[t], _mm256_broadcast_sd(b + jj * D + k), p[k + 1]);
      }
      if (j == i0) continue;  // the diagonal tile: both orientations are among its terms
      addMirrored<D>(om, b, i0, j, n4, derivs, colacc);
    }
    for (int k = 0; k < width; ++k) _mm256_storeu_pd(ws.prod.data() + k * n4 + i0, p[k]);
  }
  alignas(32) double m[4];
  _mm256_store_pd(m, emax);
  return withinExpRange(m, 4);
}

// symmetricKernel for eight rows at a time (AVX-512), n8 rows: the two blocks of four that
// symmetricKernel takes in turn side by side. The first block's diagonal tile (j = i0) lies below
// the diagonal for the second block, which takes no terms there (zeros, which change no sum);
// the next tile is the second block's diagonal one. Each row's sums and each column's mirrored
// sums take the same terms in the same order as in symmetricKernel: its results bit for bit.
template <int D>
__attribute__((target("avx512f"))) bool symmetricKernelWide(Index n, Index n8, Index n4, const double* W,
                                                             Workspace& ws, bool derivs) {
  const double* a = ws.a.data();
  const double* b = ws.b.data();
  const double* w = ws.w.data();
  const int width = derivs ? D + 1 : 1;
  double* colacc = ws.cacc.data();  // width x n4: the mirrored sums, by column
  __m512d emax = _mm512_set1_pd(-HUGE_VAL);
  for (Index i0 = 0; i0 < n8; i0 += 8) {
    __m512d ai[D];
    for (int k = 0; k < D; ++k) ai[k] = _mm512_loadu_pd(a + k * n8 + i0);
    const __m512d ui = _mm512_loadu_pd(ws.u.data() + i0);
    const Index valid = std::min<Index>(8, n - i0);  // rows past n read no weights
    const auto rows = static_cast<__mmask8>((1u << valid) - 1u);
    __m512d p[D + 1];
    for (int k = 0; k <= D; ++k) p[k] = _mm512_setzero_pd();
    __m512d q[4], om[4];
    for (Index j = i0; j < n4; j += 4) {
      exponent8<D>(ai, ui, b, w, j, q, emax);
      const __mmask8 m = j == i0 ? static_cast<__mmask8>(rows & 0x0Fu) : rows;
      for (int t = 0; t < 4; ++t) {
        const Index jj = j + t;
        om[t] = jj < n ? _mm512_maskz_mul_pd(m, q[t], _mm512_maskz_loadu_pd(m, W + jj * n + i0)) : _mm512_setzero_pd();
        p[0] = _mm512_add_pd(p[0], om[t]);
        if (derivs)
          for (int k = 0; k < D; ++k) p[k + 1] = _mm512_fmadd_pd(om[t], _mm512_set1_pd(b[jj * D + k]), p[k + 1]);
      }
      if (j == i0) continue;  // the first block's diagonal tile
      const __m256d low[4] = {lowHalf(om[0]), lowHalf(om[1]), lowHalf(om[2]), lowHalf(om[3])};
      addMirrored<D>(low, b, i0, j, n4, derivs, colacc);
      if (j == i0 + 4) continue;  // the second block's diagonal tile
      const __m256d high[4] = {highHalf(om[0]), highHalf(om[1]), highHalf(om[2]), highHalf(om[3])};
      addMirrored<D>(high, b, i0 + 4, j, n4, derivs, colacc);
    }
    for (int k = 0; k < width; ++k) _mm512_storeu_pd(ws.prod.data() + k * n8 + i0, p[k]);
  }
  alignas(64) double m[8];
  _mm512_store_pd(m, emax);
  return withinExpRange(m, 8);
}

template <int D>
bool runSymmetric(const Mat& A, const Vec& u, const Mat& B, const Vec& w, const Mat& W, bool derivs,
                  double& value, Vec& r, Mat& OmegaB) {
  thread_local Workspace ws;
  const bool wide = widePairKernels();
  const Index n = A.rows();
  const Index n4 = (n + 3) / 4 * 4;                // the columns go four at a time
  const Index nr = wide ? (n + 7) / 8 * 8 : n4;    // the rows in the kernel's blocks
  ws.a.assign(static_cast<std::size_t>(nr * D), 0.0);
  ws.b.assign(static_cast<std::size_t>(nr * D), 0.0);
  ws.u.assign(static_cast<std::size_t>(nr), -1e300);  // padded rows and columns: exp(...) = 0
  ws.w.assign(static_cast<std::size_t>(nr), -1e300);
  for (int k = 0; k < D; ++k) {
    for (Index i = 0; i < n; ++i) {
      ws.a[static_cast<std::size_t>(k * nr + i)] = A(i, k);
      ws.b[static_cast<std::size_t>(i * D + k)] = B(i, k);
    }
  }
  for (Index i = 0; i < n; ++i) {
    ws.u[static_cast<std::size_t>(i)] = u(i);
    ws.w[static_cast<std::size_t>(i)] = w(i);
  }
  const int width = derivs ? D + 1 : 1;
  ws.cacc.assign(static_cast<std::size_t>(width * n4), 0.0);
  ws.prod.resize(static_cast<std::size_t>(nr * width));
  if (!(wide ? symmetricKernelWide<D>(n, nr, n4, W.data(), ws, derivs) : symmetricKernel<D>(n, n4, W.data(), ws, derivs)))
    return false;
  const auto mirrored = [&](Index j, int k) { return ws.cacc[static_cast<std::size_t>(k * n4 + j)]; };
  r.resize(n);
  for (Index i = 0; i < n; ++i) r(i) = ws.prod[static_cast<std::size_t>(i)] + mirrored(i, 0);
  value = r.sum();
  if (!derivs) return true;
  OmegaB.resize(n, D);
  for (int k = 0; k < D; ++k)
    for (Index i = 0; i < n; ++i)
      OmegaB(i, k) = ws.prod[static_cast<std::size_t>((k + 1) * nr + i)] + mirrored(i, k + 1);
  return true;
}

// Calls kernel.template operator()<D>() for the input dimension D (1 to kMaxInputs): the kernels
// keep one row of D values in registers, so D is a compile-time constant. False beyond.
constexpr Index kMaxInputs = 16;

template <int D = 1, class Kernel>
bool withInputCount(Index inputs, const Kernel& kernel) {
  if constexpr (D > kMaxInputs) {
    return false;
  } else {
    if (inputs == D) return kernel.template operator()<D>();
    return withInputCount<D + 1>(inputs, kernel);
  }
}

}  // namespace
#endif

bool fusedSeparableSums(const Mat& A, const Vec& u, const Mat& B, const Vec& w, const Vec& betaA,
                        const Vec& betaB, bool derivs, double& value, Vec& r, Vec& c, Mat& OmegaB) {
#if defined(__AVX2__) && defined(__FMA__)
  return withInputCount(B.cols(), [&]<int D>() { return run<D>(A, u, B, w, betaA, betaB, derivs, value, r, c, OmegaB); });
#else
  (void)A, (void)u, (void)B, (void)w, (void)betaA, (void)betaB, (void)derivs, (void)value, (void)r,
      (void)c, (void)OmegaB;
  return false;
#endif
}

bool fusedSymmetricSums(const Mat& A, const Vec& u, const Mat& B, const Vec& w, const Mat& W,
                        bool derivs, double& value, Vec& r, Mat& OmegaB) {
#if defined(__AVX2__) && defined(__FMA__)
  return withInputCount(B.cols(), [&]<int D>() { return runSymmetric<D>(A, u, B, w, W, derivs, value, r, OmegaB); });
#else
  (void)A, (void)u, (void)B, (void)w, (void)W, (void)derivs, (void)value, (void)r, (void)OmegaB;
  return false;
#endif
}

}  // namespace pilco::internal
