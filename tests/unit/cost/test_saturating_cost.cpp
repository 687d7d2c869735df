// SaturatingCost (lossSat): reference vectors, finite differences, Monte Carlo.
#include <catch2/catch.hpp>

#include "cost_testing.hpp"
#include "pilco/cost/basic_costs.hpp"

using namespace pilco;
using namespace pilco::test;

TEST_CASE("SaturatingCost matches the original lossSat", "[cost][saturating][reference]") {
  for (const auto& c : referenceCases("loss_lossSat.json")) {
    const std::string name = c["name"].as<std::string>();
    const auto& in = c["inputs"];
    const auto& out = c["outputs"];
    const Vec m = vector(in["m"]);
    const Mat s = matrix(in["s"]);
    const Index d = m.size();
    // Case 1 has an empty cost struct: the defaults W = I, z = 0.
    const Mat w = in["cost"]["W"] ? matrix(in["cost"]["W"]) : Mat(Mat::Identity(d, d));
    const Vec z = in["cost"]["z"] ? vector(in["cost"]["z"]) : Vec(Vec::Zero(d));
    const SaturatingCost cost(w, z);
    const CostMoments r = cost.evaluate(m, s, Derivatives::Input);
    INFO(name);
    // lossSat returns dLds and dSds as D x D matrices; ours are their 1 x D^2 vec rows.
    requireClose(Mat::Constant(1, 1, r.L), matrix(out["L"]), kRel, kAbs, name + " L");
    requireClose(r.dLdm, matrix(out["dLdm"]), kRel, kAbs, name + " dLdm");
    requireClose(r.dLds, symmetricColumns(vecRowOf(matrix(out["dLds"])), d), kRel, kAbs,
                 name + " dLds");
    requireClose(Mat::Constant(1, 1, r.S), matrix(out["S"]), kRel, kAbs, name + " S");
    requireClose(r.dSdm, matrix(out["dSdm"]), kRel, kAbs, name + " dSdm");
    requireClose(r.dSds, symmetricColumns(vecRowOf(matrix(out["dSds"])), d), kRel, kAbs,
                 name + " dSds");
    requireClose(r.C, matrix(out["C"]), kRel, kAbs, name + " C");
    requireClose(r.dCdm, matrix(out["dCdm"]), kRel, kAbs, name + " dCdm");
    requireClose(r.dCds, symmetricColumns(matrix(out["dCds"]), d), kRel, kAbs, name + " dCds");
  }
}

TEST_CASE("SaturatingCost without derivatives gives the same values", "[cost][saturating]") {
  Rng rng(3);
  const Vec m = rng.normalVector(3);
  const Mat s = rng.spdMatrix(3, 0.5);
  const SaturatingCost cost(rng.spdMatrix(3), rng.normalVector(3));
  const CostMoments a = cost.evaluate(m, s, Derivatives::Input);
  const CostMoments b = cost.evaluate(m, s);
  CHECK(b.dLdm.size() == 0);
  CHECK(b.dSds.size() == 0);
  CHECK(a.L == b.L);
  CHECK(a.S == b.S);
  CHECK((a.C - b.C).cwiseAbs().maxCoeff() == 0.0);
  // Stein's lemma: C = s^{-1} cov(x, c) is the mean gradient.
  CHECK((a.C - a.dLdm.transpose()).cwiseAbs().maxCoeff() <= 1e-15);
}

TEST_CASE("SaturatingCost at a point is the saturating function", "[cost][saturating]") {
  Mat w(2, 2);
  w << 2.0, 0.5, 0.5, 1.0;
  const Vec z = (Vec(2) << 0.3, -0.2).finished();
  const SaturatingCost cost(w, z);
  const Vec x = (Vec(2) << 1.0, 0.4).finished();
  const Vec dx = x - z;
  CHECK(cost.pointCost(x) == Approx(1.0 - std::exp(-0.5 * dx.dot(w * dx))).epsilon(1e-14));
  CHECK(cost.pointCost(z) == 0.0);
}

TEST_CASE("SaturatingCost derivatives match finite differences", "[cost][saturating][fd]") {
  Rng rng(41);
  SECTION("full-rank weight") {
    const auto cost = std::make_shared<SaturatingCost>(rng.spdMatrix(4), rng.normalVector(4));
    requireCostGradients(cost, 0.5 * rng.normalVector(4), rng.spdMatrix(4, 0.3));
  }
  SECTION("singular weight (zero rows remove variables)") {
    Mat w = Mat::Zero(5, 5);
    w.topLeftCorner(3, 3) = rng.spdMatrix(3);
    const auto cost = std::make_shared<SaturatingCost>(w, rng.normalVector(5));
    requireCostGradients(cost, 0.5 * rng.normalVector(5), rng.spdMatrix(5, 0.3));
  }
}

TEST_CASE("SaturatingCost moments agree with Monte Carlo", "[cost][saturating][montecarlo]") {
  Mat w(3, 3);
  w << 1.5, 0.4, 0.0,
       0.4, 0.8, -0.2,
       0.0, -0.2, 2.0;
  const Vec z = (Vec(3) << 0.2, -0.5, 0.1).finished();
  const Vec m = (Vec(3) << 0.6, 0.1, -0.4).finished();
  Mat s(3, 3);
  s << 0.50, 0.10, -0.05,
       0.10, 0.30, 0.08,
      -0.05, 0.08, 0.40;
  const SaturatingCost cost(w, z);
  const CostMoments r = cost.evaluate(m, s, Derivatives::Input);
  const CostSamples mc = sampleCost(
      [&](const Vec& x) {
        const Vec dx = x - z;
        return 1.0 - std::exp(-0.5 * dx.dot(w * dx));
      },
      m, s, 200000, 8);
  CHECK(std::abs(r.L - mc.mean) <= 4.5 * mc.meanSe);
  CHECK(std::abs(r.S - mc.var) <= 4.5 * mc.varSe);
  for (Index i = 0; i < 3; ++i) {
    INFO("C(" << i << "): analytic " << r.C(i) << ", sampled " << mc.c(i) << " +- " << mc.cSe(i));
    CHECK(std::abs(r.C(i) - mc.c(i)) <= 4.5 * mc.cSe(i));
  }
}
