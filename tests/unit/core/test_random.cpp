// The seeded random numbers: uniform and normal draws computed from the engine's bits by the
// documented algorithms (not the standard library's distributions), so that a seed gives the
// same numbers with any standard library.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <random>

#include "pilco/core/random.hpp"

using namespace pilco;

TEST_CASE("random: uniform draws are the engine's top 53 bits, scaled", "[core][random]") {
  Rng rng(42);
  std::mt19937_64 engine(42);  // the standard fixes this engine's output sequence
  for (int k = 0; k < 1000; ++k) {
    const double u = static_cast<double>(engine() >> 11) / 9007199254740992.0;  // 2^53
    CHECK(rng.uniform() == u);
    const double v = static_cast<double>(engine() >> 11) / 9007199254740992.0;
    CHECK(rng.uniform(-3.0, 5.0) == -3.0 + 8.0 * v);
  }
}

TEST_CASE("random: normal draws follow the polar method and have the normal's moments", "[core][random]") {
  Rng rng(7);
  std::mt19937_64 engine(7);
  const auto unit = [&] { return static_cast<double>(engine() >> 11) / 9007199254740992.0; };
  for (int k = 0; k < 500; ++k) {
    double a = 0, b = 0, r = 0;
    do {
      a = 2 * unit() - 1;
      b = 2 * unit() - 1;
      r = a * a + b * b;
    } while (r >= 1 || r == 0);
    const double f = std::sqrt(-2 * std::log(r) / r);
    CHECK(rng.normal() == a * f);
    CHECK(rng.normal() == b * f);
  }
  // Moments of 2e5 draws, within 5 standard errors.
  Rng big(11);
  const int n = 200000;
  double s1 = 0, s2 = 0, s3 = 0, s4 = 0;
  for (int k = 0; k < n; ++k) {
    const double z = big.normal();
    s1 += z;
    s2 += z * z;
    s3 += z * z * z;
    s4 += z * z * z * z;
  }
  CHECK(std::abs(s1 / n) < 5 * std::sqrt(1.0 / n));
  CHECK(std::abs(s2 / n - 1) < 5 * std::sqrt(2.0 / n));
  CHECK(std::abs(s3 / n) < 5 * std::sqrt(15.0 / n));
  CHECK(std::abs(s4 / n - 3) < 5 * std::sqrt(96.0 / n));
}

TEST_CASE("random: the same seed gives the same numbers, another seed others", "[core][random]") {
  Rng a(3), b(3), c(4);
  const Mat x = a.normalMatrix(5, 7), y = b.normalMatrix(5, 7), z = c.normalMatrix(5, 7);
  CHECK(x == y);
  CHECK(x != z);
}
