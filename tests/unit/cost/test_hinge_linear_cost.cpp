// HingeCost (lossHinge) and LinearCost (lossLin): reference vectors, finite differences,
// Monte Carlo, special cases.
#include <catch2/catch.hpp>

#include <limits>

#include "cost_testing.hpp"
#include "pilco/cost/basic_costs.hpp"

using namespace pilco;
using namespace pilco::test;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

void requireAllOutputs(const CostMoments& r, const YAML::Node& out, Index d,
                       const std::string& name) {
  // lossLin returns dLds, dSds as D x D; lossHinge as scalars. Both become 1 x D^2 rows.
  requireClose(Mat::Constant(1, 1, r.L), matrix(out["L"]), kRel, kAbs, name + " L");
  requireClose(r.dLdm, matrix(out["dLdm"]), kRel, kAbs, name + " dLdm");
  requireClose(r.dLds, vecRowOf(matrix(out["dLds"])), kRel, kAbs, name + " dLds");
  requireClose(Mat::Constant(1, 1, r.S), matrix(out["S"]), kRel, kAbs, name + " S");
  requireClose(r.dSdm, matrix(out["dSdm"]), kRel, kAbs, name + " dSdm");
  requireClose(r.dSds, symmetricColumns(vecRowOf(matrix(out["dSds"])), d), kRel, kAbs,
               name + " dSds");
  requireClose(r.C, matrix(out["C"]), kRel, kAbs, name + " C");
  requireClose(r.dCdm, matrix(out["dCdm"]), kRel, kAbs, name + " dCdm");
  requireClose(r.dCds, symmetricColumns(matrix(out["dCds"]), d), kRel, kAbs, name + " dCds");
}

double hingeAt(double a, double b1, double b2, double x) {
  return a * (std::max(0.0, x - b2) + std::max(0.0, b1 - x));
}

}  // namespace

TEST_CASE("HingeCost matches the original lossHinge", "[cost][hinge][reference]") {
  for (const auto& c : referenceCases("loss_lossHinge.json")) {
    const std::string name = c["name"].as<std::string>();
    const auto& in = c["inputs"];
    const Mat b = matrix(in["cost"]["b"]);
    const HingeCost cost(number(in["cost"]["a"]), b(0, 0), b(0, 1));
    const double m = number(in["m"]);
    const double s = number(in["s"]);
    const CostMoments r = cost.evaluate(Vec::Constant(1, m), Mat::Constant(1, 1, s), Derivatives::Input);
    INFO(name);
    requireAllOutputs(r, c["outputs"], 1, name);
    requireClose(cost.dLdb(m, s), matrix(c["outputs"]["dLdb"]), kRel, kAbs, name + " dLdb");
  }
}

TEST_CASE("LinearCost matches the original lossLin", "[cost][linear][reference]") {
  for (const auto& c : referenceCases("loss_lossLin.json")) {
    const std::string name = c["name"].as<std::string>();
    const auto& in = c["inputs"];
    const Vec m = vector(in["m"]);
    const LinearCost cost(vector(in["cost"]["a"]), vector(in["cost"]["b"]));
    const CostMoments r = cost.evaluate(m, matrix(in["s"]), Derivatives::Input);
    INFO(name);
    requireAllOutputs(r, c["outputs"], m.size(), name);
  }
}

TEST_CASE("HingeCost derivatives match finite differences", "[cost][hinge][fd]") {
  const Vec m = Vec::Constant(1, 0.35);
  const Mat s = Mat::Constant(1, 1, 0.6);
  for (const auto& corners : {std::pair{-0.4, 0.9}, std::pair{-kInf, 0.1}, std::pair{0.2, kInf},
                              std::pair{0.3, 0.3}}) {
    INFO("corners " << corners.first << ", " << corners.second);
    const auto cost = std::make_shared<HingeCost>(1.3, corners.first, corners.second);
    requireCostGradients(cost, m, s);

    // dLdb by central differences in the finite corners (when moving one keeps b1 <= b2).
    const double h = 1e-6;
    const Eigen::RowVector2d analytic = cost->dLdb(m(0), s(0, 0));
    if (corners.first == corners.second) continue;
    if (std::isfinite(corners.first)) {
      const double up = HingeCost(1.3, corners.first + h, corners.second).evaluate(m, s).L;
      const double dn = HingeCost(1.3, corners.first - h, corners.second).evaluate(m, s).L;
      CHECK(analytic(0) == Approx((up - dn) / (2 * h)).epsilon(1e-7));
    } else {
      CHECK(analytic(0) == 0.0);
    }
    if (std::isfinite(corners.second)) {
      const double up = HingeCost(1.3, corners.first, corners.second + h).evaluate(m, s).L;
      const double dn = HingeCost(1.3, corners.first, corners.second - h).evaluate(m, s).L;
      CHECK(analytic(1) == Approx((up - dn) / (2 * h)).epsilon(1e-7));
    } else {
      CHECK(analytic(1) == 0.0);
    }
  }
}

TEST_CASE("HingeCost moments agree with Monte Carlo", "[cost][hinge][montecarlo]") {
  const Vec m = Vec::Constant(1, 0.2);
  const Mat s = Mat::Constant(1, 1, 0.8);
  for (const auto& corners : {std::pair{-0.5, 0.6}, std::pair{-kInf, 0.4}}) {
    const HingeCost cost(0.9, corners.first, corners.second);
    const CostMoments r = cost.evaluate(m, s);
    const CostSamples mc = sampleCost(
        [&](const Vec& x) { return hingeAt(0.9, corners.first, corners.second, x(0)); }, m, s,
        200000, 5);
    CHECK(std::abs(r.L - mc.mean) <= 4.5 * mc.meanSe);
    CHECK(std::abs(r.S - mc.var) <= 4.5 * mc.varSe);
    CHECK(std::abs(r.C(0) - mc.c(0)) <= 4.5 * mc.cSe(0));
  }
}

TEST_CASE("HingeCost at a point and with zero variance", "[cost][hinge]") {
  const HingeCost cost(2.0, -1.0, 0.5);
  CHECK(cost.pointCost(Vec::Constant(1, 0.0)) == 0.0);
  CHECK(cost.pointCost(Vec::Constant(1, 1.5)) == Approx(2.0).epsilon(1e-15));
  CHECK(cost.pointCost(Vec::Constant(1, -2.0)) == Approx(2.0).epsilon(1e-15));
  const CostMoments r = cost.evaluate(Vec::Constant(1, 1.5), Mat::Zero(1, 1), Derivatives::Input);
  CHECK(r.S == 0.0);
  CHECK(r.dLdm(0) == 2.0);
  CHECK(std::isfinite(r.dLds(0)));
  CHECK(std::isfinite(r.dCds(0, 0)));
  // A one-sided hinge is zero on the other side.
  CHECK(HingeCost(1.0, -kInf, 0.0).pointCost(Vec::Constant(1, -1e6)) == 0.0);
}

TEST_CASE("LinearCost derivatives match finite differences", "[cost][linear][fd]") {
  Rng rng(9);
  const auto cost = std::make_shared<LinearCost>(rng.normalVector(4), rng.normalVector(4));
  requireCostGradients(cost, rng.normalVector(4), rng.spdMatrix(4));
}

TEST_CASE("LinearCost moments agree with Monte Carlo", "[cost][linear][montecarlo]") {
  const Vec a = (Vec(2) << 0.7, -1.2).finished();
  const Vec b = (Vec(2) << 0.1, 0.3).finished();
  const Vec m = (Vec(2) << -0.4, 0.5).finished();
  const Mat s = (Mat(2, 2) << 0.5, 0.2, 0.2, 0.3).finished();
  const CostMoments r = LinearCost(a, b).evaluate(m, s);
  const CostSamples mc = sampleCost([&](const Vec& x) { return a.dot(x - b); }, m, s, 100000, 2);
  CHECK(std::abs(r.L - mc.mean) <= 4.5 * mc.meanSe);
  CHECK(std::abs(r.S - mc.var) <= 4.5 * mc.varSe);
  for (Index i = 0; i < 2; ++i) CHECK(std::abs(r.C(i) - mc.c(i)) <= 4.5 * mc.cSe(i) + 1e-12);
}
