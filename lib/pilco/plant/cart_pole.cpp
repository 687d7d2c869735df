#include "pilco/plant/cart_pole.hpp"

#include <cmath>
#include <memory>
#include <sstream>

#include "pilco/core/error.hpp"

namespace pilco {

std::span<const PhysicalParameter<CartPoleParams>> cartPoleParameters() {
  static const PhysicalParameter<CartPoleParams> table[] = {
      {"cart_mass", &CartPoleParams::cart_mass, "cart mass [kg]", ParameterBound::Positive},
      {"pole_mass", &CartPoleParams::pole_mass, "pole mass [kg]", ParameterBound::Positive},
      {"pole_length", &CartPoleParams::pole_length, "pole length [m]", ParameterBound::Positive},
      {"friction", &CartPoleParams::friction, "viscous friction between cart and track [N s/m]", ParameterBound::NonNegative},
      {"gravity", &CartPoleParams::gravity, "acceleration of gravity [m/s^2]", ParameterBound::Positive}};
  return table;
}

PhysicalPlantType<CartPoleParams> cartPoleType() {
  return {"cart_pole",
          "cart on a track pushed by a force, with a freely swinging pole; state x, v, dtheta, "
          "theta (from hanging down)",
          cartPoleParameters(), [](const CartPoleParams& p, const std::string&) -> std::shared_ptr<const Dynamics> {
            return std::make_shared<CartPole>(p);
          }};
}

CartPole::CartPole(CartPoleParams params) : params_(params) {
  checkPhysicalParameters<CartPoleParams>(params_, cartPoleParameters(), "CartPoleParams: ");
}

Eigen::Matrix2d CartPole::massMatrix(double theta) const {
  const auto& p = params_;
  const double coupling = 0.5 * p.pole_mass * p.pole_length * std::cos(theta);
  Eigen::Matrix2d h;
  h << p.cart_mass + p.pole_mass, coupling,
       coupling, p.pole_mass * p.pole_length * p.pole_length / 3.0;
  return h;
}

void CartPole::doDerivative(const Eigen::Ref<const Vec>& z, const Eigen::Ref<const Vec>& u,
                            Eigen::Ref<Vec> dz) const {
  const auto& p = params_;
  const double v = z(1), dtheta = z(2), theta = z(3);
  const double half = 0.5 * p.pole_mass * p.pole_length;
  const double s = std::sin(theta);
  const Eigen::Vector2d tau(u(0) - p.friction * v + half * dtheta * dtheta * s,
                            -half * p.gravity * s);
  const Eigen::Vector2d ddq = massMatrix(theta).llt().solve(tau);
  dz(0) = v;
  dz(1) = ddq(0);
  dz(2) = ddq(1);
  dz(3) = dtheta;
}

double CartPole::doEnergy(const Eigen::Ref<const Vec>& z) const {
  const auto& p = params_;
  const Eigen::Vector2d dq(z(1), z(2));
  const double kinetic = 0.5 * dq.dot(massMatrix(z(3)) * dq);
  return kinetic - 0.5 * p.pole_mass * p.gravity * p.pole_length * std::cos(z(3));
}

}  // namespace pilco
