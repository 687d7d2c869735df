#include "pilco/plant/pendulum.hpp"

#include <cmath>
#include <memory>
#include <sstream>

#include "pilco/core/error.hpp"

namespace pilco {

std::span<const PhysicalParameter<PendulumParams>> pendulumParameters() {
  static const PhysicalParameter<PendulumParams> table[] = {
      {"mass", &PendulumParams::mass, "pendulum mass m [kg]", ParameterBound::Positive},
      {"length", &PendulumParams::length, "pendulum length l [m]", ParameterBound::Positive},
      {"friction", &PendulumParams::friction, "viscous friction b at the joint [N m s]", ParameterBound::NonNegative},
      {"gravity", &PendulumParams::gravity, "acceleration of gravity g [m/s^2]", ParameterBound::Positive}};
  return table;
}

PhysicalPlantType<PendulumParams> pendulumType() {
  return {"pendulum", "pendulum driven by a torque at its joint; state dtheta, theta (from hanging down)",
          pendulumParameters(), [](const PendulumParams& p, const std::string&) -> std::shared_ptr<const Dynamics> {
            return std::make_shared<Pendulum>(p);
          }};
}

Pendulum::Pendulum(PendulumParams params) : params_(params) {
  checkPhysicalParameters<PendulumParams>(params_, pendulumParameters(), "PendulumParams: ");
  inertia_ = params_.mass * params_.length * params_.length / 3.0;
}

void Pendulum::doDerivative(const Eigen::Ref<const Vec>& z, const Eigen::Ref<const Vec>& u,
                            Eigen::Ref<Vec> dz) const {
  const auto& p = params_;
  const double torque =
      u(0) - p.friction * z(0) - 0.5 * p.mass * p.gravity * p.length * std::sin(z(1));
  dz(0) = torque / inertia_;
  dz(1) = z(0);
}

double Pendulum::doEnergy(const Eigen::Ref<const Vec>& z) const {
  const auto& p = params_;
  return 0.5 * inertia_ * z(0) * z(0) - 0.5 * p.mass * p.gravity * p.length * std::cos(z(1));
}

}  // namespace pilco
