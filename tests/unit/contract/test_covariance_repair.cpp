// A covariance the library predicted reaches the next block with the rounding of its
// computation. Every block repairs an input covariance that is indefinite only by rounding
// (symmetrised, negative eigenvalues lifted to zero) and rejects a real loss of definiteness
// with a NumericalError.
#include <catch2/catch.hpp>

#include <cmath>

#include "contract/blocks.hpp"
#include "pilco/core/check.hpp"
#include "pilco/core/error.hpp"

using namespace pilco;
using namespace pilco::test;

namespace {


/// s with its smallest eigenvalue moved to `lowest` (its eigenvector unchanged).
Mat withLowestEigenvalue(const Mat& s, double lowest) {
  const Eigen::SelfAdjointEigenSolver<Mat> eig(s);
  const Vec v = eig.eigenvectors().col(0);
  Mat out = s + (lowest - eig.eigenvalues()(0)) * v * v.transpose();
  return 0.5 * (out + out.transpose());
}

double largestVariance(const Mat& s) { return s.diagonal().maxCoeff(); }

double maxRelativeDifference(const Mat& a, const Mat& b) {
  if (a.rows() != b.rows() || a.cols() != b.cols()) return INFINITY;
  if (a.size() == 0) return 0.0;
  return (a - b).cwiseAbs().maxCoeff() / std::max(1.0, b.cwiseAbs().maxCoeff());
}

}  // namespace

TEST_CASE("covariance repair: every block repairs rounding and rejects a real loss of definiteness",
          "[contract][repair]") {
  const auto blocks = allBlocks();
  REQUIRE(blocks.size() >= 10);
  for (const auto& block : blocks) {
    if (block.s.size() == 0) continue;  // a function of the parameters only (the value)
    SECTION(block.name) {
      const double scale = largestVariance(block.s);
      // Indefinite by rounding: smallest eigenvalue -1e-9 relative to the largest variance (a
      // single variance has no other to be relative to: -1e-11, within the absolute floor).
      const double lowest = block.s.rows() > 1 ? -1e-9 * scale : -0.1 * kCovarianceFloor;
      const Mat rounded = withLowestEigenvalue(block.s, lowest);
      const Mat lifted = withLowestEigenvalue(block.s, 0.0);
      GaussianMap atRounded, atLifted;
      REQUIRE_NOTHROW(atRounded = block.eval(block.m, rounded, block.p, true));
      REQUIRE_NOTHROW(atLifted = block.eval(block.m, lifted, block.p, true));
      // The block computed with the repaired matrix: the same as at the lifted one.
      CHECK(maxRelativeDifference(atRounded.M, atLifted.M) <= 1e-9);
      CHECK(maxRelativeDifference(atRounded.S, atLifted.S) <= 1e-9);
      CHECK(maxRelativeDifference(atRounded.dMdm, atLifted.dMdm) <= 1e-7);
      // A slightly asymmetric one (rounding of a product) is symmetrised.
      Mat asymmetric = block.s;
      if (asymmetric.rows() > 1) asymmetric(0, 1) += 1e-12 * scale;
      REQUIRE_NOTHROW(block.eval(block.m, asymmetric, block.p, false));
      // Truly indefinite: smallest eigenvalue -1e-2 of the largest variance.
      const Mat indefinite = withLowestEigenvalue(block.s, -1e-2 * scale);
      CHECK_THROWS_AS(block.eval(block.m, indefinite, block.p, false), NumericalError);
    }
  }
}

TEST_CASE("covariance repair: the checks and repairs themselves", "[contract][repair]") {
  Mat s(2, 2);
  s << 1.0, 1.0, 1.0, 1.0 - 1e-9;  // eigenvalues about 2 and -5e-10
  const Vec m = Vec::Zero(2);
  Mat storage;
  const Mat& admitted = admitGaussian(m, s, "test", storage);
  CHECK(&admitted == &storage);
  CHECK(Eigen::SelfAdjointEigenSolver<Mat>(admitted).eigenvalues().minCoeff() >= -1e-15);
  CHECK((admitted - s).cwiseAbs().maxCoeff() <= 1e-9);
  // A positive-definite matrix is passed through untouched.
  const Mat pd = Mat::Identity(2, 2);
  CHECK(&admitGaussian(m, pd, "test", storage) == &pd);
  // A caller's covariance keeps the strict check: indefinite input is invalid.
  Mat bad(2, 2);
  bad << 1.0, 2.0, 2.0, 1.0;
  CHECK_THROWS_AS(requireGaussian(m, bad, "test"), InvalidArgument);
  CHECK_THROWS_AS(admitGaussian(m, bad, "test", storage), NumericalError);
  CHECK_THROWS_WITH(admitGaussian(m, bad, "test", storage), Catch::Contains("lost positive definiteness"));
  // Wrong shapes and NaN stay invalid arguments.
  CHECK_THROWS_AS(admitGaussian(Vec::Zero(3), pd, "test", storage), InvalidArgument);
  Mat nan = pd;
  nan(0, 0) = std::nan("");
  CHECK_THROWS_AS(admitGaussian(m, nan, "test", storage), InvalidArgument);
  // A computed covariance whose rounding scale is large (E[f f'] - M M') is repaired relative
  // to that scale, and only there.
  Mat small(2, 2);
  small << 1e-6, 0.0, 0.0, -5e-7;
  Mat copy = small;
  CHECK(repairComputedCovariance(copy, 1e2, "test"));
  CHECK(copy(1, 1) == 0.0);
  CHECK(copy(0, 0) == Approx(1e-6).epsilon(1e-12));
  copy = small;
  CHECK_THROWS_AS(repairComputedCovariance(copy, 1e-6, "test"), NumericalError);
}
