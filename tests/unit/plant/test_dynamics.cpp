// The pendulum, cart-pole, double-pendulum (pendubot and two actuators) and cart-double-pendulum
// plants: reference vectors of the original dynamics_*.m, their energy branches, the power
// balance dE/dt = (controls - friction) . dq, conservation of energy, parameter checks.
#include <catch2/catch.hpp>

#include <cmath>
#include <functional>
#include <limits>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include "pilco/core/error.hpp"
#include "pilco/core/random.hpp"
#include "pilco/plant/cart_double_pendulum.hpp"
#include "pilco/plant/cart_pole.hpp"
#include "pilco/plant/double_pendulum.hpp"
#include "pilco/plant/pendulum.hpp"
#include "pilco/plant/simulator.hpp"
#include "support/reference.hpp"

using namespace pilco;
using namespace pilco::test;

namespace {

// Closed-form right-hand sides: rounding only.
constexpr double kRhsRel = 1e-12;
constexpr double kRhsAbs = 1e-12;

struct PlantCase {
  std::string tag;  ///< scenario tag of the reference file
  std::shared_ptr<const Dynamics> plant;
};

std::vector<PlantCase> referencePlants() {
  return {{"pendulum", std::make_shared<Pendulum>()},
          {"cartPole", std::make_shared<CartPole>()},
          {"pendubot", std::make_shared<DoublePendulum>(DoublePendulumParams{}, 1)},
          {"doublePendulum", std::make_shared<DoublePendulum>(DoublePendulumParams{}, 2)},
          {"cartDoublePendulum", std::make_shared<CartDoublePendulum>()}};
}

// The same plants without friction, for the conservation tests.
std::vector<PlantCase> frictionlessPlants() {
  PendulumParams pendulum;
  pendulum.friction = 0.0;
  CartPoleParams cartPole;
  cartPole.friction = 0.0;
  DoublePendulumParams doublePendulum;  // the original's joints have no friction
  CartDoublePendulumParams cdp;
  cdp.friction = 0.0;
  return {{"pendulum", std::make_shared<Pendulum>(pendulum)},
          {"cartPole", std::make_shared<CartPole>(cartPole)},
          {"pendubot", std::make_shared<DoublePendulum>(doublePendulum, 1)},
          {"doublePendulum", std::make_shared<DoublePendulum>(doublePendulum, 2)},
          {"cartDoublePendulum", std::make_shared<CartDoublePendulum>(cdp)}};
}

Vec values(std::initializer_list<double> v) {
  Vec out(static_cast<Index>(v.size()));
  Index i = 0;
  for (double x : v) out(i++) = x;
  return out;
}

// Central-difference gradient of the energy.
Vec energyGradient(const Dynamics& plant, const Vec& z) {
  const double h = 1e-6;
  Vec g(z.size());
  for (Index i = 0; i < z.size(); ++i) {
    Vec plus = z, minus = z;
    plus(i) += h;
    minus(i) -= h;
    g(i) = (plant.energy(plus) - plant.energy(minus)) / (2.0 * h);
  }
  return g;
}

}  // namespace

TEST_CASE("Plants match the original dynamics functions", "[plant][dynamics][reference]") {
  for (const auto& [tag, plant] : referencePlants()) {
    const std::string file = "scenario_" + tag + "_dynamics.json";
    for (const auto& c : referenceCases(file)) {
      const std::string name = c["name"].as<std::string>();
      INFO(name);
      const Vec z = vector(c["inputs"]["z"]);
      const Vec u = vector(c["inputs"]["u"]);
      REQUIRE(z.size() == plant->stateDim());
      REQUIRE(u.size() == plant->controlDim());
      requireClose(plant->derivative(z, u), matrix(c["outputs"]["dz"]), kRhsRel, kRhsAbs,
                   name + " dz");
      // The two-argument branch of dynamics_cp, _pendubot, _dp and _cdp is the mechanical
      // energy (kinetic plus potential); the pendulum file has none.
      if (c["outputs"]["nargin2_output"]) {
        requireClose(Mat::Constant(1, 1, plant->energy(z)), matrix(c["outputs"]["nargin2_output"]),
                     kRhsRel, kRhsAbs, name + " energy");
      } else {
        CHECK(tag == "pendulum");
      }
    }
  }
}

TEST_CASE("Plants describe their states", "[plant][dynamics]") {
  const Pendulum pendulum;
  CHECK(pendulum.stateNames() == std::vector<std::string>{"dtheta", "theta"});
  CHECK(pendulum.angleStates() == std::vector<Index>{1});
  CHECK(pendulum.controlDim() == 1);

  const CartPole cartPole;
  CHECK(cartPole.stateNames() == std::vector<std::string>{"x", "v", "dtheta", "theta"});
  CHECK(cartPole.angleStates() == std::vector<Index>{3});
  CHECK(cartPole.controlDim() == 1);

  const DoublePendulum pendubot(DoublePendulumParams{}, 1);
  const DoublePendulum twoLinks(DoublePendulumParams{}, 2);
  for (const DoublePendulum* p : {&pendubot, &twoLinks}) {
    CHECK(p->stateNames() == std::vector<std::string>{"dtheta1", "dtheta2", "theta1", "theta2"});
    CHECK(p->angleStates() == std::vector<Index>{2, 3});
    CHECK(p->stateDim() == 4);
  }
  CHECK(pendubot.controlDim() == 1);
  CHECK(twoLinks.controlDim() == 2);

  const CartDoublePendulum cdp;
  CHECK(cdp.stateNames() ==
        std::vector<std::string>{"x", "v", "dtheta1", "dtheta2", "theta1", "theta2"});
  CHECK(cdp.angleStates() == std::vector<Index>{4, 5});
  CHECK(cdp.controlDim() == 1);

  for (const auto& [tag, plant] : referencePlants()) {
    INFO(tag);
    CHECK(plant->hasEnergy());
    CHECK(static_cast<Index>(plant->stateNames().size()) == plant->stateDim());
    CHECK(plant->augmentedNames().empty());
    CHECK(plant->augment(Vec::Zero(plant->stateDim())).size() == 0);
  }
}

TEST_CASE("Plant defaults are the original parameter values", "[plant][dynamics]") {
  const PendulumParams p = Pendulum().params();
  CHECK(p.mass == 1.0);
  CHECK(p.length == 1.0);
  CHECK(p.friction == 0.01);
  CHECK(p.gravity == 9.82);
  const CartPoleParams c = CartPole().params();
  CHECK(c.cart_mass == 0.5);
  CHECK(c.pole_mass == 0.5);
  CHECK(c.pole_length == 0.5);
  CHECK(c.friction == 0.1);
  CHECK(c.gravity == 9.82);
  const DoublePendulumParams d = DoublePendulum(DoublePendulumParams{}, 1).params();
  CHECK(d.link1_mass == 0.5);
  CHECK(d.link2_mass == 0.5);
  CHECK(d.link1_length == 0.5);
  CHECK(d.link2_length == 0.5);
  CHECK(d.friction1 == 0.0);
  CHECK(d.friction2 == 0.0);
  CHECK(d.gravity == 9.82);
  const CartDoublePendulumParams e = CartDoublePendulum().params();
  CHECK(e.cart_mass == 0.5);
  CHECK(e.link1_mass == 0.5);
  CHECK(e.link2_mass == 0.5);
  CHECK(e.link1_length == 0.6);
  CHECK(e.link2_length == 0.6);
  CHECK(e.friction == 0.1);
  CHECK(e.gravity == 9.82);
}

TEST_CASE("Plants rest in their hanging equilibrium", "[plant][dynamics]") {
  const double pi = std::numbers::pi;
  const Pendulum pendulum;
  CHECK(pendulum.derivative(values({0.0, 0.0}), values({0.0})).cwiseAbs().maxCoeff() == 0.0);
  CHECK(pendulum.energy(values({0.0, 0.0})) == Approx(-0.5 * 9.82));
  CHECK(pendulum.energy(values({0.0, pi})) == Approx(0.5 * 9.82));
  const CartPole cartPole;
  CHECK(cartPole.derivative(values({0.3, 0.0, 0.0, 0.0}), values({0.0})).cwiseAbs().maxCoeff() ==
        0.0);
  // Angles from upright: hanging is theta = pi, with sin(pi) ~ 1e-16.
  const DoublePendulum twoLinks(DoublePendulumParams{}, 2);
  CHECK(twoLinks.derivative(values({0.0, 0.0, pi, pi}), values({0.0, 0.0})).cwiseAbs().maxCoeff() <
        1e-14);
  const CartDoublePendulum cdp;
  CHECK(cdp.derivative(values({0.3, 0.0, 0.0, 0.0, pi, pi}), values({0.0}))
            .cwiseAbs()
            .maxCoeff() < 1e-14);
  // Potential energy at rest: (m1/2 + m2) g l1 cos(theta1) + m2 g l2 cos(theta2) / 2.
  CHECK(twoLinks.energy(values({0.0, 0.0, 0.0, 0.0})) ==
        Approx((0.25 + 0.5) * 9.82 * 0.5 + 0.25 * 9.82 * 0.5));
  CHECK(cdp.energy(values({0.0, 0.0, 0.0, 0.0, pi, pi})) ==
        Approx(-(0.25 + 0.5) * 9.82 * 0.6 - 0.25 * 9.82 * 0.6));
}

TEST_CASE("Plant energy changes at the rate of the work of controls and friction",
          "[plant][dynamics][energy]") {
  // dE/dt = grad E . f(z, u) must equal the power of the generalised forces that are not
  // conservative: (u - b v) v for a cart, (u_i - b_i dtheta_i) dtheta_i for the joints.
  Rng rng(17);
  PendulumParams pp;
  pp.friction = 0.3;
  const Pendulum pendulum(pp);
  CartPoleParams cp;
  cp.friction = 0.4;
  const CartPole cartPole(cp);
  DoublePendulumParams dp;
  dp.friction1 = 0.2;
  dp.friction2 = 0.15;
  const DoublePendulum pendubot(dp, 1);
  const DoublePendulum twoLinks(dp, 2);
  const CartDoublePendulum cdp;
  struct Case {
    const Dynamics* plant;
    std::function<double(const Vec&, const Vec&)> power;
  };
  const std::vector<Case> cases = {
      {&pendulum, [&](const Vec& z, const Vec& u) { return (u(0) - pp.friction * z(0)) * z(0); }},
      {&cartPole, [&](const Vec& z, const Vec& u) { return (u(0) - cp.friction * z(1)) * z(1); }},
      {&pendubot,
       [&](const Vec& z, const Vec& u) {
         return (u(0) - dp.friction1 * z(0)) * z(0) - dp.friction2 * z(1) * z(1);
       }},
      {&twoLinks,
       [&](const Vec& z, const Vec& u) {
         return (u(0) - dp.friction1 * z(0)) * z(0) + (u(1) - dp.friction2 * z(1)) * z(1);
       }},
      {&cdp, [&](const Vec& z, const Vec& u) { return (u(0) - 0.1 * z(1)) * z(1); }}};
  for (const auto& c : cases) {
    for (int k = 0; k < 5; ++k) {
      const Vec z = rng.normalVector(c.plant->stateDim());
      const Vec u = 2.0 * rng.normalVector(c.plant->controlDim());
      const double rate = energyGradient(*c.plant, z).dot(c.plant->derivative(z, u));
      const double power = c.power(z, u);
      INFO("state dim " << z.size() << ", sample " << k << ": dE/dt " << rate << ", power "
                        << power);
      CHECK(std::abs(rate - power) <= 1e-6 * (1.0 + std::abs(power)));
    }
  }
}

TEST_CASE("Plants without friction and control conserve energy", "[plant][dynamics][energy]") {
  Rng rng(2024);
  for (const auto& [tag, plant] : frictionlessPlants()) {
    SimulatorSettings settings;
    settings.dt = 0.1;
    const Simulator simulator(plant, settings);
    const Vec zero = Vec::Zero(plant->controlDim());
    for (int k = 0; k < 3; ++k) {
      // Non-trivial starts: velocities of order 1, angles anywhere; an energy away from zero
      // keeps the relative drift meaningful.
      Vec z;
      do {
        z = rng.normalVector(plant->stateDim());
        for (const Index a : plant->angleStates()) z(a) = rng.uniform(-3.0, 3.0);
      } while (std::abs(plant->energy(z)) < 0.5);
      const double e0 = plant->energy(z);
      Vec applied = zero;
      double worst = 0.0;
      for (int t = 0; t < 20; ++t) {  // 2 s
        z = simulator.step(z, zero, applied);
        worst = std::max(worst, std::abs(plant->energy(z) - e0));
      }
      INFO(tag << " start " << k << ": E0 = " << e0 << ", largest drift " << worst);
      CHECK(worst / std::abs(e0) < 1e-9);
    }
  }
}

TEST_CASE("Plant parameters are validated", "[plant][dynamics][invalid]") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const auto requireRejected = [](const std::function<void()>& make, const std::string& field) {
    INFO(field);
    REQUIRE_THROWS_AS(make(), InvalidArgument);
    REQUIRE_THROWS_WITH(make(), Catch::Contains(field));
  };
  // Every positive parameter rejects 0, negative values and NaN; frictions reject negatives
  // and NaN but accept 0.
  for (const double bad : {0.0, -1.0, nan}) {
    requireRejected([&] { PendulumParams p; p.mass = bad; Pendulum x(p); }, "mass");
    requireRejected([&] { PendulumParams p; p.length = bad; Pendulum x(p); }, "length");
    requireRejected([&] { PendulumParams p; p.gravity = bad; Pendulum x(p); }, "gravity");
    requireRejected([&] { CartPoleParams p; p.cart_mass = bad; CartPole x(p); }, "cart_mass");
    requireRejected([&] { CartPoleParams p; p.pole_mass = bad; CartPole x(p); }, "pole_mass");
    requireRejected([&] { CartPoleParams p; p.pole_length = bad; CartPole x(p); }, "pole_length");
    requireRejected([&] { CartPoleParams p; p.gravity = bad; CartPole x(p); }, "gravity");
    requireRejected([&] { DoublePendulumParams p; p.link1_mass = bad; DoublePendulum x(p, 2); },
                    "link1_mass");
    requireRejected([&] { DoublePendulumParams p; p.link2_mass = bad; DoublePendulum x(p, 2); },
                    "link2_mass");
    requireRejected([&] { DoublePendulumParams p; p.link1_length = bad; DoublePendulum x(p, 1); },
                    "link1_length");
    requireRejected([&] { DoublePendulumParams p; p.link2_length = bad; DoublePendulum x(p, 1); },
                    "link2_length");
    requireRejected([&] { DoublePendulumParams p; p.gravity = bad; DoublePendulum x(p, 1); },
                    "gravity");
    requireRejected([&] { CartDoublePendulumParams p; p.cart_mass = bad; CartDoublePendulum x(p); },
                    "cart_mass");
    requireRejected([&] { CartDoublePendulumParams p; p.link1_mass = bad; CartDoublePendulum x(p); },
                    "link1_mass");
    requireRejected([&] { CartDoublePendulumParams p; p.link2_mass = bad; CartDoublePendulum x(p); },
                    "link2_mass");
    requireRejected(
        [&] { CartDoublePendulumParams p; p.link1_length = bad; CartDoublePendulum x(p); },
        "link1_length");
    requireRejected(
        [&] { CartDoublePendulumParams p; p.link2_length = bad; CartDoublePendulum x(p); },
        "link2_length");
    requireRejected([&] { CartDoublePendulumParams p; p.gravity = bad; CartDoublePendulum x(p); },
                    "gravity");
  }
  for (const double bad : {-0.1, nan}) {
    requireRejected([&] { PendulumParams p; p.friction = bad; Pendulum x(p); }, "friction");
    requireRejected([&] { CartPoleParams p; p.friction = bad; CartPole x(p); }, "friction");
    requireRejected([&] { DoublePendulumParams p; p.friction1 = bad; DoublePendulum x(p, 2); },
                    "friction1");
    requireRejected([&] { DoublePendulumParams p; p.friction2 = bad; DoublePendulum x(p, 2); },
                    "friction2");
    requireRejected([&] { CartDoublePendulumParams p; p.friction = bad; CartDoublePendulum x(p); },
                    "friction");
  }
  CHECK_NOTHROW(Pendulum(PendulumParams{1.0, 1.0, 0.0, 9.82}));
  requireRejected([] { DoublePendulum x(DoublePendulumParams{}, 0); }, "actuators");
  requireRejected([] { DoublePendulum x(DoublePendulumParams{}, 3); }, "actuators");
}

TEST_CASE("Plants reject states and controls of the wrong size", "[plant][dynamics][invalid]") {
  const CartPole cartPole;
  CHECK_THROWS_AS(cartPole.derivative(Vec::Zero(3), Vec::Zero(1)), InvalidArgument);
  CHECK_THROWS_AS(cartPole.derivative(Vec::Zero(4), Vec::Zero(2)), InvalidArgument);
  CHECK_THROWS_AS(cartPole.energy(Vec::Zero(5)), InvalidArgument);
  const DoublePendulum pendubot(DoublePendulumParams{}, 1);
  CHECK_THROWS_AS(pendubot.derivative(Vec::Zero(4), Vec::Zero(2)), InvalidArgument);
  const DoublePendulum twoLinks(DoublePendulumParams{}, 2);
  CHECK_THROWS_AS(twoLinks.derivative(Vec::Zero(4), Vec::Zero(1)), InvalidArgument);
}
