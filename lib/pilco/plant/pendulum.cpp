#include "pilco/plant/pendulum.hpp"

#include <cmath>
#include <sstream>

#include "pilco/core/error.hpp"
#include "pilco/plant/internal/parameter_checks.hpp"

namespace pilco {
namespace {

constexpr const char* kParams = "PendulumParams";
void requirePositive(const char* name, double value) { requirePositiveParameter(kParams, name, value); }
void requireNonNegative(const char* name, double value) { requireNonNegativeParameter(kParams, name, value); }

}  // namespace

Pendulum::Pendulum(PendulumParams params) : params_(params) {
  requirePositive("mass", params_.mass);
  requirePositive("length", params_.length);
  requireNonNegative("friction", params_.friction);
  requirePositive("gravity", params_.gravity);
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
