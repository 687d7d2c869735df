// Real cost and success of a trial, and the start distribution of policy evaluation.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <regex>

#include "pilco/core/random.hpp"
#include "pilco/learn/start_state.hpp"
#include "pilco/learn/trial_outcome.hpp"
#include "pilco/scenario/scenario.hpp"
#include "../scenario/scenario_testing.hpp"

using namespace pilco;

namespace {

const std::string kRoot = std::string(PILCO_REFERENCE_DIR) + "/../../..";

/// A trial of the cart-pole scenario (H = 40, dt = 0.1) with the given latent costs c(z_1..z_T).
ScenarioRollout trialWithCosts(const Vec& costs, bool stopped = false) {
  ScenarioRollout t;
  t.rollout.cost = costs;
  t.rollout.steps = costs.size();
  t.rollout.stoppedByConstraint = stopped;
  t.startCost = Vec::Constant(1, 1.0);
  return t;
}

}  // namespace

TEST_CASE("trial outcome: real cost and the success criterion of the last second", "[learn]") {
  Scenario sc = loadScenario(kRoot + "/configs/cartpole.yaml");
  REQUIRE(sc.learning.horizon == 40);
  REQUIRE(sc.learning.success.costBelow == 0.2);
  REQUIRE(sc.learning.success.overLast == 1.0);
  Vec costs = Vec::Constant(40, 0.1);
  costs.head(29).setConstant(0.9);  // steps 1..29 high, 30..40 (the last second) low
  TrialOutcome o = assessTrial(trialScoring(sc), trialWithCosts(costs));
  CHECK(o.realCost == Approx(29 * 0.9 + 11 * 0.1));
  CHECK(o.solved);
  CHECK(o.finalCost == 0.1);
  costs(29) = 0.25;  // step 30, at t = 3.0 s: inside the last second
  CHECK_FALSE(assessTrial(trialScoring(sc), trialWithCosts(costs)).solved);
  costs(29) = 0.1;
  costs(28) = 0.25;  // step 29, at t = 2.9 s: before it
  CHECK(assessTrial(trialScoring(sc), trialWithCosts(costs)).solved);
  // A constraint that ends the rollout fails it; the missing steps cost what the last did.
  const Vec shortCosts = Vec::Constant(10, 0.05);
  o = assessTrial(trialScoring(sc), trialWithCosts(shortCosts, true));
  CHECK_FALSE(o.solved);
  CHECK(o.realCost == Approx(40 * 0.05));
  const Vec perStep = stepCosts(sc.learning.horizon, trialWithCosts(shortCosts, true));
  REQUIRE(perStep.size() == 41);
  CHECK(perStep(0) == 1.0);  // the start state's cost
  CHECK(perStep.tail(40).isApprox(Vec::Constant(40, 0.05)));
  // Discounting.
  sc.cost.discount = 0.5;
  o = assessTrial(trialScoring(sc), trialWithCosts(Vec::Constant(40, 1.0)));
  CHECK(o.realCost == Approx(1.0 - std::pow(0.5, 40)));
}

TEST_CASE("start distribution: ODE states exactly, augmented variables by cubature (Monte Carlo check)", "[learn]") {
  const Scenario cp = loadScenario(kRoot + "/configs/cartpole.yaml");
  const StartDistribution s = predictionStart(cp);
  // indices.state [x, v, dtheta, theta] from start.mean/std over [x, v, dtheta, theta].
  CHECK(s.means.cols() == 1);
  CHECK(s.means.col(0).isZero());
  CHECK(s.covariance.isApprox(0.01 * Mat::Identity(4, 4)));

  // The unicycle predicts xc, yc (the origin in its own frame), nonlinear in x, y and the yaw.
  const Scenario uni = loadScenario(kRoot + "/configs/unicycle.yaml");
  const StartDistribution u = predictionStart(uni);
  const auto D = static_cast<Index>(uni.predicted.size());
  Rng rng(3);
  constexpr int kSamples = 200000;
  Vec mean = Vec::Zero(D);
  Mat second = Mat::Zero(D, D);
  const auto nOde = static_cast<Index>(uni.odeStates.size());
  for (int k = 0; k < kSamples; ++k) {
    Vec z = uni.startMean + uni.startStd.cwiseProduct(rng.normalVector(uni.startStd.size()));
    const Vec aug = uni.dynamics->augment(z);
    Vec x(D);
    for (Index i = 0; i < D; ++i) {
      const Index f = uni.predictedInFull[static_cast<std::size_t>(i)];
      x(i) = f < nOde ? z(f) : aug(f - nOde);
    }
    mean += x;
    second += x * x.transpose();
  }
  mean /= kSamples;
  const Mat cov = second / kSamples - mean * mean.transpose();
  for (Index i = 0; i < D; ++i) {
    const double se = std::sqrt(cov(i, i) / kSamples);
    CHECK(std::abs(u.means(i, 0) - mean(i)) <= 4 * se + 1e-12);
    for (Index j = 0; j < D; ++j) {
      // Standard error of a covariance entry of a near-Gaussian: sqrt((s_ii s_jj + s_ij^2) / n).
      const double seCov = std::sqrt((cov(i, i) * cov(j, j) + cov(i, j) * cov(i, j)) / kSamples);
      CHECK(std::abs(u.covariance(i, j) - cov(i, j)) <= 4 * seCov + 1e-12);
    }
  }
  // xc and yc do spread: their variance is about that of x and y (0.1^2).
  for (const char* name : {"xc", "yc"}) {
    const auto it = std::find(uni.predicted.begin(), uni.predicted.end(), name);
    REQUIRE(it != uni.predicted.end());
    const auto i = static_cast<Index>(it - uni.predicted.begin());
    CHECK(u.covariance(i, i) == Approx(0.01).epsilon(0.05));
  }
}

TEST_CASE("start distribution: extra start means give one column each", "[learn]") {
  Scenario sc = loadScenario(kRoot + "/configs/cartpole.yaml");
  Vec other(4);
  other << 0.5, 0, 0, 0.1;
  sc.extraStartMeans.push_back(other);
  const StartDistribution s = predictionStart(sc);
  REQUIRE(s.means.cols() == 2);
  // indices.state is [x, v, dtheta, theta], the ODE order is [x, v, dtheta, theta].
  CHECK(s.means(0, 1) == 0.5);
  CHECK(s.means(3, 1) == 0.1);
}

TEST_CASE("trial outcome: bounds on states over the last second (the unicycle upright)", "[learn]") {
  const Scenario sc = loadScenario(kRoot + "/configs/unicycle.yaml");
  const SuccessCriterion& success = sc.learning.success;
  REQUIRE(success.states.size() == 2);
  REQUIRE(success.costBelow == 1.0);
  const Index H = sc.learning.horizon;  // 67 steps of 0.15 s: the last second is steps 61..67
  REQUIRE(H == 67);
  const auto column = [&](const std::string& name) {
    return static_cast<Index>(std::find(sc.fullStates.begin(), sc.fullStates.end(), name) - sc.fullStates.begin());
  };
  const Index roll = column("theta"), pitch = column("psif");
  REQUIRE(success.states[0].state == roll);
  REQUIRE(success.states[1].state == pitch);

  // Far from the origin (cost 0.9 throughout), but upright over the last second: solved.
  ScenarioRollout t = trialWithCosts(Vec::Constant(H, 0.9));
  t.rollout.latent = Mat::Zero(H + 1, static_cast<Index>(sc.fullStates.size()));
  t.rollout.latent.col(roll).head(60).setConstant(1.2);  // leaning far before the last second
  CHECK(assessTrial(trialScoring(sc), t).solved);
  t.rollout.latent(61, pitch) = -0.32;  // step 61 at 9.15 s: inside the last second
  CHECK_FALSE(assessTrial(trialScoring(sc), t).solved);
  t.rollout.latent(61, pitch) = -0.31;
  CHECK(assessTrial(trialScoring(sc), t).solved);
  t.rollout.latent(H, roll) = std::nan("");
  CHECK_FALSE(assessTrial(trialScoring(sc), t).solved);
  t.rollout.latent(H, roll) = 0.0;
  // A fall ends the rollout, which fails it however upright the steps before.
  ScenarioRollout fell = trialWithCosts(Vec::Constant(30, 0.1), true);
  fell.rollout.latent = Mat::Zero(31, static_cast<Index>(sc.fullStates.size()));
  CHECK_FALSE(assessTrial(trialScoring(sc), fell).solved);
}

TEST_CASE("success bounds name variables of the plant", "[learn][scenario]") {
  const std::string text = test::readText(kRoot + "/configs/unicycle.yaml");
  const std::string bad = std::regex_replace(text, std::regex("\\{state: psif, min: -0.314"), "{state: pitch, min: -0.314");
  REQUIRE(bad != text);
  try {
    (void)parseScenario(bad, "uni.yaml");
    FAIL("an unknown variable in learning.success.states was accepted");
  } catch (const InvalidArgument& e) {
    const std::string message = e.what();
    CHECK_THAT(message, Catch::Contains("learning.success.states[1].state"));
    CHECK_THAT(message, Catch::Contains("unknown variable 'pitch'"));
    CHECK_THAT(message, Catch::Contains("uni.yaml:"));
  }
  const std::string reversed =
      std::regex_replace(text, std::regex("\\{state: theta, min: -0.3141592653589793, max: 0.3141592653589793\\}"),
                         "{state: theta, min: 0.3, max: -0.3}");
  REQUIRE(reversed != text);
  CHECK_THROWS_WITH(parseScenario(reversed, "uni.yaml"), Catch::Contains("min must be below max"));
}

TEST_CASE("success at_width: the task's test kept under a wider cost", "[learn][scenario]") {
  const Scenario narrow = loadScenario(kRoot + "/configs/cartpole.yaml");
  const Scenario wide = loadScenario(kRoot + "/configs/cartpole.yaml",
                                     {"cost.width=0.5", "learning.success.at_width=0.25"});
  REQUIRE(narrow.learning.success.costBelow == 0.2);
  const double converted = wide.learning.success.costBelow;
  CHECK(converted == Approx(1.0 - std::pow(0.8, 0.25)).epsilon(1e-14));
  // The same states pass at either width: the pole around the threshold of the tip's distance
  // to upright (about 0.167 m), the cart at several places.
  const auto costNarrow = buildCost(narrow);
  const auto costWide = buildCost(wide);
  const Index D = static_cast<Index>(narrow.predicted.size());
  REQUIRE(narrow.predicted == std::vector<std::string>{"x", "v", "dtheta", "theta"});
  int passed = 0, failed = 0;
  for (double x : {-0.1, 0.0, 0.05, 0.12}) {
    for (int k = 0; k <= 400; ++k) {
      Vec m = Vec::Zero(D);
      m(0) = x;
      m(3) = M_PI - 0.6 * k / 400.0;
      const double cNarrow = costNarrow->evaluate(m, Mat::Zero(D, D)).L;
      const double cWide = costWide->evaluate(m, Mat::Zero(D, D)).L;
      if (std::abs(cNarrow - 0.2) < 1e-9) continue;  // on the threshold itself rounding decides
      const bool pass = cNarrow < 0.2;
      CHECK(pass == (cWide < converted));
      (pass ? passed : failed) += 1;
    }
  }
  CHECK(passed > 100);
  CHECK(failed > 100);
  // Without a width there is nothing to convert.
  const std::string text = test::readText(kRoot + "/configs/cartpole.yaml");
  std::string quadratic = std::regex_replace(
      text, std::regex("  type: cart_pole_distance[^\\n]*\\n  pole_length: 0.5\\n  width: 0.25\\n"),
      "  type: quadratic\n  target: [0, 0, 0, 3.14]\n  weights: [[1, 0, 0, 0], [0, 0, 0, 0], [0, 0, 0, 0], [0, 0, 0, 1]]\n");
  REQUIRE(quadratic != text);
  quadratic = std::regex_replace(quadratic, std::regex("    cost_below: 0.2 "), "    at_width: 0.25\n    cost_below: 0.2 ");
  REQUIRE_NOTHROW(parseScenario(std::regex_replace(quadratic, std::regex("    at_width: 0.25\\n"), ""), "q.yaml"));
  try {
    (void)parseScenario(quadratic, "q.yaml");
    FAIL("learning.success.at_width was accepted with a quadratic cost");
  } catch (const InvalidArgument& e) {
    const std::string message = e.what();
    CHECK_THAT(message, Catch::Contains("q.yaml:"));
    CHECK_THAT(message, Catch::Contains("learning.success.at_width"));
    CHECK_THAT(message, Catch::Contains("'quadratic' has none"));
  }
}

TEST_CASE("success at_width with several cost widths: the same states pass", "[learn][scenario]") {
  const Scenario narrow = loadScenario(kRoot + "/configs/cartpole.yaml");
  const Scenario mixed = loadScenario(kRoot + "/configs/cartpole.yaml",
                                      {"cost.width=[0.25, 1]", "learning.success.at_width=0.25"});
  const double converted = mixed.learning.success.costBelow;
  CHECK(converted == Approx(0.5 * (0.2 + 1.0 - std::pow(0.8, 0.0625))).epsilon(1e-14));
  const auto costNarrow = buildCost(narrow);
  const auto costMixed = buildCost(mixed);
  const Index D = static_cast<Index>(narrow.predicted.size());
  int passed = 0, failed = 0;
  for (double x : {-0.1, 0.0, 0.07}) {
    for (int k = 0; k <= 300; ++k) {
      Vec m = Vec::Zero(D);
      m(0) = x;
      m(3) = M_PI - 0.6 * k / 300.0;
      const double cNarrow = costNarrow->evaluate(m, Mat::Zero(D, D)).L;
      if (std::abs(cNarrow - 0.2) < 1e-9) continue;
      const bool pass = cNarrow < 0.2;
      CHECK(pass == (costMixed->evaluate(m, Mat::Zero(D, D)).L < converted));
      (pass ? passed : failed) += 1;
    }
  }
  CHECK(passed > 50);
  CHECK(failed > 50);
}
