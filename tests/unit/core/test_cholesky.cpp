// The SPD inverse from a Cholesky factor: against the solve A X = I and the identity A A^{-1} = I,
// at sizes below, at and across the block size of the recursion, and for an ill-conditioned
// kernel matrix like a GP's.
#include <catch2/catch.hpp>

#include <cmath>

#include "pilco/core/cholesky.hpp"
#include "pilco/core/random.hpp"

using namespace pilco;

namespace {

Mat randomSpd(Rng& rng, Index n) {
  const Mat a = rng.normalMatrix(n, n);
  Mat s = a * a.transpose();
  s.diagonal().array() += static_cast<double>(n);
  return s;
}

}  // namespace

TEST_CASE("inverseFromCholesky equals the solve with the identity", "[core][cholesky]") {
  Rng rng(5);
  for (const Index n : {Index{1}, Index{2}, Index{7}, Index{48}, Index{49}, Index{97}, Index{200}, Index{513}}) {
    CAPTURE(n);
    const Mat a = randomSpd(rng, n);
    const Eigen::LLT<Mat> llt(a);
    REQUIRE(llt.info() == Eigen::Success);
    const Mat inv = inverseFromCholesky(llt);
    const Mat solved = llt.solve(Mat::Identity(n, n));
    CHECK(inv == inv.transpose());
    CHECK((inv - solved).cwiseAbs().maxCoeff() <= 1e-12 * solved.cwiseAbs().maxCoeff());
    CHECK((a * inv - Mat::Identity(n, n)).cwiseAbs().maxCoeff() <= 1e-11);
  }
}

TEST_CASE("inverseFromCholesky of an ill-conditioned kernel matrix is as accurate as the solve",
          "[core][cholesky]") {
  // An SE kernel on 300 close points plus a small noise: condition number about 1e8.
  Rng rng(9);
  const Index n = 300;
  const Mat x = rng.normalMatrix(n, 2);
  Mat k(n, n);
  for (Index i = 0; i < n; ++i)
    for (Index j = 0; j < n; ++j) k(i, j) = std::exp(-0.5 * (x.row(i) - x.row(j)).squaredNorm());
  k.diagonal().array() += 1e-4;
  const Eigen::LLT<Mat> llt(k);
  REQUIRE(llt.info() == Eigen::Success);
  const Mat inv = inverseFromCholesky(llt);
  const Mat solved = llt.solve(Mat::Identity(n, n));
  const double residualInv = (k * inv - Mat::Identity(n, n)).cwiseAbs().maxCoeff();
  const double residualSolved = (k * solved - Mat::Identity(n, n)).cwiseAbs().maxCoeff();
  CAPTURE(residualInv, residualSolved);
  CHECK(residualInv <= 10.0 * residualSolved + 1e-12);
  CHECK((inv - solved).cwiseAbs().maxCoeff() <= 1e-6 * solved.cwiseAbs().maxCoeff());
}
