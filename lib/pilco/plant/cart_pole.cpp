#include "pilco/plant/cart_pole.hpp"

#include <cmath>
#include <sstream>

#include "pilco/core/error.hpp"
#include "pilco/plant/internal/parameter_checks.hpp"

namespace pilco {
namespace {

constexpr const char* kParams = "CartPoleParams";
void requirePositive(const char* name, double value) { requirePositiveParameter(kParams, name, value); }
void requireNonNegative(const char* name, double value) { requireNonNegativeParameter(kParams, name, value); }

}  // namespace

CartPole::CartPole(CartPoleParams params) : params_(params) {
  requirePositive("cart_mass", params_.cart_mass);
  requirePositive("pole_mass", params_.pole_mass);
  requirePositive("pole_length", params_.pole_length);
  requireNonNegative("friction", params_.friction);
  requirePositive("gravity", params_.gravity);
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
