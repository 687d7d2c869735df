// The reverse-mode (adjoint) gradient of J against the forward-mode one and against central
// differences, on random problems of several shapes: one and two controls, full and FITC
// dynamics, several start means, discounting, linear and RBF policies of up to 100 centres.
#include <catch2/catch.hpp>

#include <memory>
#include <string>

#include "gp/gp_fixtures.hpp"
#include "pilco/core/random.hpp"
#include "pilco/cost/distance_cost.hpp"
#include "pilco/propagation/value.hpp"
#include "policy/policy_testing.hpp"

using namespace pilco;
using namespace pilco::test;

namespace {

struct Problem {
  std::string name;
  StateLayout layout;
  std::unique_ptr<GpPredictor> dynamics;
  std::unique_ptr<Policy> policy;
  std::unique_ptr<Cost> cost;
  Mat m0;
  Mat S0;
  int horizon = 8;
  double gamma = 1.0;
};

/// A state (dx, x, dtheta, theta) like the cart-pole's, or two angles with two controls.
Problem randomProblem(Rng& rng, const std::string& name, Index controls, Index centres, Index trainingPoints,
                      Index inducing, Index startMeans, double gamma, bool linear) {
  Problem p;
  p.name = name;
  p.layout.stateDim = 4;
  p.layout.differenceTargets = {0, 1, 2, 3};
  if (controls == 1) {
    p.layout.angles = {3};
    p.layout.policyInputs = {0, 1, 2, 4, 5};      // dx, x, dtheta, sin, cos
    p.layout.dynamicsInputs = {0, 1, 2, 4, 5};
  } else {
    p.layout.angles = {2, 3};
    p.layout.policyInputs = {0, 1, 4, 5, 6, 7};   // two rates, sin/cos of two angles
    p.layout.dynamicsInputs = {0, 1, 4, 5, 6, 7};
  }
  const Index Dpi = static_cast<Index>(p.layout.policyInputs.size());
  const Index Dgp = static_cast<Index>(p.layout.dynamicsInputs.size()) + controls;
  GpModel model = randomGpModel(rng, trainingPoints, Dgp, 4, inducing);
  model.targets *= 0.3;
  p.dynamics = std::make_unique<GpPredictor>(model, inducing > 0 ? GpKind::Sparse : GpKind::Full);
  std::unique_ptr<Policy> inner;
  if (linear) inner = std::make_unique<LinearPolicy>(0.3 * rng.normalMatrix(controls, Dpi), 0.1 * rng.normalVector(controls));
  else inner = randomRbf(rng, Dpi, controls, centres);
  p.policy = std::make_unique<SquashedPolicy>(std::move(inner), Vec::Constant(controls, 3.0));
  Vec target = Vec::Zero(4);
  target(3) = 3.14159;
  const Mat Q = controls == 1 ? DistanceCost::cartPoleQ(0.6) : DistanceCost::doublePendulumQ(0.5, 0.5);
  p.cost = std::make_unique<DistanceCost>(target, p.layout.angles, Q, std::vector<double>{0.25, 0.8});
  p.m0 = 0.2 * rng.normalMatrix(4, startMeans);
  p.S0 = rng.spdMatrix(4, 0.01);
  p.gamma = gamma;
  return p;
}

std::vector<Problem> problems() {
  Rng rng(31);
  std::vector<Problem> out;
  out.push_back(randomProblem(rng, "one control, 10 centres, full GP", 1, 10, 30, 0, 1, 1.0, false));
  out.push_back(randomProblem(rng, "one control, linear policy, discounted", 1, 0, 30, 0, 1, 0.9, true));
  out.push_back(randomProblem(rng, "two controls, 20 centres, FITC, two start means", 2, 20, 40, 15, 2, 0.95, false));
  out.push_back(randomProblem(rng, "one control, 100 centres, full GP", 1, 100, 25, 0, 1, 1.0, false));
  return out;
}

double scaledError(const Vec& a, const Vec& b) {
  return (a - b).cwiseAbs().maxCoeff() / std::max(1e-300, b.cwiseAbs().maxCoeff());
}

}  // namespace

TEST_CASE("value: the reverse-mode gradient equals the forward-mode one", "[propagation][adjoint]") {
  for (const Problem& p : problems()) {
    SECTION(p.name) {
      const ValueResult reverse = value(p.m0, p.S0, p.layout, *p.dynamics, *p.policy, *p.cost, p.horizon,
                                        p.gamma, true, GradientMode::Reverse);
      const ValueResult forward = value(p.m0, p.S0, p.layout, *p.dynamics, *p.policy, *p.cost, p.horizon,
                                        p.gamma, true, GradientMode::Forward);
      const ValueResult plain =
          value(p.m0, p.S0, p.layout, *p.dynamics, *p.policy, *p.cost, p.horizon, p.gamma, false);
      INFO("J = " << reverse.J << ", |dJ/dp| = " << forward.dJdp.cwiseAbs().maxCoeff());
      CHECK(reverse.J == Approx(forward.J).epsilon(1e-13));
      CHECK(reverse.J == Approx(plain.J).epsilon(1e-13));
      REQUIRE(reverse.dJdp.size() == p.policy->numParams());
      CHECK(forward.dJdp.cwiseAbs().maxCoeff() > 0);
      CHECK(scaledError(reverse.dJdp, forward.dJdp) <= 1e-10);
    }
  }
}

TEST_CASE("value: J alone is J of the evaluation with dJ/dp, bit for bit", "[propagation][adjoint]") {
  // The policy search evaluates its line search's trial points without dJ/dp and the accepted
  // ones with it: the same J either way keeps the search's comparisons, and so its path, the
  // same as if every point had had its gradient.
  for (const Problem& p : problems()) {
    SECTION(p.name) {
      const ValueResult reverse = value(p.m0, p.S0, p.layout, *p.dynamics, *p.policy, *p.cost, p.horizon,
                                        p.gamma, true, GradientMode::Reverse);
      const ValueResult plain =
          value(p.m0, p.S0, p.layout, *p.dynamics, *p.policy, *p.cost, p.horizon, p.gamma, false);
      INFO("J = " << reverse.J << ", difference " << reverse.J - plain.J);
      CHECK(reverse.J == plain.J);
    }
  }
}

TEST_CASE("value: the reverse-mode gradient passes central differences", "[propagation][adjoint][fd]") {
  for (const Problem& p : problems()) {
    SECTION(p.name) {
      const ValueResult r = value(p.m0, p.S0, p.layout, *p.dynamics, *p.policy, *p.cost, p.horizon, p.gamma,
                                  true, GradientMode::Reverse);
      const Vec x = p.policy->params();
      auto probe = p.policy->clone();
      // Central differences of a sample of parameters (all of them for the small policies).
      const Index P = x.size();
      const Index stride = std::max<Index>(1, P / 60);
      double worst = 0;
      for (Index i = 0; i < P; i += stride) {
        const double h = 3e-5 * std::max(1.0, std::abs(x(i)));
        Vec xp = x, xm = x;
        xp(i) += h;
        xm(i) -= h;
        probe->setParams(xp);
        const double jp = value(p.m0, p.S0, p.layout, *p.dynamics, *probe, *p.cost, p.horizon, p.gamma, false).J;
        probe->setParams(xm);
        const double jm = value(p.m0, p.S0, p.layout, *p.dynamics, *probe, *p.cost, p.horizon, p.gamma, false).J;
        const double fd = (jp - jm) / (2 * h);
        const double scale = std::max({std::abs(fd), std::abs(r.dJdp(i)), 1e-3 * r.dJdp.cwiseAbs().maxCoeff()});
        worst = std::max(worst, std::abs(fd - r.dJdp(i)) / scale);
      }
      INFO("worst scaled error " << worst);
      CHECK(worst <= 1e-5);
    }
  }
}
