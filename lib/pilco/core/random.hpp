#pragma once
// The one source of randomness: a seeded 64-bit Mersenne twister (its output is fixed by the
// C++ standard) and distributions computed here from its bits, not the standard library's,
// whose algorithms differ between implementations. Same seed, same numbers, with any standard
// library.
#include <cmath>
#include <cstdint>
#include <random>

#include "pilco/core/types.hpp"

namespace pilco {

class Rng {
 public:
  explicit Rng(std::uint64_t seed) : engine_(seed) {}

  /// Uniform in [lo, hi): lo + (hi - lo) u, with u the top 53 bits of one draw times 2^-53.
  double uniform(double lo = 0.0, double hi = 1.0) { return lo + (hi - lo) * unit(); }

  /// Standard normal, by Marsaglia's polar method: pairs (a, b) uniform in the unit disc give
  /// two independent normals a f, b f with f = sqrt(-2 log r / r), r = a^2 + b^2; the second is
  /// kept for the next call.
  double normal() {
    if (hasSpare_) {
      hasSpare_ = false;
      return spare_;
    }
    double a = 0, b = 0, r = 0;
    do {
      a = 2.0 * unit() - 1.0;
      b = 2.0 * unit() - 1.0;
      r = a * a + b * b;
    } while (r >= 1.0 || r == 0.0);
    const double f = std::sqrt(-2.0 * std::log(r) / r);
    spare_ = b * f;
    hasSpare_ = true;
    return a * f;
  }

  Vec normalVector(Index n) {
    Vec v(n);
    for (Index i = 0; i < n; ++i) v(i) = normal();
    return v;
  }
  Mat normalMatrix(Index rows, Index cols) {
    Mat a(rows, cols);
    for (Index j = 0; j < cols; ++j)
      for (Index i = 0; i < rows; ++i) a(i, j) = normal();
    return a;
  }
  /// A random symmetric positive-definite matrix with eigenvalues of order `scale`.
  Mat spdMatrix(Index n, double scale = 1.0) {
    const Mat a = normalMatrix(n, n);
    return scale * (a * a.transpose() / static_cast<double>(n) + 0.1 * Mat::Identity(n, n));
  }

  std::mt19937_64& engine() { return engine_; }

 private:
  double unit() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }

  std::mt19937_64 engine_;
  double spare_ = 0;
  bool hasSpare_ = false;
};

}  // namespace pilco
