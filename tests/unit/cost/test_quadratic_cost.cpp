// QuadraticCost (lossQuad): reference vectors where the original is right, finite differences
// for the rest (the original's variance derivatives are wrong, see the reference README), and
// Monte Carlo.
#include <catch2/catch.hpp>

#include "cost_testing.hpp"
#include "pilco/cost/basic_costs.hpp"

using namespace pilco;
using namespace pilco::test;

TEST_CASE("QuadraticCost matches the original lossQuad where it is right",
          "[cost][quadratic][reference]") {
  for (const auto& c : referenceCases("loss_lossQuad.json")) {
    const std::string name = c["name"].as<std::string>();
    const auto& in = c["inputs"];
    const auto& out = c["outputs"];
    const Vec m = vector(in["m"]);
    const Mat s = matrix(in["s"]);
    const Mat w = matrix(in["cost"]["W"]);
    const QuadraticCost cost(w, vector(in["cost"]["z"]));
    const CostMoments r = cost.evaluate(m, s, Derivatives::Input);
    INFO(name);
    // L and S are right for any W.
    requireClose(Mat::Constant(1, 1, r.L), matrix(out["L"]), kRel, kAbs, name + " L");
    requireClose(Mat::Constant(1, 1, r.S), matrix(out["S"]), kRel, kAbs, name + " S");
    const bool symmetric = (w - w.transpose()).cwiseAbs().maxCoeff() == 0.0;
    if (symmetric) {
      // The original assumes a symmetric W in dLdm, dLds (= W'), C and dCdm.
      requireClose(r.dLdm, matrix(out["dLdm"]), kRel, kAbs, name + " dLdm");
      requireClose(r.dLds, vecRowOf(matrix(out["dLds"])), kRel, kAbs, name + " dLds");
      requireClose(r.C, matrix(out["C"]), kRel, kAbs, name + " C");
      requireClose(r.dCdm, matrix(out["dCdm"]), kRel, kAbs, name + " dCdm");
    } else {
      // Case 3 (non-symmetric W): only the symmetric part of W enters the cost, so the right
      // gradient is 2 d' (W + W')/2, not the original's 2 d' W.
      const Vec diff = m - vector(in["cost"]["z"]);
      const RowVec right = (diff.transpose() * (w + w.transpose()));
      requireClose(r.dLdm, right, 1e-14, 1e-14, name + " dLdm");
      CHECK((r.dLdm - matrix(out["dLdm"])).cwiseAbs().maxCoeff() > 1e-3);  // the original is off
    }
    requireClose(r.dCds, matrix(out["dCds"]), kRel, kAbs, name + " dCds");  // zeros
  }
}

TEST_CASE("QuadraticCost derivatives match finite differences", "[cost][quadratic][fd]") {
  Rng rng(17);
  SECTION("symmetric weight") {
    const auto cost = std::make_shared<QuadraticCost>(rng.spdMatrix(3), rng.normalVector(3));
    requireCostGradients(cost, rng.normalVector(3), rng.spdMatrix(3, 0.5));
  }
  SECTION("non-symmetric, indefinite weight") {
    const auto cost = std::make_shared<QuadraticCost>(rng.normalMatrix(5, 5), rng.normalVector(5));
    requireCostGradients(cost, rng.normalVector(5), rng.spdMatrix(5, 0.5));
  }
  SECTION("one dimension") {
    const auto cost = std::make_shared<QuadraticCost>(Mat::Constant(1, 1, 2.0), Vec::Constant(1, 0.3));
    requireCostGradients(cost, Vec::Constant(1, -0.6), Mat::Constant(1, 1, 0.4));
  }
}

TEST_CASE("QuadraticCost moments agree with Monte Carlo", "[cost][quadratic][montecarlo]") {
  Mat w(3, 3);  // deliberately not symmetric
  w << 1.0, 0.7, 0.0,
      -0.3, 0.5, 0.2,
       0.4, 0.0, 1.5;
  const Vec z = (Vec(3) << 0.1, 0.4, -0.3).finished();
  const Vec m = (Vec(3) << -0.2, 0.5, 0.3).finished();
  Mat s(3, 3);
  s << 0.40, 0.05, -0.10,
       0.05, 0.20, 0.02,
      -0.10, 0.02, 0.30;
  const QuadraticCost cost(w, z);
  const CostMoments r = cost.evaluate(m, s);
  const CostSamples mc = sampleCost(
      [&](const Vec& x) {
        const Vec dx = x - z;
        return dx.dot(w * dx);
      },
      m, s, 200000, 21);
  CHECK(std::abs(r.L - mc.mean) <= 4.5 * mc.meanSe);
  CHECK(std::abs(r.S - mc.var) <= 4.5 * mc.varSe);
  for (Index i = 0; i < 3; ++i) {
    INFO("C(" << i << "): analytic " << r.C(i) << ", sampled " << mc.c(i) << " +- " << mc.cSe(i));
    CHECK(std::abs(r.C(i) - mc.c(i)) <= 4.5 * mc.cSe(i));
  }
}
