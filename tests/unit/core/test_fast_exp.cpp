// The vectorised exponential against the standard library.
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>

#include "pilco/core/fast_exp.hpp"
#include "pilco/core/random.hpp"

using namespace pilco;

TEST_CASE("expInPlace agrees with std::exp to a few ulp over the double range", "[core]") {
  Rng rng(1);
  std::vector<double> x;
  for (int i = 0; i < 200000; ++i) x.push_back(rng.uniform(-708.0, 709.0));
  for (int i = 0; i < 200000; ++i) x.push_back(rng.uniform(-5.0, 5.0));
  for (double v : {0.0, -0.0, 1.0, -1.0, 0.5 * std::log(2.0), -0.5 * std::log(2.0), 700.0, -700.0, 1e-300}) x.push_back(v);
  std::vector<double> y = x;
  expInPlace(y.data(), static_cast<Index>(y.size()));
  double worst = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double ref = std::exp(x[i]);
    worst = std::max(worst, std::abs(y[i] - ref) / ref);
  }
  INFO("largest relative error " << worst);
  CHECK(worst < 5e-16);
}

TEST_CASE("expInPlace handles the extremes and NaN", "[core]") {
  std::vector<double> x = {-1000.0, -709.0, 710.0, 1e300, std::numeric_limits<double>::quiet_NaN(),
                           -std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
  expInPlace(x.data(), static_cast<Index>(x.size()));
  CHECK(x[0] == 0.0);
  // exp(-709) = 1.2e-308 is subnormal: flushed to zero by the vector kernel, kept by std::exp
  // (builds without AVX2); either is within DBL_MIN of it.
  CHECK(x[1] >= 0.0);
  CHECK(x[1] <= std::numeric_limits<double>::min());
  CHECK(std::isinf(x[2]));
  CHECK(std::isinf(x[3]));
  CHECK(std::isnan(x[4]));
  CHECK(x[5] == 0.0);
  CHECK(std::isinf(x[6]));
}

TEST_CASE("expWithOffsetsInPlace adds row and column offsets before the exponential", "[core]") {
  Rng rng(2);
  for (Index rows : {Index{3}, Index{7}, Index{16}, Index{37}}) {  // every unrolled path and tail
    const Mat A = rng.normalMatrix(rows, 5);
    const Vec u = rng.normalVector(rows);
    const Vec v = rng.normalVector(5);
    Mat Q = A;
    expWithOffsetsInPlace(Q, u, v);
    for (Index j = 0; j < 5; ++j)
      for (Index i = 0; i < rows; ++i) CHECK(Q(i, j) == Approx(std::exp(A(i, j) + u(i) + v(j))).epsilon(1e-15));
  }
}
