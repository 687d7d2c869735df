// Unicycle: reference vectors of the original dynamics_unicycle, conservation of energy,
// the motors' power, the augmented variables of augment_unicycle, argument checks.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <numbers>
#include <string>
#include <vector>

#include "pilco/core/error.hpp"
#include "pilco/plant/unicycle.hpp"
#include "support/reference.hpp"

using namespace pilco;
using namespace pilco::test;

namespace {

constexpr double kRel = 1e-10;
constexpr double kAbs = 1e-10;

Vec state(std::initializer_list<double> values) {
  Vec z(static_cast<Index>(values.size()));
  Index i = 0;
  for (double v : values) z(i++) = v;
  return z;
}

// Classical fourth-order Runge-Kutta with a fixed step and constant controls.
Vec rk4(const Dynamics& f, Vec z, const Vec& u, double duration, int steps) {
  const double h = duration / steps;
  for (int n = 0; n < steps; ++n) {
    const Vec k1 = f.derivative(z, u);
    const Vec k2 = f.derivative(Vec(z + 0.5 * h * k1), u);
    const Vec k3 = f.derivative(Vec(z + 0.5 * h * k2), u);
    const Vec k4 = f.derivative(Vec(z + h * k3), u);
    z += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  }
  return z;
}

// Non-trivial states: leaning and pitched, rolling, turning, with the turntable spinning.
std::vector<Vec> sampleStates() {
  return {
      //     dth   dphi  dpsiw dpsif dpsit  x     y    theta  phi   psiw  psif  psit
      state({0.3, -0.4, 2.0, -0.5, 1.5, 0.2, -0.1, 0.15, 0.7, 0.3, -0.2, 0.4}),
      state({-0.2, 1.0, 8.0, 0.3, -3.0, -1.0, 2.0, -0.3, -2.0, 1.0, 0.1, -0.5}),
      state({0.1, 0.2, -1.0, 0.8, 5.0, 0.0, 0.0, 0.05, 3.0, 0.0, 0.3, 1.0}),
  };
}

}  // namespace

TEST_CASE("Unicycle (original model) matches the original dynamics_unicycle",
          "[plant][unicycle][reference]") {
  const Unicycle plant({}, UnicycleModel::Original);
  for (const auto& c : referenceCases("scenario_unicycle_dynamics.json")) {
    const std::string name = c["name"].as<std::string>();
    const Vec z = vector(c["inputs"]["z"]);
    const Vec u = vector(c["inputs"]["u"]);  // [ut, uw]
    const Vec expected = vector(c["outputs"]["dz"]);
    INFO(name);
    requireClose(plant.derivative(z, u), expected, kRel, kAbs, name + " dz");
  }
}

TEST_CASE("Unicycle models differ only in the frame's axial inertia term", "[plant][unicycle]") {
  // The original's equations use C_w where the physical ones use C_f: with C_f = C_w the
  // two coincide, with table 5.2's constants they differ visibly at the reference states.
  UnicycleParams same;
  same.frame_inertia_k = same.wheel_inertia_spin;
  const Unicycle physicalSame(same, UnicycleModel::Physical);
  const Unicycle originalSame(same, UnicycleModel::Original);
  const Unicycle physical;
  double largestGap = 0.0;
  for (const auto& c : referenceCases("scenario_unicycle_dynamics.json")) {
    const Vec z = vector(c["inputs"]["z"]);
    const Vec u = vector(c["inputs"]["u"]);
    requireClose(physicalSame.derivative(z, u), originalSame.derivative(z, u), 1e-12, 1e-12,
                 "C_f = C_w");
    const Vec expected = vector(c["outputs"]["dz"]);
    largestGap = std::max(largestGap, (physical.derivative(z, u) - expected).cwiseAbs().maxCoeff());
  }
  CHECK(largestGap > 1.0);
  CHECK(physical.model() == UnicycleModel::Physical);
  CHECK(Unicycle().model() == UnicycleModel::Physical);
  CHECK_FALSE(Unicycle({}, UnicycleModel::Original).hasEnergy());
  CHECK_THROWS_AS(Unicycle({}, UnicycleModel::Original).energy(Vec(Vec::Zero(12))),
                  InvalidArgument);
}

TEST_CASE("Unicycle describes its state", "[plant][unicycle]") {
  const Unicycle plant;
  CHECK(plant.stateDim() == 12);
  CHECK(plant.controlDim() == 2);
  CHECK(plant.stateNames() ==
        std::vector<std::string>{"dtheta", "dphi", "dpsiw", "dpsif", "dpsit", "x", "y", "theta",
                                 "phi", "psiw", "psif", "psit"});
  CHECK(plant.angleStates().empty());
  CHECK(plant.augmentedNames() == std::vector<std::string>{"dx", "dy", "dxc", "dyc", "xc", "yc"});
  CHECK(plant.hasEnergy());
  CHECK(plant.params().gravity == 9.82);
  CHECK(plant.params().wheel_radius == 0.225);
}

TEST_CASE("Unicycle kinematic rows are the rolling contact and the rates",
          "[plant][unicycle]") {
  const Unicycle plant;
  const Vec u = state({1.5, -4.0});
  for (const Vec& z : sampleStates()) {
    const Vec dz = plant.derivative(z, u);
    CHECK(dz(5) == Approx(0.225 * z(2) * std::cos(z(8))).epsilon(1e-14));
    CHECK(dz(6) == Approx(0.225 * z(2) * std::sin(z(8))).epsilon(1e-14));
    CHECK((dz.segment(7, 5) - z.head(5)).cwiseAbs().maxCoeff() == 0.0);
  }
}

TEST_CASE("Unicycle dynamics do not depend on position, heading offset or wheel angles",
          "[plant][unicycle]") {
  // The floor is homogeneous: x, y, psiw and psit leave the accelerations unchanged.
  const Unicycle plant;
  const Vec u = state({-2.0, 7.0});
  const Vec z = sampleStates()[0];
  Vec moved = z;
  moved(5) += 3.0;
  moved(6) -= 1.0;
  moved(9) += 2.0;
  moved(11) -= 0.7;
  requireClose(plant.derivative(moved, u).head(5), plant.derivative(z, u).head(5), 1e-12, 1e-12,
               "translated accelerations");
}

TEST_CASE("Unicycle conserves energy without torques", "[plant][unicycle][energy]") {
  const Unicycle plant;
  const Vec u = Vec::Zero(2);
  for (const Vec& z0 : sampleStates()) {
    const double e0 = plant.energy(z0);
    // 1 s in steps of 0.2 ms, checking the drift after every 0.1 s.
    Vec z = z0;
    for (int segment = 0; segment < 10; ++segment) {
      z = rk4(plant, z, u, 0.1, 500);
      INFO("start " << z0.transpose() << ", t = " << 0.1 * (segment + 1));
      // Away from the coordinate singularity of a flat wheel.
      REQUIRE(std::abs(std::cos(z(7))) > 0.2);
      CHECK(std::abs(plant.energy(z) - e0) <= 1e-8 * std::abs(e0));
    }
    // The motion is not trivial: potential and kinetic energy were exchanged.
    CHECK((z - z0).head(5).norm() > 0.1);
  }
}

TEST_CASE("Unicycle original model does not conserve energy", "[plant][unicycle][energy]") {
  // The same energy function (the models share it) drifts under the original's equations:
  // the conservation check above can fail, and the original's C_w slip is a real defect.
  const Unicycle physical;
  const Unicycle original({}, UnicycleModel::Original);
  const Vec z0 = sampleStates()[0];
  const Vec z = rk4(original, z0, Vec::Zero(2), 1.0, 5000);
  const double e0 = physical.energy(z0);
  CHECK(std::abs(physical.energy(z) - e0) > 1e-4 * std::abs(e0));
}

TEST_CASE("Unicycle energy changes at the motors' power", "[plant][unicycle][energy]") {
  // dE/dt = uw (dpsiw - dpsif) + ut dpsit: the wheel motor drives the wheel against the
  // frame, the turntable motor the turntable against the frame. This pins the control order
  // and signs independently of the reference vectors.
  const Unicycle plant;
  const std::vector<Vec> controls{state({3.0, 0.0}), state({0.0, -20.0}), state({-6.0, 35.0})};
  for (const Vec& z : sampleStates()) {
    for (const Vec& u : controls) {
      const Vec dz = plant.derivative(z, u);
      const double h = 1e-5;
      const double rate =
          (plant.energy(Vec(z + h * dz)) - plant.energy(Vec(z - h * dz))) / (2.0 * h);
      const double power = u(1) * (z(2) - z(3)) + u(0) * z(4);
      INFO("z " << z.transpose() << ", u " << u.transpose());
      CHECK(rate == Approx(power).margin(1e-5 * (1.0 + std::abs(power))));
    }
  }
}

TEST_CASE("Unicycle energy at rest upright is the potential energy", "[plant][unicycle]") {
  const Unicycle plant;
  const UnicycleParams& p = plant.params();
  Vec z = Vec::Zero(12);
  z(8) = 1.3;  // any heading
  const double height = p.wheel_mass * p.wheel_radius +
                        p.frame_mass * (p.wheel_radius + p.frame_com_to_wheel) +
                        p.turntable_mass * (p.wheel_radius + p.frame_com_to_wheel +
                                            p.turntable_to_frame_com);
  CHECK(plant.energy(z) == Approx(p.gravity * height).epsilon(1e-14));
  // Upright and at rest is an equilibrium.
  CHECK(plant.derivative(z, Vec::Zero(2)).cwiseAbs().maxCoeff() <= 1e-12);
  // Rolling straight ahead upright: kinetic energy of translation and wheel spin only.
  z(2) = 4.0;
  const double v = p.wheel_radius * 4.0;
  const double mass = p.wheel_mass + p.frame_mass + p.turntable_mass;
  CHECK(plant.energy(z) ==
        Approx(p.gravity * height + 0.5 * mass * v * v + 0.5 * p.wheel_inertia_spin * 16.0)
            .epsilon(1e-14));
}

TEST_CASE("Unicycle augments as augment_unicycle", "[plant][unicycle][augment]") {
  const Unicycle plant;
  const Vec u = state({0.5, 2.0});
  for (const Vec& z : sampleStates()) {
    const Vec a = plant.augment(z);
    REQUIRE(a.size() == 6);
    const Vec dz = plant.derivative(z, u);
    const double c = std::cos(z(8)), s = std::sin(z(8));
    // dx, dy: the global velocity of the contact point.
    CHECK(a(0) == Approx(dz(5)).epsilon(1e-14));
    CHECK(a(1) == Approx(dz(6)).epsilon(1e-14));
    // xc, yc: the global origin seen from the contact point, along the heading and its left.
    CHECK(c * a(4) - s * a(5) == Approx(-z(5)).margin(1e-14));
    CHECK(s * a(4) + c * a(5) == Approx(-z(6)).margin(1e-14));
    // dxc, dyc: the rates of change of xc, yc along the motion.
    const double h = 1e-6;
    const Vec ahead = plant.augment(Vec(z + h * dz));
    const Vec behind = plant.augment(Vec(z - h * dz));
    CHECK(a(2) == Approx((ahead(4) - behind(4)) / (2.0 * h)).margin(1e-8));
    CHECK(a(3) == Approx((ahead(5) - behind(5)) / (2.0 * h)).margin(1e-8));
  }
  // A worked value: at (x, y) = (1, 2), heading pi/2, the origin is 2 behind and 1 to the right.
  Vec z = Vec::Zero(12);
  z(5) = 1.0;
  z(6) = 2.0;
  z(8) = std::numbers::pi / 2;
  const Vec a = plant.augment(z);
  CHECK(a(4) == Approx(-2.0).margin(1e-15));
  CHECK(a(5) == Approx(1.0).margin(1e-15));
}

TEST_CASE("Unicycle rejects wrong sizes", "[plant][unicycle][invalid]") {
  const Unicycle plant;
  const Vec z = sampleStates()[0];
  const Vec u = Vec::Zero(2);
  CHECK_THROWS_AS(plant.derivative(Vec(Vec::Zero(11)), u), InvalidArgument);
  CHECK_THROWS_AS(plant.derivative(Vec(Vec::Zero(13)), u), InvalidArgument);
  CHECK_THROWS_AS(plant.derivative(z, Vec(Vec::Zero(1))), InvalidArgument);
  CHECK_THROWS_AS(plant.derivative(z, Vec(Vec::Zero(3))), InvalidArgument);
  Vec dz(10);
  CHECK_THROWS_AS(plant.derivative(z, u, dz), InvalidArgument);
  CHECK_THROWS_AS(plant.energy(Vec(Vec::Zero(5))), InvalidArgument);
  CHECK_THROWS_AS(plant.augment(Vec(Vec::Zero(18))), InvalidArgument);
}

TEST_CASE("Unicycle rejects invalid parameters", "[plant][unicycle][invalid]") {
  struct Field {
    double UnicycleParams::*member;
    const char* name;
  };
  const std::vector<Field> fields{
      {&UnicycleParams::wheel_mass, "wheel_mass"},
      {&UnicycleParams::wheel_radius, "wheel_radius"},
      {&UnicycleParams::wheel_inertia_axial, "wheel_inertia_axial"},
      {&UnicycleParams::wheel_inertia_spin, "wheel_inertia_spin"},
      {&UnicycleParams::frame_mass, "frame_mass"},
      {&UnicycleParams::frame_com_to_wheel, "frame_com_to_wheel"},
      {&UnicycleParams::frame_inertia_i, "frame_inertia_i"},
      {&UnicycleParams::frame_inertia_j, "frame_inertia_j"},
      {&UnicycleParams::frame_inertia_k, "frame_inertia_k"},
      {&UnicycleParams::turntable_mass, "turntable_mass"},
      {&UnicycleParams::turntable_to_frame_com, "turntable_to_frame_com"},
      {&UnicycleParams::turntable_inertia_axial, "turntable_inertia_axial"},
      {&UnicycleParams::turntable_inertia_spin, "turntable_inertia_spin"},
      {&UnicycleParams::gravity, "gravity"},
  };
  for (const auto& f : fields) {
    for (double bad : {0.0, -1.0, std::nan("")}) {
      UnicycleParams p;
      p.*f.member = bad;
      INFO(f.name << " = " << bad);
      CHECK_THROWS_WITH(Unicycle(p), Catch::Contains(f.name));
      CHECK_THROWS_AS(Unicycle(p), InvalidArgument);
    }
  }
  CHECK_NOTHROW(Unicycle(UnicycleParams{}));
}
