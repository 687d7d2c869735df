// gTrig (trigAugment) and gSin (sineMoments): reference vectors of the original package,
// finite differences, Monte-Carlo moments and argument validation.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include "moments_testing.hpp"
#include "pilco/core/error.hpp"
#include "pilco/moments/trig.hpp"

using namespace pilco;
using namespace pilco::test;

namespace {

Vec optionalScale(const YAML::Node& inputs) { return inputs["e"] ? vector(inputs["e"]) : Vec(); }

BlockFunction trigBlock(const std::vector<Index>& angles, const Vec& scale) {
  return [=](const Vec& m, const Mat& s, const Vec&, bool d) {
    return trigAugment(m, s, angles, scale, d ? Derivatives::Input : Derivatives::None);
  };
}

BlockFunction sinBlock(const std::vector<Index>& indices, const Vec& scale) {
  return [=](const Vec& m, const Mat& s, const Vec&, bool d) {
    return sineMoments(m, s, indices, scale, d ? Derivatives::Input : Derivatives::None);
  };
}

}  // namespace

TEST_CASE("trigAugment matches the original gTrig", "[moments][trig][reference]") {
  for (const auto& c : referenceCases("util_gTrig.json")) {
    const std::string name = c["name"].as<std::string>();
    const auto& in = c["inputs"];
    const Vec m = vector(in["m"]);
    const Mat s = matrix(in["v"]);
    const GaussianMap g = trigAugment(m, s, indices(in["i"]), optionalScale(in), Derivatives::Input);
    requireMatchesReference(g, c["outputs"],
                            {"M", "V", "C", "dMdm", "dVdm", "dCdm", "dMdv", "dVdv", "dCdv"},
                            m.size(), name);
  }
}

TEST_CASE("sineMoments matches the original gSin", "[moments][trig][reference]") {
  for (const auto& c : referenceCases("util_gSin.json")) {
    const std::string name = c["name"].as<std::string>();
    const auto& in = c["inputs"];
    const Vec m = vector(in["m"]);
    const Mat s = matrix(in["v"]);
    const GaussianMap g = sineMoments(m, s, indices(in["i"]), optionalScale(in), Derivatives::Input);
    requireMatchesReference(g, c["outputs"],
                            {"M", "S", "C", "dMdm", "dSdm", "dCdm", "dMdv", "dSdv", "dCdv"},
                            m.size(), name);
  }
}

TEST_CASE("trigAugment without derivatives gives the same moments", "[moments][trig]") {
  Rng rng(11);
  const Vec m = rng.normalVector(4);
  const Mat s = rng.spdMatrix(4);
  const GaussianMap a = trigAugment(m, s, {1, 3}, Vec(), Derivatives::Input);
  const GaussianMap b = trigAugment(m, s, {1, 3});
  CHECK(b.dMdm.size() == 0);
  CHECK(b.dSds.size() == 0);
  CHECK((a.M - b.M).cwiseAbs().maxCoeff() == 0.0);
  CHECK((a.S - b.S).cwiseAbs().maxCoeff() == 0.0);
  CHECK((a.C - b.C).cwiseAbs().maxCoeff() == 0.0);
}

TEST_CASE("trigAugment: outputs are interleaved sin/cos with exact point values",
          "[moments][trig]") {
  // With zero covariance the moments are the function values, and nothing varies.
  const Vec m = (Vec(3) << 0.3, -1.2, 2.5).finished();
  const GaussianMap g = trigAugment(m, Mat::Zero(3, 3), {2, 0}, (Vec(2) << 2.0, 0.5).finished());
  REQUIRE(g.M.size() == 4);
  CHECK(g.M(0) == Approx(2.0 * std::sin(2.5)).epsilon(1e-15));
  CHECK(g.M(1) == Approx(2.0 * std::cos(2.5)).epsilon(1e-15));
  CHECK(g.M(2) == Approx(0.5 * std::sin(0.3)).epsilon(1e-15));
  CHECK(g.M(3) == Approx(0.5 * std::cos(0.3)).epsilon(1e-15));
  CHECK(g.S.cwiseAbs().maxCoeff() == 0.0);
  // C is the expected gradient of each output: d(e sin x)/dx = e cos x, d(e cos x)/dx = -e sin x.
  CHECK(g.C(2, 0) == Approx(2.0 * std::cos(2.5)).epsilon(1e-15));
  CHECK(g.C(2, 1) == Approx(-2.0 * std::sin(2.5)).epsilon(1e-15));
  CHECK(g.C(0, 2) == Approx(0.5 * std::cos(0.3)).epsilon(1e-15));
  CHECK(g.C(1, 0) == 0.0);
}

TEST_CASE("trigAugment and sineMoments derivatives match finite differences",
          "[moments][trig][fd]") {
  Rng rng(2024);
  SECTION("one angle") {
    const Vec m = rng.normalVector(3);
    const Mat s = rng.spdMatrix(3, 0.5);
    requireGradients(trigBlock({1}, Vec()), m, s);
    requireGradients(sinBlock({1}, Vec()), m, s);
  }
  SECTION("several angles with scales") {
    const Vec m = rng.normalVector(6);
    const Mat s = rng.spdMatrix(6, 0.7);
    const Vec e = (Vec(3) << 1.0, 2.0, 0.5).finished();
    requireGradients(trigBlock({0, 2, 5}, e), m, s);
    requireGradients(sinBlock({4, 1, 3}, e), m, s);
  }
  SECTION("a repeated index") {
    // Both copies of an angle share a variance entry: the derivatives must add up.
    const Vec m = rng.normalVector(3);
    const Mat s = rng.spdMatrix(3, 0.5);
    requireGradients(trigBlock({2, 2}, (Vec(2) << 1.5, -0.5).finished()), m, s);
    requireGradients(sinBlock({0, 0, 1}, Vec()), m, s);
  }
}

TEST_CASE("trigAugment moments agree with Monte Carlo", "[moments][trig][montecarlo]") {
  const Vec m = (Vec(4) << 0.4, -1.1, 0.8, 2.9).finished();
  Mat s(4, 4);
  s << 0.60, 0.10, -0.20, 0.15,
       0.10, 0.40, 0.05, -0.10,
      -0.20, 0.05, 0.90, 0.30,
       0.15, -0.10, 0.30, 0.50;
  const std::vector<Index> angles = {0, 3, 2};
  const Vec e = (Vec(3) << 1.0, 2.0, 0.7).finished();
  const auto f = [&](const Vec& x) {
    Vec y(6);
    for (std::size_t k = 0; k < angles.size(); ++k) {
      const auto kk = static_cast<Index>(k);
      y(2 * kk) = e(kk) * std::sin(x(angles[k]));
      y(2 * kk + 1) = e(kk) * std::cos(x(angles[k]));
    }
    return y;
  };
  const GaussianMap g = trigAugment(m, s, angles, e);
  const MonteCarloMoments mc = monteCarlo(f, m, s, 200000, 99);
  requireWithinStandardErrors(g.M, mc.mean, mc.meanSe, 4.5, "mean");
  requireWithinStandardErrors(g.S, mc.cov, mc.covSe, 4.5, "covariance");
  requireWithinStandardErrors(g.C, mc.c, mc.cSe, 4.5, "C");
}

TEST_CASE("sineMoments keeps full accuracy for tiny variances", "[moments][trig]") {
  // V[sin x] ~ cos(m)^2 s for small s; the covariance is formed without cancellation.
  const Vec m = Vec::Constant(1, 0.7);
  const Mat s = Mat::Constant(1, 1, 1e-14);
  const GaussianMap g = sineMoments(m, s, {0});
  const double expected = 1e-14 * std::cos(0.7) * std::cos(0.7);
  CHECK(g.S(0, 0) == Approx(expected).epsilon(1e-6));
}

TEST_CASE("trigAugment and sineMoments reject invalid arguments", "[moments][trig][invalid]") {
  const Vec m = (Vec(2) << 0.1, 0.2).finished();
  const Mat s = (Mat(2, 2) << 0.5, 0.1, 0.1, 0.4).finished();
  const double nan = std::numeric_limits<double>::quiet_NaN();

  CHECK_THROWS_AS(trigAugment(m, Mat::Identity(3, 3), {0}), InvalidArgument);
  CHECK_THROWS_AS(trigAugment((Vec(2) << nan, 0.0).finished(), s, {0}), InvalidArgument);
  Mat nanCov = s;
  nanCov(1, 1) = nan;
  CHECK_THROWS_AS(trigAugment(m, nanCov, {0}), InvalidArgument);
  CHECK_THROWS_AS(trigAugment(m, (Mat(2, 2) << 0.5, 0.3, 0.1, 0.4).finished(), {0}),
                  InvalidArgument);
  CHECK_THROWS_AS(trigAugment(m, (Mat(2, 2) << 0.1, 0.5, 0.5, 0.1).finished(), {0}),
                  NumericalError);  // eigenvalue -0.4: lost definiteness
  CHECK_THROWS_AS(trigAugment(m, s, {2}), InvalidArgument);
  CHECK_THROWS_AS(trigAugment(m, s, {-1}), InvalidArgument);
  CHECK_THROWS_AS(trigAugment(m, s, {0, 1}, Vec::Ones(3)), InvalidArgument);
  CHECK_THROWS_AS(trigAugment(m, s, {0}, Vec::Constant(1, nan)), InvalidArgument);

  CHECK_THROWS_AS(sineMoments(m, Mat::Identity(1, 1), {0}), InvalidArgument);
  CHECK_THROWS_AS(sineMoments(m, (Mat(2, 2) << 0.5, 0.3, 0.1, 0.4).finished(), {0}),
                  InvalidArgument);
  CHECK_THROWS_AS(sineMoments(m, s, {5}), InvalidArgument);
  CHECK_THROWS_AS(sineMoments(m, s, {0, 1}, Vec::Ones(4)), InvalidArgument);
}

TEST_CASE("trigAugment: finite and exact at very wide angle distributions", "[moments][trig][stable]") {
  // Variances of thousands (a predicted pendulum that spins): the decays underflow to zero
  // while e^{cov} overflows; the moments are those of a uniform angle, in closed form.
  for (const double var : {50.0, 800.0, 5000.0}) {
    const Vec m = (Vec(2) << 0.7, -2.1).finished();
    Mat s(2, 2);
    s << var, 0.6 * var, 0.6 * var, 1.2 * var;
    const GaussianMap g = trigAugment(m, s, {0, 1}, Vec(), Derivatives::Input);
    REQUIRE(g.S.allFinite());
    REQUIRE(g.dSds.allFinite());
    REQUIRE(g.dSdm.allFinite());
    // var(sin x) = (1 - e^{-2 v} cos 2 mu) / 2 - e^{-v} sin^2 mu, var(cos x) likewise with +.
    const auto varSin = [](double mu, double v) {
      return 0.5 * (1 - std::exp(-2 * v) * std::cos(2 * mu)) - std::exp(-v) * std::sin(mu) * std::sin(mu);
    };
    const auto varCos = [](double mu, double v) {
      return 0.5 * (1 + std::exp(-2 * v) * std::cos(2 * mu)) - std::exp(-v) * std::cos(mu) * std::cos(mu);
    };
    CHECK(g.S(0, 0) == Approx(varSin(m(0), var)).margin(1e-12));
    CHECK(g.S(1, 1) == Approx(varCos(m(0), var)).margin(1e-12));
    CHECK(g.S(2, 2) == Approx(varSin(m(1), 1.2 * var)).margin(1e-12));
    // cov(sin a, sin b) = e^{-(v_a + v_b)/2} ((e^c - 1) cos(mu_a - mu_b) - (e^{-c} - 1) cos(mu_a + mu_b)) / 2
    const double c = s(0, 1), decay = std::exp(-0.5 * (s(0, 0) + s(1, 1)));
    const double crossSin = 0.5 * (std::exp(-0.5 * (s(0, 0) + s(1, 1)) + c) * std::cos(m(0) - m(1)) -
                                   std::exp(-0.5 * (s(0, 0) + s(1, 1)) - c) * std::cos(m(0) + m(1))) -
                            decay * (0.5 * std::cos(m(0) - m(1)) - 0.5 * std::cos(m(0) + m(1)));
    CHECK(g.S(0, 2) == Approx(crossSin).margin(1e-12));
  }
}
