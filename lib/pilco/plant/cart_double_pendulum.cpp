#include "pilco/plant/cart_double_pendulum.hpp"

#include <cmath>
#include <memory>
#include <sstream>

#include "pilco/core/error.hpp"

namespace pilco {

std::span<const PhysicalParameter<CartDoublePendulumParams>> cartDoublePendulumParameters() {
  static const PhysicalParameter<CartDoublePendulumParams> table[] = {
      {"cart_mass", &CartDoublePendulumParams::cart_mass, "cart mass [kg]", ParameterBound::Positive},
      {"link1_mass", &CartDoublePendulumParams::link1_mass, "inner link mass [kg]", ParameterBound::Positive},
      {"link2_mass", &CartDoublePendulumParams::link2_mass, "outer link mass [kg]", ParameterBound::Positive},
      {"link1_length", &CartDoublePendulumParams::link1_length, "inner link length [m]", ParameterBound::Positive},
      {"link2_length", &CartDoublePendulumParams::link2_length, "outer link length [m]", ParameterBound::Positive},
      {"friction", &CartDoublePendulumParams::friction, "viscous friction between cart and track [N s/m]", ParameterBound::NonNegative},
      {"gravity", &CartDoublePendulumParams::gravity, "acceleration of gravity [m/s^2]", ParameterBound::Positive}};
  return table;
}

PhysicalPlantType<CartDoublePendulumParams> cartDoublePendulumType() {
  return {"cart_double_pendulum",
          "cart pushed by a force, carrying a double pendulum; state x, v, dtheta1, dtheta2, "
          "theta1, theta2 (from upright)",
          cartDoublePendulumParameters(),
          [](const CartDoublePendulumParams& p, const std::string&) -> std::shared_ptr<const Dynamics> {
            return std::make_shared<CartDoublePendulum>(p);
          }};
}

CartDoublePendulum::CartDoublePendulum(CartDoublePendulumParams params) : params_(params) {
  checkPhysicalParameters<CartDoublePendulumParams>(params_, cartDoublePendulumParameters(), "CartDoublePendulumParams: ");
}

Eigen::Matrix3d CartDoublePendulum::massMatrix(double theta1, double theta2) const {
  const auto& p = params_;
  const double m1 = p.link1_mass, m2 = p.link2_mass, l1 = p.link1_length, l2 = p.link2_length;
  const double h01 = -(0.5 * m1 + m2) * l1 * std::cos(theta1);
  const double h02 = -0.5 * m2 * l2 * std::cos(theta2);
  const double h12 = 0.5 * m2 * l1 * l2 * std::cos(theta1 - theta2);
  Eigen::Matrix3d h;
  h << p.cart_mass + m1 + m2, h01, h02,
       h01, (m1 / 3.0 + m2) * l1 * l1, h12,
       h02, h12, m2 * l2 * l2 / 3.0;
  return h;
}

void CartDoublePendulum::doDerivative(const Eigen::Ref<const Vec>& z,
                                      const Eigen::Ref<const Vec>& u, Eigen::Ref<Vec> dz) const {
  const auto& p = params_;
  const double m1 = p.link1_mass, m2 = p.link2_mass, l1 = p.link1_length, l2 = p.link2_length;
  const double g = p.gravity;
  const double v = z(1), dtheta1 = z(2), dtheta2 = z(3), theta1 = z(4), theta2 = z(5);
  const double s1 = std::sin(theta1), s2 = std::sin(theta2), s12 = std::sin(theta1 - theta2);
  const double w1 = dtheta1 * dtheta1, w2 = dtheta2 * dtheta2;
  const double link1 = (0.5 * m1 + m2) * l1;  // first moment of the links about the pivot
  const Eigen::Vector3d tau(u(0) - p.friction * v - link1 * w1 * s1 - 0.5 * m2 * l2 * w2 * s2,
                            link1 * g * s1 - 0.5 * m2 * l1 * l2 * w2 * s12,
                            0.5 * m2 * l2 * (g * s2 + l1 * w1 * s12));
  const Eigen::Vector3d ddq = massMatrix(theta1, theta2).llt().solve(tau);
  dz(0) = v;
  dz(1) = ddq(0);
  dz(2) = ddq(1);
  dz(3) = ddq(2);
  dz(4) = dtheta1;
  dz(5) = dtheta2;
}

double CartDoublePendulum::doEnergy(const Eigen::Ref<const Vec>& z) const {
  const auto& p = params_;
  const Eigen::Vector3d dq(z(1), z(2), z(3));
  const double kinetic = 0.5 * dq.dot(massMatrix(z(4), z(5)) * dq);
  const double potential =
      (0.5 * p.link1_mass + p.link2_mass) * p.gravity * p.link1_length * std::cos(z(4)) +
      0.5 * p.link2_mass * p.gravity * p.link2_length * std::cos(z(5));
  return kinetic + potential;
}

}  // namespace pilco
