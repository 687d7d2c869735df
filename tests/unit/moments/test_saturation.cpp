// gSat (saturate, saturatePoint): reference vectors of the original package, finite
// differences, Monte-Carlo moments and argument validation.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <numbers>

#include "moments_testing.hpp"
#include "pilco/core/error.hpp"
#include "pilco/moments/saturation.hpp"

using namespace pilco;
using namespace pilco::test;

namespace {

BlockFunction satBlock(const std::vector<Index>& indices, const Vec& maxU) {
  return [=](const Vec& m, const Mat& s, const Vec&, bool d) {
    return saturate(m, s, indices, maxU, d ? Derivatives::Input : Derivatives::None);
  };
}

}  // namespace

TEST_CASE("saturate matches the original gSat", "[moments][saturation][reference]") {
  for (const auto& c : referenceCases("util_gSat.json")) {
    const std::string name = c["name"].as<std::string>();
    const auto& in = c["inputs"];
    const Vec m = vector(in["m"]);
    const Mat s = matrix(in["v"]);
    const GaussianMap g = saturate(m, s, indices(in["i"]), vector(in["e"]), Derivatives::Input);
    requireMatchesReference(g, c["outputs"],
                            {"M", "S", "C", "dMdm", "dSdm", "dCdm", "dMdv", "dSdv", "dCdv"},
                            m.size(), name);
  }
}

TEST_CASE("saturatePoint is the squashing function", "[moments][saturation]") {
  const Vec x = (Vec(3) << 0.0, std::numbers::pi / 2, -4.0).finished();
  const Vec u = (Vec(3) << 10.0, 2.5, 3.0).finished();
  const Vec y = saturatePoint(x, u);
  CHECK(y(0) == 0.0);
  CHECK(y(1) == Approx(2.5).epsilon(1e-15));  // (9 - 1) / 8 = 1 at the maximum
  CHECK(y(2) == Approx(3.0 * (9.0 * std::sin(-4.0) + std::sin(-12.0)) / 8.0).epsilon(1e-15));
  // A single maxU applies to every entry.
  CHECK(saturatePoint(x, Vec::Constant(1, 2.0))(1) == Approx(2.0).epsilon(1e-15));
  // The mean of a point mass is the point value.
  const GaussianMap g = saturate(x, Mat::Zero(3, 3), {0, 1, 2}, u);
  CHECK((g.M - y).cwiseAbs().maxCoeff() <= 1e-14);
  CHECK(g.S.cwiseAbs().maxCoeff() <= 1e-14);
}

TEST_CASE("saturate without derivatives gives the same moments", "[moments][saturation]") {
  Rng rng(5);
  const Vec m = rng.normalVector(3);
  const Mat s = rng.spdMatrix(3);
  const Vec u = (Vec(2) << 10.0, 2.5).finished();
  const GaussianMap a = saturate(m, s, {0, 2}, u, Derivatives::Input);
  const GaussianMap b = saturate(m, s, {0, 2}, u);
  CHECK(b.dMdm.size() == 0);
  CHECK((a.M - b.M).cwiseAbs().maxCoeff() == 0.0);
  CHECK((a.S - b.S).cwiseAbs().maxCoeff() == 0.0);
  CHECK((a.C - b.C).cwiseAbs().maxCoeff() == 0.0);
}

TEST_CASE("saturate derivatives match finite differences", "[moments][saturation][fd]") {
  Rng rng(77);
  SECTION("one control") {
    const Vec m = rng.normalVector(2);
    const Mat s = rng.spdMatrix(2, 0.6);
    requireGradients(satBlock({0}, Vec::Constant(1, 10.0)), m, s);
  }
  SECTION("several controls with different limits") {
    const Vec m = rng.normalVector(5);
    const Mat s = rng.spdMatrix(5, 0.8);
    requireGradients(satBlock({1, 2, 4}, (Vec(3) << 10.0, 2.5, 5.0).finished()), m, s);
  }
  SECTION("a repeated index") {
    const Vec m = rng.normalVector(3);
    const Mat s = rng.spdMatrix(3, 0.5);
    requireGradients(satBlock({1, 1}, (Vec(2) << 3.0, 1.0).finished()), m, s);
  }
}

TEST_CASE("saturate moments agree with Monte Carlo", "[moments][saturation][montecarlo]") {
  const Vec m = (Vec(3) << 0.9, -0.3, 1.6).finished();
  Mat s(3, 3);
  s << 0.8, 0.3, -0.2,
       0.3, 1.2, 0.4,
      -0.2, 0.4, 0.5;
  const std::vector<Index> idx = {0, 2, 1};
  const Vec u = (Vec(3) << 10.0, 2.5, 4.0).finished();
  const auto f = [&](const Vec& x) {
    Vec y(3);
    for (Index k = 0; k < 3; ++k) {
      const double a = x(idx[static_cast<std::size_t>(k)]);
      y(k) = u(k) * (9.0 * std::sin(a) + std::sin(3.0 * a)) / 8.0;
    }
    return y;
  };
  const GaussianMap g = saturate(m, s, idx, u);
  const MonteCarloMoments mc = monteCarlo(f, m, s, 200000, 1234);
  requireWithinStandardErrors(g.M, mc.mean, mc.meanSe, 4.5, "mean");
  requireWithinStandardErrors(g.S, mc.cov, mc.covSe, 4.5, "covariance");
  requireWithinStandardErrors(g.C, mc.c, mc.cSe, 4.5, "C");
}

TEST_CASE("saturate rejects invalid arguments", "[moments][saturation][invalid]") {
  const Vec m = (Vec(2) << 0.1, 0.2).finished();
  const Mat s = (Mat(2, 2) << 0.5, 0.1, 0.1, 0.4).finished();
  const Vec u = Vec::Constant(1, 10.0);
  const double nan = std::numeric_limits<double>::quiet_NaN();

  CHECK_THROWS_AS(saturate(m, Mat::Identity(3, 3), {0}, u), InvalidArgument);
  CHECK_THROWS_AS(saturate((Vec(2) << 0.0, nan).finished(), s, {0}, u), InvalidArgument);
  CHECK_THROWS_AS(saturate(m, (Mat(2, 2) << 0.5, 0.2, 0.1, 0.4).finished(), {0}, u),
                  InvalidArgument);
  CHECK_THROWS_AS(saturate(m, (Mat(2, 2) << -0.5, 0.1, 0.1, 0.4).finished(), {0}, u),
                  NumericalError);  // lost definiteness
  CHECK_THROWS_AS(saturate(m, s, {3}, u), InvalidArgument);
  CHECK_THROWS_AS(saturate(m, s, {0}, Vec()), InvalidArgument);
  CHECK_THROWS_AS(saturate(m, s, {0, 1}, Vec::Ones(3)), InvalidArgument);
  CHECK_THROWS_AS(saturate(m, s, {0}, Vec::Constant(1, nan)), InvalidArgument);

  CHECK_THROWS_AS(saturatePoint(m, Vec::Ones(3)), InvalidArgument);
  CHECK_THROWS_AS(saturatePoint((Vec(2) << nan, 0.0).finished(), Vec::Ones(2)), InvalidArgument);
}
