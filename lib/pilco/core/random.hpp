#pragma once
// The one source of randomness: a seeded 64-bit Mersenne twister. Same seed, same numbers.
#include <cstdint>
#include <random>

#include "pilco/core/types.hpp"

namespace pilco {

class Rng {
 public:
  explicit Rng(std::uint64_t seed) : engine_(seed) {}

  double uniform(double lo = 0.0, double hi = 1.0) {
    return std::uniform_real_distribution<double>(lo, hi)(engine_);
  }
  double normal() { return std::normal_distribution<double>(0.0, 1.0)(engine_); }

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
  std::mt19937_64 engine_;
};

}  // namespace pilco
