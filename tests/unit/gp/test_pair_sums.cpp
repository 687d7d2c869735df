// The fused kernel-term sums of an off-diagonal output pair against the sums written out term by
// term with std::exp, at sizes that are and are not multiples of its four-wide blocks, with and
// without the derivative sums, and the cases it must hand back to the blocked path.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include "pilco/core/random.hpp"
#include "pilco/gp/internal/pair_sums.hpp"
#include "pilco/gp/moment_matching.hpp"

using namespace pilco;

namespace {

struct Operands {
  Mat A, B;
  Vec u, w, betaA, betaB;
};

Operands draw(Index na, Index nb, Index D, std::uint64_t seed, double offset = 0.0) {
  Rng rng(seed);
  Operands o;
  o.A.resize(na, D);
  o.B.resize(nb, D);
  o.u.resize(na);
  o.w.resize(nb);
  o.betaA.resize(na);
  o.betaB.resize(nb);
  for (Index i = 0; i < na; ++i) {
    for (Index k = 0; k < D; ++k) o.A(i, k) = 0.5 * rng.normal();
    o.u(i) = -1.0 + rng.normal() + offset;
    o.betaA(i) = rng.normal();
  }
  for (Index j = 0; j < nb; ++j) {
    for (Index k = 0; k < D; ++k) o.B(j, k) = 0.5 * rng.normal();
    o.w(j) = -1.0 + rng.normal();
    o.betaB(j) = rng.normal();
  }
  return o;
}

struct Sums {
  double value = 0.0;
  Vec r, c;
  Mat OmegaB;
};

Sums direct(const Operands& o) {
  const Index na = o.A.rows(), nb = o.B.rows(), D = o.A.cols();
  Sums s;
  s.r.setZero(na);
  s.c.setZero(nb);
  s.OmegaB.setZero(na, D);
  for (Index i = 0; i < na; ++i) {
    for (Index j = 0; j < nb; ++j) {
      const double omega =
          o.betaA(i) * o.betaB(j) * std::exp(o.u(i) + o.w(j) + o.A.row(i).dot(o.B.row(j)));
      s.value += omega;
      s.r(i) += omega;
      s.c(j) += omega;
      s.OmegaB.row(i) += omega * o.B.row(j);
    }
  }
  return s;
}

// Relative to the sum of the absolute terms, the scale the rounding of any order of summation
// is bounded by.
double scale(const Operands& o) {
  Operands a = o;
  a.betaA = o.betaA.cwiseAbs();
  a.betaB = o.betaB.cwiseAbs();
  return direct(a).value;
}

#if defined(__AVX2__) && defined(__FMA__)
constexpr bool kFused = true;
#else
constexpr bool kFused = false;
#endif

}  // namespace

TEST_CASE("fused pair sums equal the term-by-term sums", "[gp][pair_sums]") {
  const auto [na, nb, D] = GENERATE(table<Index, Index, Index>({{1, 1, 1},
                                                                 {3, 5, 2},
                                                                 {4, 4, 6},
                                                                 {17, 13, 6},
                                                                 {40, 37, 9},
                                                                 {9, 64, 11},
                                                                 {21, 6, 16}}));
  CAPTURE(na, nb, D);
  const Operands o = draw(na, nb, D, 17 + static_cast<std::uint64_t>(na * 100 + nb));
  const Sums want = direct(o);
  const double tol = 1e-13 * scale(o);

  double value = 0.0;
  Vec r, c;
  Mat OmegaB;
  SECTION("with the derivative sums") {
    REQUIRE(internal::fusedSeparableSums(o.A, o.u, o.B, o.w, o.betaA, o.betaB, true, value, r, c, OmegaB) == kFused);
    if (!kFused) return;
    CHECK(std::abs(value - want.value) <= tol);
    REQUIRE(r.size() == na);
    REQUIRE(c.size() == nb);
    REQUIRE(OmegaB.rows() == na);
    REQUIRE(OmegaB.cols() == D);
    CHECK((r - want.r).cwiseAbs().maxCoeff() <= tol);
    CHECK((c - want.c).cwiseAbs().maxCoeff() <= tol);
    CHECK((OmegaB - want.OmegaB).cwiseAbs().maxCoeff() <= tol);
  }
  SECTION("the value alone") {
    REQUIRE(internal::fusedSeparableSums(o.A, o.u, o.B, o.w, o.betaA, o.betaB, false, value, r, c, OmegaB) == kFused);
    if (!kFused) return;
    CHECK(std::abs(value - want.value) <= tol);
  }
}

TEST_CASE("fused pair sums: terms below exp(-708) add nothing, exponents above 709 go back to "
          "the blocked path",
          "[gp][pair_sums]") {
  double value = 0.0;
  Vec r, c;
  Mat OmegaB;
  SECTION("underflow") {
    // Rows 0..4 ordinary, rows 5..9 with exponents near -900: their terms vanish.
    Operands o = draw(10, 7, 3, 5);
    for (Index i = 5; i < 10; ++i) o.u(i) = -900.0;
    const Sums want = direct(o);
    REQUIRE(internal::fusedSeparableSums(o.A, o.u, o.B, o.w, o.betaA, o.betaB, true, value, r, c, OmegaB) == kFused);
    if (!kFused) return;
    CHECK(std::abs(value - want.value) <= 1e-13 * scale(o));
    CHECK(r.tail(5).cwiseAbs().maxCoeff() < 1e-300);
    CHECK(OmegaB.bottomRows(5).cwiseAbs().maxCoeff() < 1e-300);
  }
  SECTION("overflow") {
    const Operands o = draw(6, 5, 2, 9, 712.0);  // some exponents above 709
    CHECK_FALSE(internal::fusedSeparableSums(o.A, o.u, o.B, o.w, o.betaA, o.betaB, true, value, r, c, OmegaB));
    CHECK_FALSE(internal::fusedSeparableSums(o.A, o.u, o.B, o.w, o.betaA, o.betaB, false, value, r, c, OmegaB));
  }
  SECTION("more than 16 inputs") {
    const Operands o = draw(5, 5, 17, 3);
    CHECK_FALSE(internal::fusedSeparableSums(o.A, o.u, o.B, o.w, o.betaA, o.betaB, true, value, r, c, OmegaB));
  }
}

namespace {

// A diagonal pair's operands: Q(i, j) = exp(u_i + u_j + B_i X B_j') with X symmetric, so that Q
// is symmetric, and a symmetric W.
struct SymmetricOperands {
  Mat A, B, W;
  Vec u;
};

SymmetricOperands drawSymmetric(Index n, Index D, std::uint64_t seed) {
  Rng rng(seed);
  SymmetricOperands o;
  o.B.resize(n, D);
  o.u.resize(n);
  for (Index i = 0; i < n; ++i) {
    for (Index k = 0; k < D; ++k) o.B(i, k) = 0.5 * rng.normal();
    o.u(i) = -1.0 + rng.normal();
  }
  Mat X(D, D);
  for (Index k = 0; k < D; ++k)
    for (Index l = 0; l < D; ++l) X(k, l) = 0.3 * rng.normal();
  X = 0.5 * (X + X.transpose()).eval();
  o.A = o.B * X;
  o.W.resize(n, n);
  for (Index j = 0; j < n; ++j)
    for (Index i = 0; i <= j; ++i) o.W(i, j) = o.W(j, i) = rng.normal();
  return o;
}

}  // namespace

TEST_CASE("fused sums of a diagonal pair equal the term-by-term sums over the whole square",
          "[gp][pair_sums]") {
  const auto [n, D] = GENERATE(table<Index, Index>({{1, 1}, {3, 2}, {4, 6}, {5, 3}, {17, 6}, {40, 9}, {63, 16}}));
  CAPTURE(n, D);
  const SymmetricOperands o = drawSymmetric(n, D, 31 + static_cast<std::uint64_t>(n));
  double want = 0.0, scale = 0.0;
  Vec wantR = Vec::Zero(n);
  Mat wantOB = Mat::Zero(n, D);
  for (Index i = 0; i < n; ++i) {
    for (Index j = 0; j < n; ++j) {
      const double q = std::exp(o.u(i) + o.u(j) + o.A.row(i).dot(o.B.row(j)));
      const double omega = o.W(i, j) * q;
      want += omega;
      scale += std::abs(omega);
      wantR(i) += omega;
      wantOB.row(i) += omega * o.B.row(j);
    }
  }
  const double tol = 1e-13 * scale;
  double value = 0.0, valueAlone = 0.0;
  Vec r, rAlone;
  Mat OmegaB, unused;
  REQUIRE(internal::fusedSymmetricSums(o.A, o.u, o.B, o.u, o.W, true, value, r, OmegaB) == kFused);
  REQUIRE(internal::fusedSymmetricSums(o.A, o.u, o.B, o.u, o.W, false, valueAlone, rAlone, unused) == kFused);
  if (!kFused) return;
  CHECK(std::abs(value - want) <= tol);
  REQUIRE(r.size() == n);
  REQUIRE(OmegaB.rows() == n);
  REQUIRE(OmegaB.cols() == D);
  CHECK((r - wantR).cwiseAbs().maxCoeff() <= tol);
  CHECK((OmegaB - wantOB).cwiseAbs().maxCoeff() <= tol);
  // The value alone is the same sum in the same order.
  CHECK(valueAlone == value);
}

namespace {

// Runs f with the pair kernels of the given width, then restores the process's choice.
template <class F>
void withWidth(bool wide, F&& f) {
  const bool before = widePairKernels();
  setWidePairKernels(wide);
  f();
  setWidePairKernels(before);
}

bool sameBits(const Vec& a, const Vec& b) {
  return a.size() == b.size() && std::equal(a.data(), a.data() + a.size(), b.data());
}
bool sameBits(const Mat& a, const Mat& b) {
  return a.rows() == b.rows() && a.cols() == b.cols() && std::equal(a.data(), a.data() + a.size(), b.data());
}

}  // namespace

TEST_CASE("the eight-row (AVX-512) pair kernels give the four-row kernels' results bit for bit",
          "[gp][pair_sums]") {
  if (!widePairKernelsAvailable()) {
    // Without AVX-512 the choice cannot be switched on.
    withWidth(true, [] { CHECK_FALSE(widePairKernels()); });
    return;
  }
  // Sizes around the blocks of four and eight, rows and columns.
  const auto [na, nb, D] = GENERATE(table<Index, Index, Index>(
      {{1, 1, 1}, {3, 5, 2}, {4, 4, 6}, {5, 8, 3}, {8, 9, 9}, {12, 13, 6}, {17, 3, 9}, {40, 37, 9}, {63, 64, 16}}));
  CAPTURE(na, nb, D);
  for (const bool derivs : {true, false}) {
    const Operands o = draw(na, nb, D, 71 + static_cast<std::uint64_t>(na * 100 + nb));
    Sums narrow, wide;
    withWidth(false, [&] {
      REQUIRE(internal::fusedSeparableSums(o.A, o.u, o.B, o.w, o.betaA, o.betaB, derivs, narrow.value, narrow.r,
                                           narrow.c, narrow.OmegaB));
    });
    withWidth(true, [&] {
      REQUIRE(widePairKernels());
      REQUIRE(internal::fusedSeparableSums(o.A, o.u, o.B, o.w, o.betaA, o.betaB, derivs, wide.value, wide.r, wide.c,
                                           wide.OmegaB));
    });
    CHECK(wide.value == narrow.value);
    if (derivs) {
      CHECK(sameBits(wide.r, narrow.r));
      CHECK(sameBits(wide.c, narrow.c));
      CHECK(sameBits(wide.OmegaB, narrow.OmegaB));
    }

    const SymmetricOperands so = drawSymmetric(na, D, 91 + static_cast<std::uint64_t>(na));
    Sums narrowS, wideS;
    withWidth(false, [&] {
      REQUIRE(internal::fusedSymmetricSums(so.A, so.u, so.B, so.u, so.W, derivs, narrowS.value, narrowS.r,
                                           narrowS.OmegaB));
    });
    withWidth(true, [&] {
      REQUIRE(internal::fusedSymmetricSums(so.A, so.u, so.B, so.u, so.W, derivs, wideS.value, wideS.r, wideS.OmegaB));
    });
    CHECK(wideS.value == narrowS.value);
    CHECK(sameBits(wideS.r, narrowS.r));
    if (derivs) CHECK(sameBits(wideS.OmegaB, narrowS.OmegaB));
  }
}
