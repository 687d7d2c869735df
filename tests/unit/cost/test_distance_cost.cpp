// DistanceCost (loss_cp, loss_pendulum): reference vectors of the scenario losses, the
// geometry of the Q matrices, the width average with exploration, finite differences.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "cost_testing.hpp"
#include "pilco/cost/distance_cost.hpp"

using namespace pilco;
using namespace pilco::test;

namespace {

std::vector<double> widthsOf(const YAML::Node& n) {
  const Vec w = vector(n);
  return {w.data(), w.data() + w.size()};
}

// The scenario cost exactly as the settings file builds it (top-level "cost" of the file).
DistanceCost scenarioCost(const YAML::Node& cost, Mat (*q)(double)) {
  return DistanceCost(vector(cost["target"]), indices(cost["angle"]), q(number(cost["p"])),
                      widthsOf(cost["width"]), number(cost["expl"]));
}

void requireScenarioLoss(const std::string& file, Mat (*q)(double)) {
  const YAML::Node root = loadReference(file);
  const DistanceCost cost = scenarioCost(root["cost"], q);
  for (const auto& c : root["cases"]) {
    const std::string name = c["name"].as<std::string>();
    const Vec m = vector(c["inputs"]["m"]);
    const Mat s = matrix(c["inputs"]["s"]);
    const auto& out = c["outputs"];
    const CostMoments r = cost.evaluate(m, s, Derivatives::Input);
    INFO(name);
    requireClose(Mat::Constant(1, 1, r.L), matrix(out["L"]), kRel, kAbs, name + " L");
    requireClose(r.dLdm, matrix(out["dLdm"]), kRel, kAbs, name + " dLdm");
    // Compared in symmetric form (the original's chain rule is not symmetrised).
    requireClose(r.dLds, symmetricColumns(matrix(out["dLds"]), m.size()), kRel, kAbs,
                 name + " dLds");
    requireClose(Mat::Constant(1, 1, r.S), matrix(out["S"]), kRel, kAbs, name + " S");
  }
}

}  // namespace

TEST_CASE("DistanceCost matches the original loss_cp", "[cost][distance][reference]") {
  requireScenarioLoss("scenario_cartPole_loss.json", &DistanceCost::cartPoleQ);
}

TEST_CASE("DistanceCost matches the original loss_pendulum", "[cost][distance][reference]") {
  requireScenarioLoss("scenario_pendulum_loss.json", &DistanceCost::pendulumQ);
}

TEST_CASE("DistanceCost Q matrices give the tip distance to the upright target",
          "[cost][distance]") {
  const double pi = std::numbers::pi;
  const double width = 0.3;
  const auto saturating = [&](double d2) { return 1.0 - std::exp(-d2 / (2.0 * width * width)); };

  SECTION("cart-pole: state (x, v, dtheta, theta), pole tip at (x + l sin theta, -l cos theta)") {
    const double l = 0.6;
    const DistanceCost cost((Vec(4) << 0.0, 0.0, 0.0, pi).finished(), {3}, DistanceCost::cartPoleQ(l),
                            {width});
    for (const Vec& x : {Vec((Vec(4) << 0.3, 1.0, -2.0, 2.5).finished()),
                         Vec((Vec(4) << -1.1, 0.0, 0.5, -0.4).finished()),
                         Vec((Vec(4) << 0.0, 0.0, 0.0, pi).finished())}) {
      const double tx = x(0) + l * std::sin(x(3));
      const double ty = -l * std::cos(x(3));
      const double d2 = tx * tx + (ty - l) * (ty - l);
      CHECK(cost.pointCost(x) == Approx(saturating(d2)).margin(1e-15));
    }
  }
  SECTION("pendulum: state (dtheta, theta), tip at (l sin theta, -l cos theta)") {
    const double l = 1.3;
    const DistanceCost cost((Vec(2) << 0.0, pi).finished(), {1}, DistanceCost::pendulumQ(l), {width});
    for (const double theta : {0.0, 0.7, -2.9, pi}) {
      const double tx = l * std::sin(theta);
      const double ty = -l * std::cos(theta);
      const double d2 = tx * tx + (ty - l) * (ty - l);
      CHECK(cost.pointCost((Vec(2) << 4.0, theta).finished()) == Approx(saturating(d2)).margin(1e-15));
    }
  }
}

TEST_CASE("DistanceCost averages the widths with a UCB term per width", "[cost][distance]") {
  Rng rng(12);
  const Vec target = (Vec(4) << 0.0, 0.0, 0.0, std::numbers::pi).finished();
  const Mat q = DistanceCost::cartPoleQ(0.5);
  const std::vector<double> widths = {0.25, 0.6, 1.5};
  const double kappa = -0.4;
  const Vec m = (Vec(4) << 0.2, 0.1, -0.3, 2.6).finished();
  const Mat s = rng.spdMatrix(4, 0.05);

  const CostMoments all = DistanceCost(target, {3}, q, widths, kappa).evaluate(m, s);
  double l = 0.0, v = 0.0;
  for (const double w : widths) {
    const CostMoments one = DistanceCost(target, {3}, q, {w}).evaluate(m, s);
    REQUIRE(one.S > 1e-12);
    l += one.L + kappa * std::sqrt(one.S);
    v += one.S;
  }
  CHECK(all.L == Approx(l / 3.0).epsilon(1e-14));
  CHECK(all.S == Approx(v / 3.0).epsilon(1e-14));
  CHECK(all.C.size() == 0);  // not provided
}

TEST_CASE("DistanceCost derivatives match finite differences", "[cost][distance][fd]") {
  Rng rng(31);
  const double pi = std::numbers::pi;
  SECTION("cart-pole cost, one width") {
    const auto cost = std::make_shared<DistanceCost>((Vec(4) << 0.0, 0.0, 0.0, pi).finished(),
                                                     std::vector<Index>{3},
                                                     DistanceCost::cartPoleQ(0.5),
                                                     std::vector<double>{0.25});
    const Vec m = (Vec(4) << 0.1, -0.3, 0.4, 2.7).finished();
    requireCostGradients(cost, m, rng.spdMatrix(4, 0.02), false);
  }
  SECTION("cart-pole cost, several widths and exploration") {
    for (const double kappa : {-0.5, 0.3}) {
      const auto cost = std::make_shared<DistanceCost>(
          (Vec(4) << 0.0, 0.0, 0.0, pi).finished(), std::vector<Index>{3},
          DistanceCost::cartPoleQ(0.5), std::vector<double>{0.25, 0.7, 2.0}, kappa);
      requireCostGradients(cost, 0.5 * rng.normalVector(4), rng.spdMatrix(4, 0.1), false);
    }
  }
  SECTION("pendulum cost") {
    const auto cost = std::make_shared<DistanceCost>((Vec(2) << 0.0, pi).finished(),
                                                     std::vector<Index>{1},
                                                     DistanceCost::pendulumQ(1.0),
                                                     std::vector<double>{0.5});
    requireCostGradients(cost, (Vec(2) << 0.8, 2.2).finished(), rng.spdMatrix(2, 0.1), false);
  }
  SECTION("two angles and a general weight") {
    const std::vector<Index> angles = {0, 2};
    const auto cost = std::make_shared<DistanceCost>(rng.normalVector(3), angles,
                                                     rng.spdMatrix(7), std::vector<double>{1.0, 2.5},
                                                     0.2);
    requireCostGradients(cost, rng.normalVector(3), rng.spdMatrix(3, 0.2), false);
  }
  SECTION("no angles") {
    const auto cost = std::make_shared<DistanceCost>(rng.normalVector(3), std::vector<Index>{},
                                                     rng.spdMatrix(3), std::vector<double>{1.0});
    requireCostGradients(cost, rng.normalVector(3), rng.spdMatrix(3, 0.3), false);
  }
}
