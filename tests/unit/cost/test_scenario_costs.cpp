// The scenario costs of the pendubot, double pendulum, cart-double pendulum and unicycle
// (loss_pendubot, loss_dp, loss_cdp, loss_unicycle) as DistanceCost: reference vectors, the
// geometry of their squared distances, finite differences and Monte-Carlo moments.
#include <catch2/catch.hpp>

#include <cmath>
#include <memory>
#include <numbers>

#include "cost_testing.hpp"
#include "pilco/core/error.hpp"
#include "pilco/cost/distance_cost.hpp"

using namespace pilco;
using namespace pilco::test;

namespace {

// Tighter than the module default: these costs are a few closed-form steps from the reference.
constexpr double kRefRel = 1e-10;
constexpr double kRefAbs = 1e-12;

std::vector<double> widthsOf(const YAML::Node& n) {
  const Vec w = vector(n);
  return {w.data(), w.data() + w.size()};
}

// The cost exactly as the settings file builds it (top-level "cost" of the reference file).
DistanceCost scenarioCost(const YAML::Node& cost) {
  const std::string fcn = cost["fcn"].as<std::string>();
  const Vec p = vector(cost["p"]);
  const std::vector<double> widths = widthsOf(cost["width"]);
  const double explore = number(cost["expl"]);
  if (fcn == "loss_unicycle") return DistanceCost::unicycle(p(0), p(1), widths, explore);
  const Mat q = fcn == "loss_cdp" ? DistanceCost::cartDoublePendulumQ(p(0), p(1))
                                  : DistanceCost::doublePendulumQ(p(0), p(1));
  return DistanceCost(vector(cost["target"]), indices(cost["angle"]), q, widths, explore);
}

void requireScenarioLoss(const std::string& file) {
  const YAML::Node root = loadReference(file);
  const DistanceCost cost = scenarioCost(root["cost"]);
  REQUIRE(cost.dim() == root["state_dim"].as<Index>());
  for (const auto& c : root["cases"]) {
    const std::string name = c["name"].as<std::string>();
    const Vec m = vector(c["inputs"]["m"]);
    const Mat s = matrix(c["inputs"]["s"]);
    const auto& out = c["outputs"];
    const CostMoments r = cost.evaluate(m, s, Derivatives::Input);
    INFO(name);
    requireClose(Mat::Constant(1, 1, r.L), matrix(out["L"]), kRefRel, kRefAbs, name + " L");
    requireClose(r.dLdm, matrix(out["dLdm"]), kRefRel, kRefAbs, name + " dLdm");
    // Compared in symmetric form: the original's chain rule (fillIn) puts the state/trig
    // cross terms in one of the columns (i, j), (j, i) only (visible for loss_cdp and
    // loss_unicycle, whose trig block is coupled to non-angle entries of the distance).
    requireClose(r.dLds, symmetricColumns(matrix(out["dLds"]), m.size()), kRefRel, kRefAbs,
                 name + " dLds");
    requireClose(Mat::Constant(1, 1, r.S), matrix(out["S"]), kRefRel, kRefAbs, name + " S");
  }
}

double saturating(double d2, double width) { return 1.0 - std::exp(-d2 / (2.0 * width * width)); }

}  // namespace

TEST_CASE("DistanceCost matches the original loss_pendubot", "[cost][scenario][reference]") {
  requireScenarioLoss("scenario_pendubot_loss.json");
}

TEST_CASE("DistanceCost matches the original loss_dp", "[cost][scenario][reference]") {
  requireScenarioLoss("scenario_doublePendulum_loss.json");
}

TEST_CASE("DistanceCost matches the original loss_cdp", "[cost][scenario][reference]") {
  requireScenarioLoss("scenario_cartDoublePendulum_loss.json");
}

TEST_CASE("DistanceCost matches the original loss_unicycle", "[cost][scenario][reference]") {
  const YAML::Node root = loadReference("scenario_unicycle_loss.json");
  // The documented 10-D loss state: these entries of the full state of settings_unicycle.m.
  CHECK(indices(root["plant_dyno"]) == std::vector<Index>{4, 5, 6, 7, 8, 11, 12, 13, 14, 16});
  requireScenarioLoss("scenario_unicycle_loss.json");
}

TEST_CASE("scenario Q matrices give the documented squared distances", "[cost][scenario]") {
  const double width = 0.4;

  SECTION("double pendulum: outer tip against both links upright") {
    const double l1 = 0.6, l2 = 0.45;
    const DistanceCost cost(Vec::Zero(4), {2, 3}, DistanceCost::doublePendulumQ(l1, l2), {width});
    Rng rng(5);
    for (int k = 0; k < 5; ++k) {
      const Vec x = 3.0 * rng.normalVector(4);  // (dtheta1, dtheta2, theta1, theta2)
      const double tx = -(l1 * std::sin(x(2)) + l2 * std::sin(x(3)));
      const double ty = l1 * std::cos(x(2)) + l2 * std::cos(x(3));
      const double d2 = tx * tx + (ty - (l1 + l2)) * (ty - (l1 + l2));
      CHECK(cost.pointCost(x) == Approx(saturating(d2, width)).margin(1e-15));
    }
    // Only the angles matter, and a full turn of either link is no change.
    CHECK(cost.pointCost((Vec(4) << 5.0, -7.0, 2.0 * std::numbers::pi, 0.0).finished()) ==
          Approx(0.0).margin(1e-15));
  }
  SECTION("cart-double pendulum: outer tip against the upright above x = 0") {
    const double l1 = 0.6, l2 = 0.8;
    const DistanceCost cost(Vec::Zero(6), {4, 5}, DistanceCost::cartDoublePendulumQ(l1, l2),
                            {width});
    Rng rng(6);
    for (int k = 0; k < 5; ++k) {
      const Vec x = 2.0 * rng.normalVector(6);  // (x, v, dtheta1, dtheta2, theta1, theta2)
      const double tx = x(0) - l1 * std::sin(x(4)) - l2 * std::sin(x(5));
      const double ty = l1 * std::cos(x(4)) + l2 * std::cos(x(5));
      const double d2 = tx * tx + (ty - (l1 + l2)) * (ty - (l1 + l2));
      CHECK(cost.pointCost(x) == Approx(saturating(d2, width)).margin(1e-15));
    }
    // Cart displaced by l1 + l2 with both links horizontal (theta = pi/2, leaning to -x):
    // the tip is back at x = 0 but l1 + l2 too low.
    const double h = std::numbers::pi / 2.0;
    const double l = l1 + l2;
    CHECK(cost.pointCost((Vec(6) << l, 0.0, 0.0, 0.0, h, h).finished()) ==
          Approx(saturating(l * l, width)).margin(1e-15));
  }
  SECTION("unicycle: rod height, horizontal rod offsets and yaw") {
    const double rw = 0.22, r = 0.81;
    const DistanceCost cost = DistanceCost::unicycle(rw, r, {width});
    REQUIRE(cost.dim() == 10);
    Rng rng(7);
    for (int k = 0; k < 5; ++k) {
      // (dtheta, dphi, dpsiw, dpsif, dpsit, xc, yc, theta, phi, psif)
      const Vec x = rng.normalVector(10);
      const double roll = x(7), yaw = x(8), pitch = x(9);
      const double height = (rw + r * std::cos(pitch)) * std::cos(roll);
      const double dx = x(5) - r * std::sin(pitch);
      const double dy = x(6) - (r + rw) * std::sin(roll);
      const double d2 = 8.0 * (height - rw - r) * (height - rw - r) + 0.5 * dx * dx +
                        0.5 * dy * dy + std::pow(yaw / (4.0 * std::numbers::pi), 2);
      CHECK(cost.pointCost(x) == Approx(saturating(d2, width)).margin(1e-15));
    }
    // Upright at the origin with any velocities and wheel/turntable rates: no cost.
    Vec upright = Vec::Zero(10);
    upright.head(5) = rng.normalVector(5);
    CHECK(cost.pointCost(upright) == Approx(0.0).margin(1e-15));
  }
}

TEST_CASE("the unicycle map and Q are the documented ones", "[cost][scenario]") {
  const Mat p = DistanceCost::unicycleMap();
  REQUIRE(p.rows() == 12);
  REQUIRE(p.cols() == 10);
  const Vec x = Vec::LinSpaced(10, 1.0, 10.0);
  const Vec y = p * x;
  CHECK(y.head(10) == x);
  CHECK(y(10) == x(7) + x(9));  // theta + psif
  CHECK(y(11) == x(9) - x(7));  // psif - theta
  CHECK(DistanceCost::unicycleAngles() == std::vector<Index>{7, 10, 11, 9});
  const Mat q = DistanceCost::unicycleQ(0.22, 0.81);
  REQUIRE(q.rows() == 20);
  CHECK(q == q.transpose());
  // Velocities and the wheel and turntable never enter the distance.
  CHECK(q.topLeftCorner(5, 20).isZero(0.0));
  // cos psif (entry 19 of j) carries no weight; only its sine enters (the pitch offset).
  CHECK(q.row(19).isZero(0.0));
}

TEST_CASE("scenario costs reject invalid arguments", "[cost][scenario][invalid]") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_AS(DistanceCost::doublePendulumQ(nan, 1.0), InvalidArgument);
  CHECK_THROWS_AS(DistanceCost::cartDoublePendulumQ(1.0, nan), InvalidArgument);
  CHECK_THROWS_AS(DistanceCost::unicycleQ(nan, 0.8), InvalidArgument);
  CHECK_THROWS_AS(DistanceCost::unicycle(0.2, 0.8, {}), InvalidArgument);
  CHECK_THROWS_AS(DistanceCost::unicycle(0.2, 0.8, {-1.0}), InvalidArgument);
  // The map must have one row per entry of the target and be finite.
  const Mat q = DistanceCost::pendulumQ(1.0);
  const Vec t = (Vec(2) << 0.0, std::numbers::pi).finished();
  CHECK_THROWS_AS(DistanceCost::onLinearMap(Mat::Identity(3, 3), t, {1}, q, {1.0}), InvalidArgument);
  CHECK_THROWS_AS(DistanceCost::onLinearMap(Mat(2, 0), t, {1}, q, {1.0}), InvalidArgument);
  CHECK_THROWS_AS(DistanceCost::onLinearMap((Mat(2, 1) << 1.0, nan).finished(), t, {1}, q, {1.0}),
                  InvalidArgument);
  // States of the mapped cost have the map's input dimension.
  const DistanceCost mapped =
      DistanceCost::onLinearMap((Mat(2, 1) << 0.5, 2.0).finished(), t, {1}, q, {1.0});
  CHECK(mapped.dim() == 1);
  CHECK_NOTHROW(mapped.evaluate(Vec::Constant(1, 0.3), Mat::Constant(1, 1, 0.2)));
  CHECK_THROWS_AS(mapped.evaluate(t, Mat::Identity(2, 2)), InvalidArgument);
  const DistanceCost unicycle = DistanceCost::unicycle(0.22, 0.81);
  CHECK_THROWS_AS(unicycle.evaluate(Vec::Zero(12), Mat::Identity(12, 12)), InvalidArgument);
  CHECK_THROWS_AS(unicycle.evaluate(Vec::Zero(10), -Mat::Identity(10, 10)), NumericalError);
}

TEST_CASE("a cost on a linear map is the cost of the mapped Gaussian", "[cost][scenario]") {
  // c(x) = c_y(P x): L and S at N(m, s) equal those of the unmapped cost at N(P m, P s P').
  Rng rng(41);
  const Mat q = DistanceCost::doublePendulumQ(0.5, 0.7);
  const Vec target = (Vec(4) << 0.0, 0.0, 0.2, -0.1).finished();
  const std::vector<double> widths = {0.5, 1.2};
  const Mat p = rng.normalMatrix(4, 3);
  const DistanceCost onY(target, {2, 3}, q, widths, -0.2);
  const DistanceCost onX = DistanceCost::onLinearMap(p, target, {2, 3}, q, widths, -0.2);
  const Vec m = rng.normalVector(3);
  const Mat s = rng.spdMatrix(3, 0.2);
  const CostMoments a = onX.evaluate(m, s);
  const CostMoments b = onY.evaluate(p * m, p * s * p.transpose());
  CHECK(a.L == Approx(b.L).epsilon(1e-13));
  CHECK(a.S == Approx(b.S).epsilon(1e-13));
}

TEST_CASE("scenario cost derivatives match finite differences", "[cost][scenario][fd]") {
  Rng rng(53);
  SECTION("pendubot / double pendulum") {
    const auto cost = std::make_shared<DistanceCost>(Vec::Zero(4), std::vector<Index>{2, 3},
                                                     DistanceCost::doublePendulumQ(0.5, 0.5),
                                                     std::vector<double>{0.5});
    requireCostGradients(cost, (Vec(4) << 0.4, -0.8, 0.6, -0.3).finished(),
                         rng.spdMatrix(4, 0.1), false);
  }
  SECTION("double pendulum, several widths and exploration") {
    const auto cost = std::make_shared<DistanceCost>(
        (Vec(4) << 0.0, 0.0, 0.3, -0.2).finished(), std::vector<Index>{2, 3},
        DistanceCost::doublePendulumQ(0.6, 0.4), std::vector<double>{0.25, 0.6, 1.5}, -0.3);
    requireCostGradients(cost, 0.5 * rng.normalVector(4), rng.spdMatrix(4, 0.1), false);
  }
  SECTION("cart-double pendulum") {
    const auto cost = std::make_shared<DistanceCost>(Vec::Zero(6), std::vector<Index>{4, 5},
                                                     DistanceCost::cartDoublePendulumQ(1.0, 1.0),
                                                     std::vector<double>{0.5, 1.0}, 0.2);
    requireCostGradients(cost, (Vec(6) << 0.3, -0.2, 0.5, 0.1, 0.4, -0.6).finished(),
                         rng.spdMatrix(6, 0.05), false);
  }
  SECTION("unicycle") {
    const auto cost = std::make_shared<const DistanceCost>(DistanceCost::unicycle(0.22, 0.81));
    requireCostGradients(cost, 0.4 * rng.normalVector(10), rng.spdMatrix(10, 0.05), false);
  }
  SECTION("unicycle, several widths and exploration") {
    const auto cost = std::make_shared<const DistanceCost>(
        DistanceCost::unicycle(0.22, 0.81, {0.5, 1.0, 2.0}, -0.4));
    requireCostGradients(cost, 0.4 * rng.normalVector(10), rng.spdMatrix(10, 0.05), false);
  }
}

TEST_CASE("unicycle cost moments agree with Monte Carlo", "[cost][scenario][mc]") {
  // L and S are the moments of the saturating cost at the Gaussian approximation of
  // j = [y; sin/cos of the angles of y]. They are exact when j is Gaussian, i.e. when the angles
  // (roll theta and pitch psif) are known; the position, yaw and velocities here are uncertain
  // and correlated, and the angles are far from the target, so the trig entries at the mean
  // and all cross terms of Q matter. The covariance is singular; samples are m + A z.
  Rng rng(2024);
  const Index d = 10;
  Mat a = Mat::Zero(d, 8);
  const std::vector<Index> uncertain = {0, 1, 2, 3, 4, 5, 6, 8};
  const Mat factor = 0.5 * rng.normalMatrix(8, 8);
  for (Index k = 0; k < 8; ++k) a.row(uncertain[static_cast<std::size_t>(k)]) = factor.row(k);
  const Vec m = (Vec(d) << 0.1, -0.2, 0.3, 0.0, 0.1, 0.3, -0.2, 0.25, 0.8, -0.3).finished();
  const Mat s = a * a.transpose();
  const DistanceCost cost = DistanceCost::unicycle(0.22, 0.81);
  const CostMoments analytic = cost.evaluate(m, s);

  const int n = 200000;
  Eigen::ArrayXd c(n);
  for (int k = 0; k < n; ++k) c(k) = cost.pointCost(m + a * rng.normalVector(8));
  const double nn = n;
  const double mean = c.mean();
  const Eigen::ArrayXd sq = (c - mean).square();
  const double meanSe = std::sqrt(sq.sum() / (nn - 1.0) / nn);
  const double var = sq.sum() / (nn - 1.0);
  const double varSe = std::sqrt((sq - sq.mean()).square().sum() / (nn - 1.0) / nn);
  INFO("L " << analytic.L << " vs " << mean << " +- " << meanSe);
  INFO("S " << analytic.S << " vs " << var << " +- " << varSe);
  REQUIRE(analytic.S > 10.0 * varSe);  // a variance well resolved by the samples
  CHECK(std::abs(analytic.L - mean) <= 4.5 * meanSe);
  CHECK(std::abs(analytic.S - var) <= 4.5 * varSe);
}

TEST_CASE("unicycle cost moments agree with Monte Carlo for slightly uncertain angles",
          "[cost][scenario][mc]") {
  // With uncertain angles j is not Gaussian and L, S are approximations; for a spread of a few
  // degrees in roll and pitch (all entries correlated) their error is far below the sampling
  // error of 2e5 samples (it reaches a few standard errors near 0.2 rad).
  Rng rng(2025);
  const Index d = 10;
  Mat a = 0.5 * rng.normalMatrix(d, d);
  a.row(7) *= 0.03;  // roll theta, standard deviation about 0.05
  a.row(9) *= 0.03;  // pitch psif
  const Mat s = a * a.transpose();
  REQUIRE(std::sqrt(s(7, 7)) < 0.1);
  REQUIRE(std::sqrt(s(9, 9)) < 0.1);
  const Vec m = (Vec(d) << 0.1, -0.2, 0.3, 0.0, 0.1, 0.3, -0.2, 0.25, 0.8, -0.3).finished();
  const auto cost = std::make_shared<const DistanceCost>(DistanceCost::unicycle(0.22, 0.81));
  const CostMoments analytic = cost->evaluate(m, s);
  const CostSamples mc =
      sampleCost([&](const Vec& x) { return cost->pointCost(x); }, m, s, 200000, 99);
  INFO("L " << analytic.L << " vs " << mc.mean << " +- " << mc.meanSe);
  INFO("S " << analytic.S << " vs " << mc.var << " +- " << mc.varSe);
  REQUIRE(analytic.S > 10.0 * mc.varSe);
  CHECK(std::abs(analytic.L - mc.mean) <= 4.5 * mc.meanSe);
  CHECK(std::abs(analytic.S - mc.var) <= 4.5 * mc.varSe);
}
