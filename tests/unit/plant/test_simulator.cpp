// Simulator: the original's simulate.m (ode45 at RelTol = AbsTol = 1e-12, zero-order hold) on the
// cart-pole and the pendulum, the three control holds against closed-form solutions of a
// double integrator, and argument and failure checks.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "pilco/core/error.hpp"
#include "pilco/plant/cart_pole.hpp"
#include "pilco/plant/pendulum.hpp"
#include "pilco/plant/simulator.hpp"
#include "support/reference.hpp"

using namespace pilco;
using namespace pilco::test;

namespace {

// Both solvers run at tolerance 1e-12; the reference itself differs from a fine RK4 solution by
// up to 1.5e-13.
constexpr double kSimRel = 1e-10;
constexpr double kSimAbs = 1e-11;

// k independent double integrators: z = [p_1..p_k, v_1..v_k], dp/dt = v, dv/dt = u. Exact
// solution for any control: v(T) = v0 + int_0^T u, p(T) = p0 + v0 T + int_0^T (T - s) u(s) ds.
class DoubleIntegrator final : public Dynamics {
 public:
  explicit DoubleIntegrator(Index k) : k_(k) {}
  [[nodiscard]] Index stateDim() const override { return 2 * k_; }
  [[nodiscard]] Index controlDim() const override { return k_; }
  [[nodiscard]] std::vector<std::string> stateNames() const override {
    std::vector<std::string> names;
    for (Index i = 0; i < k_; ++i) names.push_back(std::string("p").append(std::to_string(i)));
    for (Index i = 0; i < k_; ++i) names.push_back(std::string("v").append(std::to_string(i)));
    return names;
  }
  [[nodiscard]] std::vector<Index> angleStates() const override { return {}; }

 private:
  void doDerivative(const Eigen::Ref<const Vec>& z, const Eigen::Ref<const Vec>& u,
                    Eigen::Ref<Vec> dz) const override {
    dz.head(k_) = z.tail(k_);
    dz.tail(k_) = u;
  }
  Index k_;
};

// dz/dt = z^2 blows up at t = 1 / z0.
class BlowUp final : public Dynamics {
 public:
  [[nodiscard]] Index stateDim() const override { return 1; }
  [[nodiscard]] Index controlDim() const override { return 1; }
  [[nodiscard]] std::vector<std::string> stateNames() const override { return {"z"}; }
  [[nodiscard]] std::vector<Index> angleStates() const override { return {}; }

 private:
  void doDerivative(const Eigen::Ref<const Vec>& z, const Eigen::Ref<const Vec>&,
                    Eigen::Ref<Vec> dz) const override {
    dz(0) = z(0) * z(0);
  }
};

// dz/dt = 1 until z reaches 0.5, then NaN.
class GoesNaN final : public Dynamics {
 public:
  [[nodiscard]] Index stateDim() const override { return 1; }
  [[nodiscard]] Index controlDim() const override { return 1; }
  [[nodiscard]] std::vector<std::string> stateNames() const override { return {"z"}; }
  [[nodiscard]] std::vector<Index> angleStates() const override { return {}; }

 private:
  void doDerivative(const Eigen::Ref<const Vec>& z, const Eigen::Ref<const Vec>&,
                    Eigen::Ref<Vec> dz) const override {
    dz(0) = z(0) < 0.5 ? 1.0 : std::numeric_limits<double>::quiet_NaN();
  }
};

Vec values(std::initializer_list<double> v) {
  Vec out(static_cast<Index>(v.size()));
  Index i = 0;
  for (double x : v) out(i++) = x;
  return out;
}

Simulator makeSimulator(std::shared_ptr<const Dynamics> plant, ControlHold hold, double dt,
                        double tau = 0.0) {
  SimulatorSettings s;
  s.dt = dt;
  s.hold = hold;
  s.tau = tau;
  return Simulator(std::move(plant), s);
}

void checkAgainstSimulate(const std::string& file, std::shared_ptr<const Dynamics> plant) {
  const YAML::Node root = loadReference(file);
  REQUIRE(root["ode_options"]["RelTol"].as<double>() == 1e-12);
  REQUIRE(root["ode_options"]["AbsTol"].as<double>() == 1e-12);
  for (const auto& c : root["cases"]) {
    const std::string name = c["name"].as<std::string>();
    INFO(name);
    const auto& in = c["inputs"];
    REQUIRE(in["ctrl"].as<std::string>() == "zoh");
    REQUIRE(number(in["delay"]) == 0.0);
    SimulatorSettings settings;
    settings.dt = number(in["dt"]);
    settings.relTol = 1e-12;
    settings.absTol = 1e-12;
    const Simulator sim(plant, settings);
    REQUIRE(sim.settings().dt == 0.1);

    const Vec x0 = vector(in["x0"]);
    const Vec f = vector(in["f"]);
    Vec applied = Vec::Zero(f.size());
    const Vec next = sim.step(x0, f, applied);
    requireClose(next, matrix(c["outputs"]["next"]), kSimRel, kSimAbs, name + " next");
    requireClose(next, matrix(c["outputs"]["next_rk4_20000_steps"]), kSimRel, kSimAbs,
                 name + " next vs RK4");
    CHECK(applied == f);  // the zero-order hold ends at its set-point

    // Ten chained intervals with the recorded control sequence.
    const Mat controls = matrix(in["u_sequence"]);
    const Mat expected = matrix(c["outputs"]["trajectory_10_steps"]);
    REQUIRE(controls.cols() == 10);
    Mat trajectory(x0.size(), controls.cols() + 1);
    trajectory.col(0) = x0;
    for (Index t = 0; t < controls.cols(); ++t) {
      trajectory.col(t + 1) = sim.step(trajectory.col(t), controls.col(t), applied);
    }
    requireClose(trajectory, expected, kSimRel, kSimAbs, name + " trajectory");
  }
}

}  // namespace

TEST_CASE("Simulator matches the original simulate.m on the cart-pole",
          "[plant][simulator][reference]") {
  checkAgainstSimulate("base_simulate_cartPole.json", std::make_shared<CartPole>());
}

TEST_CASE("Simulator matches the original simulate.m on the pendulum",
          "[plant][simulator][reference]") {
  checkAgainstSimulate("base_simulate_pendulum.json", std::make_shared<Pendulum>());
}

TEST_CASE("Simulator holds match the closed-form double integrator", "[plant][simulator][hold]") {
  const auto plant = std::make_shared<DoubleIntegrator>(2);
  const double dt = 0.25;
  const Vec z0 = values({0.3, -1.2, 0.7, 2.1});
  const Vec a = values({1.5, -0.4});  // the control acting at the start
  const Vec f = values({-2.0, 3.0});  // the set-point
  const Vec p0 = z0.head(2), v0 = z0.tail(2);

  SECTION("zero-order hold") {
    const Simulator sim = makeSimulator(plant, ControlHold::ZeroOrder, dt);
    Vec applied = a;
    const Vec z = sim.step(z0, f, applied);
    Vec expected(4);
    expected << p0 + v0 * dt + f * dt * dt / 2.0, v0 + f * dt;
    requireClose(z, expected, 1e-10, 1e-10, "zoh");
    CHECK(applied == f);
  }
  SECTION("first-order hold") {
    // int_0^T u = f T + (a - f) tau / 2; int_0^T (T - s) u = f T^2 / 2 + (a - f)(T tau / 2 - tau^2 / 6).
    for (const double tau : {0.1, 0.25}) {
      INFO("tau " << tau);
      const Simulator sim = makeSimulator(plant, ControlHold::FirstOrder, dt, tau);
      Vec applied = a;
      const Vec z = sim.step(z0, f, applied);
      Vec expected(4);
      expected << p0 + v0 * dt + f * dt * dt / 2.0 + (a - f) * (dt * tau / 2.0 - tau * tau / 6.0),
          v0 + f * dt + (a - f) * tau / 2.0;
      requireClose(z, expected, 1e-10, 1e-10, "foh");
      CHECK(applied == f);
    }
    // tau = 0 means a rise time of dt.
    const Simulator full = makeSimulator(plant, ControlHold::FirstOrder, dt, 0.0);
    const Simulator explicitDt = makeSimulator(plant, ControlHold::FirstOrder, dt, dt);
    CHECK(full.settings().tau == dt);
    Vec a1 = a, a2 = a;
    CHECK(full.step(z0, f, a1) == explicitDt.step(z0, f, a2));
  }
  SECTION("first-order lag") {
    // u = f + (a - f) e^{-t/tau}: int_0^T u = f T + (a - f) tau (1 - e^{-T/tau}),
    // int_0^T (T - s) u = f T^2 / 2 + (a - f)(T tau - tau^2 (1 - e^{-T/tau})).
    for (const double tau : {0.05, 0.2, 1.0}) {
      INFO("tau " << tau);
      const Simulator sim = makeSimulator(plant, ControlHold::Lag, dt, tau);
      Vec applied = a;
      const Vec z = sim.step(z0, f, applied);
      const double decay = std::exp(-dt / tau);
      Vec expected(4);
      expected << p0 + v0 * dt + f * dt * dt / 2.0 + (a - f) * (dt * tau - tau * tau * (1.0 - decay)),
          v0 + f * dt + (a - f) * tau * (1.0 - decay);
      requireClose(z, expected, 1e-10, 1e-10, "lag");
      // The control acting at the end of the interval carries over.
      requireClose(applied, f + (a - f) * decay, 1e-15, 1e-15, "lag applied control");
    }
  }
}

TEST_CASE("Simulator holds agree when the control does not change", "[plant][simulator][hold]") {
  const auto plant = std::make_shared<CartPole>();
  const Vec z0 = values({0.1, -0.5, 1.3, 2.0});
  const Vec f = values({4.0});
  Vec a1 = f, a2 = f, a3 = f;
  const Vec zoh = makeSimulator(plant, ControlHold::ZeroOrder, 0.1).step(z0, f, a1);
  const Vec foh = makeSimulator(plant, ControlHold::FirstOrder, 0.1, 0.04).step(z0, f, a2);
  const Vec lag = makeSimulator(plant, ControlHold::Lag, 0.1, 0.3).step(z0, f, a3);
  requireClose(foh, zoh, 1e-11, 1e-11, "foh vs zoh");
  requireClose(lag, zoh, 1e-11, 1e-11, "lag vs zoh");
  CHECK(a3(0) == Approx(f(0)).epsilon(1e-15));
}

TEST_CASE("Simulator first-order hold tends to the zero-order hold as tau shrinks",
          "[plant][simulator][hold]") {
  const auto plant = std::make_shared<CartPole>();
  const Vec z0 = values({0.1, -0.5, 1.3, 2.0});
  const Vec f = values({4.0});
  const Vec a = values({-6.0});
  Vec ignored = a;
  const Vec zoh = makeSimulator(plant, ControlHold::ZeroOrder, 0.1).step(z0, f, ignored);
  std::vector<double> gaps;
  for (const double tau : {1e-2, 1e-3, 1e-4, 1e-6, 1e-9}) {
    Vec applied = a;
    gaps.push_back(
        (makeSimulator(plant, ControlHold::FirstOrder, 0.1, tau).step(z0, f, applied) - zoh)
            .cwiseAbs()
            .maxCoeff());
  }
  // The ramp loses (f - a) tau / 2 of impulse: the gap is first order in tau.
  for (std::size_t i = 1; i < gaps.size(); ++i) {
    INFO("gap " << i << ": " << gaps[i] << " after " << gaps[i - 1]);
    CHECK(gaps[i] < gaps[i - 1]);
  }
  CHECK(gaps[0] > 1e-3);
  CHECK(gaps[2] / gaps[1] == Approx(0.1).margin(0.01));
  CHECK(gaps[3] < 1e-5);
  CHECK(gaps.back() < 1e-8);
}

TEST_CASE("Simulator settings are validated", "[plant][simulator][invalid]") {
  const auto plant = std::make_shared<CartPole>();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const auto make = [&](SimulatorSettings s) { return Simulator(plant, s); };
  SimulatorSettings s;
  CHECK_NOTHROW(make(s));
  CHECK_THROWS_AS(Simulator(nullptr, s), InvalidArgument);
  for (const double bad : {0.0, -0.1, nan}) {
    SimulatorSettings d = s;
    d.dt = bad;
    CHECK_THROWS_WITH(make(d), Catch::Contains("dt"));
    SimulatorSettings r = s;
    r.relTol = bad;
    CHECK_THROWS_WITH(make(r), Catch::Contains("relTol"));
    SimulatorSettings t = s;
    t.absTol = bad;
    CHECK_THROWS_WITH(make(t), Catch::Contains("absTol"));
  }
  SimulatorSettings negativeTau = s;
  negativeTau.tau = -0.01;
  CHECK_THROWS_WITH(make(negativeTau), Catch::Contains("tau"));
  SimulatorSettings longRise = s;
  longRise.hold = ControlHold::FirstOrder;
  longRise.tau = 0.2;  // > dt
  CHECK_THROWS_WITH(make(longRise), Catch::Contains("tau"));
  SimulatorSettings longLag = s;
  longLag.hold = ControlHold::Lag;
  longLag.tau = 0.2;  // a lag may be slower than dt
  CHECK_NOTHROW(make(longLag));
}

TEST_CASE("Simulator checks its inputs", "[plant][simulator][invalid]") {
  const auto plant = std::make_shared<CartPole>();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const Simulator zoh = makeSimulator(plant, ControlHold::ZeroOrder, 0.1);
  const Simulator lag = makeSimulator(plant, ControlHold::Lag, 0.1, 0.05);
  const Vec z = values({0.0, 0.0, 0.0, 0.5});
  const Vec u = values({1.0});
  Vec applied = values({0.0});
  CHECK_THROWS_AS(zoh.step(values({0.0, 0.0, 0.0}), u, applied), InvalidArgument);
  CHECK_THROWS_AS(zoh.step(z, values({1.0, 2.0}), applied), InvalidArgument);
  CHECK_THROWS_AS(zoh.step(values({0.0, nan, 0.0, 0.5}), u, applied), InvalidArgument);
  CHECK_THROWS_AS(zoh.step(z, values({INFINITY}), applied), InvalidArgument);
  // The zero-order hold ignores the applied control; the lag starts from it.
  Vec none;
  CHECK_NOTHROW(zoh.step(z, u, none));
  CHECK(none == u);
  Vec wrong = values({0.0, 0.0});
  CHECK_THROWS_AS(lag.step(z, u, wrong), InvalidArgument);
  Vec bad = values({nan});
  CHECK_THROWS_AS(lag.step(z, u, bad), InvalidArgument);
}

TEST_CASE("Simulator reports a failed integration as a numerical error",
          "[plant][simulator][invalid]") {
  Vec applied = values({0.0});
  const Simulator blowUp = makeSimulator(std::make_shared<BlowUp>(), ControlHold::ZeroOrder, 0.1);
  CHECK_THROWS_AS(blowUp.step(values({100.0}), values({0.0}), applied), NumericalError);
  const Simulator nanPlant =
      makeSimulator(std::make_shared<GoesNaN>(), ControlHold::ZeroOrder, 1.0);
  CHECK_THROWS_AS(nanPlant.step(values({0.0}), values({0.0}), applied), NumericalError);
  // The same plants are fine where the solution exists.
  const Vec z = blowUp.step(values({1.0}), values({0.0}), applied);
  CHECK(z(0) == Approx(1.0 / (1.0 - 0.1)).epsilon(1e-10));
}
