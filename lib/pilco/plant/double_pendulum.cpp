#include "pilco/plant/double_pendulum.hpp"

#include <cmath>
#include <memory>
#include <sstream>

#include "pilco/core/error.hpp"

namespace pilco {

std::span<const PhysicalParameter<DoublePendulumParams>> doublePendulumParameters() {
  static const PhysicalParameter<DoublePendulumParams> table[] = {
      {"link1_mass", &DoublePendulumParams::link1_mass, "inner link mass [kg]", ParameterBound::Positive},
      {"link2_mass", &DoublePendulumParams::link2_mass, "outer link mass [kg]", ParameterBound::Positive},
      {"link1_length", &DoublePendulumParams::link1_length, "inner link length [m]", ParameterBound::Positive},
      {"link2_length", &DoublePendulumParams::link2_length, "outer link length [m]", ParameterBound::Positive},
      {"friction1", &DoublePendulumParams::friction1, "viscous friction at the shoulder [N m s]", ParameterBound::NonNegative},
      {"friction2", &DoublePendulumParams::friction2, "viscous friction at the elbow [N m s]", ParameterBound::NonNegative},
      {"gravity", &DoublePendulumParams::gravity, "acceleration of gravity [m/s^2]", ParameterBound::Positive}};
  return table;
}

PhysicalPlantType<DoublePendulumParams> pendubotType() {
  return {"pendubot",
          "double pendulum with a torque at the shoulder only; state dtheta1, dtheta2, theta1, "
          "theta2 (from upright)",
          doublePendulumParameters(),
          [](const DoublePendulumParams& p, const std::string&) -> std::shared_ptr<const Dynamics> {
            return std::make_shared<DoublePendulum>(p, 1);
          }};
}

PhysicalPlantType<DoublePendulumParams> doublePendulumType() {
  return {"double_pendulum",
          "double pendulum with torques at the shoulder and the elbow; state dtheta1, dtheta2, "
          "theta1, theta2 (from upright)",
          doublePendulumParameters(),
          [](const DoublePendulumParams& p, const std::string&) -> std::shared_ptr<const Dynamics> {
            return std::make_shared<DoublePendulum>(p, 2);
          }};
}

DoublePendulum::DoublePendulum(DoublePendulumParams params, int actuators)
    : params_(params), actuators_(actuators) {
  checkPhysicalParameters<DoublePendulumParams>(params_, doublePendulumParameters(), "DoublePendulumParams: ");
  if (actuators_ != 1 && actuators_ != 2) {
    throw InvalidArgument("DoublePendulum: actuators must be 1 (pendubot) or 2, got " +
                          std::to_string(actuators_));
  }
}

Eigen::Matrix2d DoublePendulum::massMatrix(double theta1, double theta2) const {
  const auto& p = params_;
  const double l1 = p.link1_length, l2 = p.link2_length;
  const double coupling = 0.5 * p.link2_mass * l1 * l2 * std::cos(theta1 - theta2);
  // l^2 (m / 4) + m l^2 / 12 = m l^2 / 3 for a rod about its end.
  Eigen::Matrix2d h;
  h << l1 * l1 * (p.link1_mass / 3.0 + p.link2_mass), coupling,
       coupling, p.link2_mass * l2 * l2 / 3.0;
  return h;
}

void DoublePendulum::doDerivative(const Eigen::Ref<const Vec>& z, const Eigen::Ref<const Vec>& u,
                                  Eigen::Ref<Vec> dz) const {
  const auto& p = params_;
  const double l1 = p.link1_length, l2 = p.link2_length, g = p.gravity;
  const double dtheta1 = z(0), dtheta2 = z(1), theta1 = z(2), theta2 = z(3);
  const double sinDiff = std::sin(theta1 - theta2);
  const double u2 = actuators_ == 2 ? u(1) : 0.0;
  const Eigen::Vector2d tau(
      (0.5 * p.link1_mass + p.link2_mass) * g * l1 * std::sin(theta1) -
          0.5 * p.link2_mass * l1 * l2 * dtheta2 * dtheta2 * sinDiff + u(0) - p.friction1 * dtheta1,
      0.5 * p.link2_mass * l2 * (l1 * dtheta1 * dtheta1 * sinDiff + g * std::sin(theta2)) + u2 -
          p.friction2 * dtheta2);
  const Eigen::Vector2d ddq = massMatrix(theta1, theta2).llt().solve(tau);
  dz(0) = ddq(0);
  dz(1) = ddq(1);
  dz(2) = dtheta1;
  dz(3) = dtheta2;
}

double DoublePendulum::doEnergy(const Eigen::Ref<const Vec>& z) const {
  const auto& p = params_;
  const Eigen::Vector2d dq(z(0), z(1));
  const double kinetic = 0.5 * dq.dot(massMatrix(z(2), z(3)) * dq);
  const double potential =
      (0.5 * p.link1_mass + p.link2_mass) * p.gravity * p.link1_length * std::cos(z(2)) +
      0.5 * p.link2_mass * p.gravity * p.link2_length * std::cos(z(3));
  return kinetic + potential;
}

}  // namespace pilco
