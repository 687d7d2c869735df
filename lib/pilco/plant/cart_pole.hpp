#pragma once
// The cart-pole plant (seed, section 5.4; the original's dynamics_cp.m).
//
// A cart of mass M runs on a horizontal track, pushed by the force u against viscous friction
// b; a rod of mass m and length l swings freely about a pivot on the cart, theta measured
// anti-clockwise from hanging down. With q = [x, theta] the Lagrangian
//
//   L = (M + m) v^2 / 2 + m l^2 dtheta^2 / 6 + m l (v dtheta + g) cos(theta) / 2
//
// gives the equations of motion H(q) ddq = tau(q, dq, u) with the symmetric positive-definite
// mass matrix and the generalised forces
//
//   H = [ M + m                  m l cos(theta) / 2 ]      tau = [ u - b v + m l dtheta^2 sin(theta) / 2 ]
//       [ m l cos(theta) / 2     m l^2 / 3          ],           [ -m g l sin(theta) / 2                 ].
//
// With the state z = [x, v, dtheta, theta]: dz/dt = [v, ddx, ddtheta, dtheta].
//
// Mechanical energy: E = dq' H dq / 2 - m g l cos(theta) / 2. It is what the original's
// dynamics_cp(t, z) (its two-argument branch) returns.
#include <span>
#include <string>
#include <vector>

#include "pilco/plant/dynamics.hpp"
#include "pilco/plant/physical_parameters.hpp"

namespace pilco {

/// Defaults: the values of the original cart-pole scenario.
struct CartPoleParams {
  double cart_mass = 0.5;    ///< M [kg], > 0
  double pole_mass = 0.5;    ///< m [kg], > 0
  double pole_length = 0.5;  ///< l [m], > 0
  double friction = 0.1;     ///< b [N s / m] between cart and track, >= 0
  double gravity = 9.82;     ///< g [m / s^2], > 0
};

/// The parameters' names, meanings and bounds, declared once: the constructor checks them and
/// the scenario registry makes the plant block of them.
std::span<const PhysicalParameter<CartPoleParams>> cartPoleParameters();
/// The plant type `cart_pole` of scenario files.
PhysicalPlantType<CartPoleParams> cartPoleType();

class CartPole final : public Dynamics {
 public:
  /// Throws InvalidArgument naming the offending parameter.
  explicit CartPole(CartPoleParams params = {});

  [[nodiscard]] const CartPoleParams& params() const { return params_; }

  [[nodiscard]] Index stateDim() const override { return 4; }
  [[nodiscard]] Index controlDim() const override { return 1; }
  [[nodiscard]] std::vector<std::string> stateNames() const override {
    return {"x", "v", "dtheta", "theta"};
  }
  [[nodiscard]] std::vector<Index> angleStates() const override { return {3}; }
  [[nodiscard]] bool hasEnergy() const override { return true; }

 private:
  void doDerivative(const Eigen::Ref<const Vec>& z, const Eigen::Ref<const Vec>& u,
                    Eigen::Ref<Vec> dz) const override;
  [[nodiscard]] double doEnergy(const Eigen::Ref<const Vec>& z) const override;
  [[nodiscard]] Eigen::Matrix2d massMatrix(double theta) const;

  CartPoleParams params_;
};

}  // namespace pilco
