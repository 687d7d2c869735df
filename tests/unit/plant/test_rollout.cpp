// rollout (the original's base/rollout.m): reproducibility, measurement noise and its
// statistics, augmented variables, constraints, costs on latent states, argument checks.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "pilco/core/error.hpp"
#include "pilco/core/random.hpp"
#include "pilco/plant/cart_pole.hpp"
#include "pilco/plant/rollout.hpp"
#include "pilco/plant/simulator.hpp"
#include "support/reference.hpp"

using namespace pilco;
using namespace pilco::test;

namespace {

// dz/dt = B u for a fixed matrix B (n states, m controls); with B = 0 the state never moves.
// One augmented variable: the sum of the squared states.
class LinearDrift final : public Dynamics {
 public:
  explicit LinearDrift(Mat b) : b_(std::move(b)) {}
  [[nodiscard]] Index stateDim() const override { return b_.rows(); }
  [[nodiscard]] Index controlDim() const override { return b_.cols(); }
  [[nodiscard]] std::vector<std::string> stateNames() const override {
    std::vector<std::string> names;
    for (Index i = 0; i < b_.rows(); ++i) names.push_back(std::string("z").append(std::to_string(i)));
    return names;
  }
  [[nodiscard]] std::vector<Index> angleStates() const override { return {}; }
  [[nodiscard]] std::vector<std::string> augmentedNames() const override { return {"norm2"}; }

 private:
  void doDerivative(const Eigen::Ref<const Vec>&, const Eigen::Ref<const Vec>& u,
                    Eigen::Ref<Vec> dz) const override {
    dz = b_ * u;
  }
  [[nodiscard]] Vec doAugment(const Eigen::Ref<const Vec>& z) const override {
    return Vec::Constant(1, z.squaredNorm());
  }
  Mat b_;
};

Vec values(std::initializer_list<double> v) {
  Vec out(static_cast<Index>(v.size()));
  Index i = 0;
  for (double x : v) out(i++) = x;
  return out;
}

Simulator cartPoleSimulator() {
  return Simulator(std::make_shared<CartPole>(), SimulatorSettings{});
}

// A smooth feedback law on the cart-pole's observed state.
Controller cartPoleController() {
  return [](const Vec& x, Index t) {
    return Vec::Constant(1, 5.0 * std::sin(x(3) + 0.3 * static_cast<double>(t)) - x(1));
  };
}

Mat noise3() {
  Mat s(3, 3);
  s << 0.04, 0.01, -0.005,
       0.01, 0.09, 0.02,
      -0.005, 0.02, 0.01;
  return s;
}

}  // namespace

TEST_CASE("Rollout with the same seed is reproducible", "[plant][rollout]") {
  const Simulator sim = cartPoleSimulator();
  RolloutSettings settings;
  settings.horizon = 15;
  settings.noiseCovariance = 1e-3 * Mat::Identity(4, 4);
  const Vec start = values({0.0, 0.1, -0.2, 0.05});
  const StateCost cost = [](const Vec& x) { return 1.0 - std::cos(x(3)); };
  Rng rng1(99), rng2(99), rng3(100);
  const Rollout a = rollout(sim, start, cartPoleController(), settings, rng1, cost);
  const Rollout b = rollout(sim, start, cartPoleController(), settings, rng2, cost);
  const Rollout c = rollout(sim, start, cartPoleController(), settings, rng3, cost);
  REQUIRE(a.steps == 15);
  CHECK(a.observed.rows() == 16);
  CHECK(a.observed.cols() == 4);
  CHECK(a.actions.rows() == 15);
  CHECK(a.actions.cols() == 1);
  CHECK(a.cost.size() == 15);
  CHECK_FALSE(a.stoppedByConstraint);
  CHECK(a.observed == b.observed);
  CHECK(a.latent == b.latent);
  CHECK(a.actions == b.actions);
  CHECK(a.cost == b.cost);
  CHECK(a.latent.row(0) == start.transpose());
  // Another seed gives other measurements, hence other controls and latent states.
  CHECK(a.observed != c.observed);
  CHECK(a.latent.bottomRows(15) != c.latent.bottomRows(15));
}

TEST_CASE("Rollout follows the simulator and the controller", "[plant][rollout]") {
  const Simulator sim = cartPoleSimulator();
  RolloutSettings settings;
  settings.horizon = 8;
  settings.noiseCovariance = 0.01 * Mat::Identity(4, 4);
  const Vec start = values({0.2, 0.0, 0.3, 3.0});
  std::vector<Vec> seen;
  const Controller controller = [&seen](const Vec& x, Index t) {
    REQUIRE(t == static_cast<Index>(seen.size()));
    seen.push_back(x);
    return Vec::Constant(1, 2.0 * x(0) - 1.0);
  };
  Rng rng(5);
  const Rollout r = rollout(sim, start, controller, settings, rng);
  REQUIRE(r.steps == 8);
  REQUIRE(seen.size() == 8u);
  CHECK(r.cost.size() == 0);
  Vec applied = Vec::Zero(1);
  for (Index t = 0; t < 8; ++t) {
    INFO("step " << t);
    // The controller sees the observed state; the latent state follows the simulator.
    CHECK(seen[static_cast<std::size_t>(t)] == r.observed.row(t).transpose());
    CHECK(r.actions(t, 0) == 2.0 * r.observed(t, 0) - 1.0);
    const Vec next = sim.step(r.latent.row(t).transpose(), r.actions.row(t).transpose(), applied);
    CHECK(next == r.latent.row(t + 1).transpose());
  }
}

TEST_CASE("Rollout without noise observes the latent states", "[plant][rollout]") {
  const Simulator sim = cartPoleSimulator();
  const Vec start = values({0.0, 0.1, -0.2, 0.05});
  for (const Mat& covariance : {Mat(), Mat(Mat::Zero(4, 4))}) {
    RolloutSettings settings;
    settings.horizon = 10;
    settings.noiseCovariance = covariance;
    Rng rng(7);
    const Rollout r = rollout(sim, start, cartPoleController(), settings, rng);
    REQUIRE(r.steps == 10);
    CHECK(r.observed == r.latent);
    // No noise is drawn: the generator is untouched.
    Rng fresh(7);
    CHECK(rng.normal() == fresh.normal());
  }
}

TEST_CASE("Rollout measurement noise has the given covariance", "[plant][rollout][montecarlo]") {
  // A plant that never moves: observed - latent is the noise alone.
  const auto plant = std::make_shared<LinearDrift>(Mat::Zero(3, 1));
  const Simulator sim(plant, SimulatorSettings{});
  const Controller zero = [](const Vec&, Index) { return Vec::Zero(1); };
  const Vec start = values({0.5, -1.0, 2.0});

  SECTION("positive definite") {
    RolloutSettings settings;
    settings.horizon = 99;
    settings.noiseCovariance = noise3();
    const Mat& sigma = settings.noiseCovariance;
    Rng rng(2718);
    const int rollouts = 1000;  // 100 measurements each: 1e5 samples
    Mat sum = Mat::Zero(3, 1), outer = Mat::Zero(3, 3);
    long count = 0;
    double latentMoved = 0.0, augmentError = 0.0;
    for (int k = 0; k < rollouts; ++k) {
      const Rollout r = rollout(sim, start, zero, settings, rng);
      REQUIRE(r.steps == 99);
      for (Index t = 0; t <= r.steps; ++t) {
        const Vec latent = r.latent.row(t).head(3).transpose();
        const Vec observed = r.observed.row(t).head(3).transpose();
        latentMoved = std::max(latentMoved, (latent - start).cwiseAbs().maxCoeff());
        // The augmented variables are computed from the measured, resp. latent, ODE states
        // (up to the summation order of a vectorised reduction).
        augmentError = std::max(
            {augmentError, std::abs(r.observed(t, 3) - observed.squaredNorm()) / observed.squaredNorm(),
             std::abs(r.latent(t, 3) - start.squaredNorm()) / start.squaredNorm()});
        const Vec e = observed - latent;
        sum += e;
        outer += e * e.transpose();
        ++count;
      }
    }
    CHECK(latentMoved == 0.0);
    CHECK(augmentError < 1e-14);
    const double n = static_cast<double>(count);
    REQUIRE(n >= 1e5);
    const Vec mean = sum / n;
    const Mat cov = outer / n - mean * mean.transpose();
    for (Index i = 0; i < 3; ++i) {
      const double se = std::sqrt(sigma(i, i) / n);
      INFO("mean " << i << ": " << mean(i) << " (se " << se << ")");
      CHECK(std::abs(mean(i)) < 4.0 * se);
      for (Index j = 0; j < 3; ++j) {
        // Standard error of a Gaussian sample covariance.
        const double seCov = std::sqrt((sigma(i, i) * sigma(j, j) + sigma(i, j) * sigma(i, j)) / n);
        INFO("cov(" << i << ", " << j << "): " << cov(i, j) << " vs " << sigma(i, j) << " (se "
                    << seCov << ")");
        CHECK(std::abs(cov(i, j) - sigma(i, j)) < 4.0 * seCov);
      }
    }
  }
  SECTION("singular (positive semi-definite)") {
    // The noise of z0 and z1 is the same draw, z2 is measured exactly.
    RolloutSettings settings;
    settings.horizon = 99;
    settings.noiseCovariance = Mat::Zero(3, 3);
    settings.noiseCovariance.topLeftCorner(2, 2).setConstant(0.25);
    Rng rng(31);
    double sumSq = 0.0, worst = 0.0;
    long count = 0;
    for (int k = 0; k < 1000; ++k) {
      const Rollout r = rollout(sim, start, zero, settings, rng);
      for (Index t = 0; t <= r.steps; ++t) {
        const RowVec e = r.observed.row(t).head(3) - r.latent.row(t).head(3);
        worst = std::max({worst, std::abs(e(0) - e(1)), std::abs(e(2))});
        sumSq += e(0) * e(0);
        ++count;
      }
    }
    CHECK(worst < 1e-14);
    const double n = static_cast<double>(count);
    const double variance = sumSq / n;
    // Var of the sample variance of N(0, s): 2 s^2 / n.
    CHECK(std::abs(variance - 0.25) < 4.0 * std::sqrt(2.0 * 0.25 * 0.25 / n));
  }
}

TEST_CASE("Rollout stops at the first constraint violation", "[plant][rollout][constraint]") {
  // dz/dt = u with u = 1: z(t) = 0.1 (t + 1) after step t.
  const auto plant = std::make_shared<LinearDrift>(Mat::Constant(1, 1, 1.0));
  const Simulator sim(plant, SimulatorSettings{});
  int calls = 0;
  const Controller up = [&calls](const Vec&, Index) {
    ++calls;
    return Vec::Constant(1, 1.0);
  };
  const StateCost cost = [](const Vec& x) { return x(0); };
  RolloutSettings settings;
  settings.horizon = 20;
  settings.constraints = {{0, -1.0, 0.45}};
  Rng rng(1);
  const Rollout r = rollout(sim, Vec::Zero(1), up, settings, rng, cost);
  // Step 4 reaches 0.5 > 0.45: it is not recorded.
  CHECK(calls == 5);
  CHECK(r.stoppedByConstraint);
  REQUIRE(r.steps == 4);
  REQUIRE(r.latent.rows() == 5);
  REQUIRE(r.observed.rows() == 5);
  REQUIRE(r.actions.rows() == 4);
  REQUIRE(r.cost.size() == 4);
  for (Index t = 0; t <= 4; ++t) {
    CHECK(r.latent(t, 0) == Approx(0.1 * static_cast<double>(t)).margin(1e-12));
  }
  CHECK(r.actions == Mat::Ones(4, 1));
  for (Index t = 0; t < 4; ++t) CHECK(r.cost(t) == r.latent(t + 1, 0));

  SECTION("lower bounds, several constraints") {
    const Controller down = [](const Vec&, Index) { return Vec::Constant(1, -1.0); };
    RolloutSettings s2 = settings;
    s2.constraints = {{0, -10.0, 10.0}, {0, -0.25, 5.0}};
    Rng rng2(1);
    const Rollout d = rollout(sim, Vec::Zero(1), down, s2, rng2);
    CHECK(d.stoppedByConstraint);
    CHECK(d.steps == 2);  // -0.3 after step 2
  }
  SECTION("a violation at the first step leaves only the start") {
    RolloutSettings s3 = settings;
    s3.constraints = {{0, -1.0, 0.05}};
    Rng rng3(1);
    const Rollout d = rollout(sim, Vec::Zero(1), up, s3, rng3, cost);
    CHECK(d.stoppedByConstraint);
    CHECK(d.steps == 0);
    CHECK(d.latent.rows() == 1);
    CHECK(d.actions.rows() == 0);
    CHECK(d.cost.size() == 0);
  }
  SECTION("bounds that are never left") {
    RolloutSettings s4 = settings;
    s4.constraints = {{0, -1.0, 5.0}};
    Rng rng4(1);
    const Rollout d = rollout(sim, Vec::Zero(1), up, s4, rng4);
    CHECK_FALSE(d.stoppedByConstraint);
    CHECK(d.steps == 20);
  }
}

TEST_CASE("Rollout costs the latent states", "[plant][rollout]") {
  const Simulator sim = cartPoleSimulator();
  RolloutSettings settings;
  settings.horizon = 12;
  settings.noiseCovariance = 0.1 * Mat::Identity(4, 4);  // large: observed and latent differ
  const StateCost cost = [](const Vec& x) { return x(0) * x(0) + 1.0 - std::cos(x(3)); };
  Rng rng(12);
  const Rollout r =
      rollout(sim, values({0.0, 0.0, 0.0, 0.0}), cartPoleController(), settings, rng, cost);
  REQUIRE(r.steps == 12);
  for (Index t = 0; t < 12; ++t) {
    CHECK(r.cost(t) == cost(r.latent.row(t + 1).transpose()));
    CHECK(r.cost(t) != cost(r.observed.row(t + 1).transpose()));
  }
}

TEST_CASE("Rollout starts the held control at zero", "[plant][rollout]") {
  // With the lag hold, the first interval relaxes from u = 0 toward the set-point.
  const auto plant = std::make_shared<LinearDrift>(Mat::Constant(1, 1, 1.0));
  SimulatorSettings s;
  s.dt = 0.1;
  s.hold = ControlHold::Lag;
  s.tau = 0.05;
  const Simulator sim(plant, s);
  RolloutSettings settings;
  settings.horizon = 1;
  Rng rng(3);
  const Controller constant = [](const Vec&, Index) { return Vec::Constant(1, 2.0); };
  const Rollout r = rollout(sim, Vec::Zero(1), constant, settings, rng);
  // int_0^dt [f + (0 - f) e^{-t/tau}] dt = f dt - f tau (1 - e^{-dt/tau}).
  const double expected = 2.0 * 0.1 - 2.0 * 0.05 * (1.0 - std::exp(-0.1 / 0.05));
  CHECK(r.latent(1, 0) == Approx(expected).epsilon(1e-10));
}

TEST_CASE("Rollout checks its arguments", "[plant][rollout][invalid]") {
  const Simulator sim = cartPoleSimulator();
  const Vec start = values({0.0, 0.1, -0.2, 0.05});
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const auto run = [&](const RolloutSettings& s, const Vec& x0, const Controller& c) {
    Rng rng(0);
    return rollout(sim, x0, c, s, rng);
  };
  const Controller good = cartPoleController();
  RolloutSettings ok;
  ok.horizon = 3;
  CHECK_NOTHROW(run(ok, start, good));

  const auto rejected = [&](const RolloutSettings& s, const Vec& x0, const Controller& c,
                            const std::string& field) {
    INFO(field);
    CHECK_THROWS_AS(run(s, x0, c), InvalidArgument);
    CHECK_THROWS_WITH(run(s, x0, c), Catch::Contains(field));
  };
  RolloutSettings h = ok;
  h.horizon = 0;
  rejected(h, start, good, "horizon");
  rejected(ok, values({0.0, 0.1, -0.2}), good, "start");
  rejected(ok, values({0.0, nan, -0.2, 0.0}), good, "start");
  rejected(ok, start, Controller(), "controller");

  RolloutSettings n = ok;
  n.noiseCovariance = Mat::Identity(3, 3);
  rejected(n, start, good, "noiseCovariance");
  n.noiseCovariance = Mat::Identity(4, 4);
  n.noiseCovariance(0, 1) = 0.5;  // not symmetric
  rejected(n, start, good, "noiseCovariance");
  n.noiseCovariance = Mat::Identity(4, 4);
  n.noiseCovariance(2, 2) = -0.1;  // not positive semi-definite
  rejected(n, start, good, "noiseCovariance");
  n.noiseCovariance = Mat::Identity(4, 4);
  n.noiseCovariance(3, 3) = nan;
  rejected(n, start, good, "noiseCovariance");

  RolloutSettings c = ok;
  c.constraints = {{4, -1.0, 1.0}};
  rejected(c, start, good, "constraints[0].state");
  c.constraints = {{0, -1.0, 1.0}, {-1, -1.0, 1.0}};
  rejected(c, start, good, "constraints[1].state");
  c.constraints = {{0, 1.0, 1.0}};
  rejected(c, start, good, "lower");
  c.constraints = {{0, 2.0, 1.0}};
  rejected(c, start, good, "lower");
  c.constraints = {{0, nan, 1.0}};
  rejected(c, start, good, "lower");

  rejected(ok, start, [](const Vec&, Index) { return Vec::Zero(2); }, "controller");
  rejected(ok, start, [nan](const Vec&, Index) { return Vec::Constant(1, nan); }, "controller");
}
