#pragma once
// The cart-double-pendulum plant (seed, section 5.5; the original's dynamics_cdp.m).
//
// A cart of mass M runs on a horizontal track, pushed by the force u against viscous friction
// b; a double pendulum (rods of masses m1, m2 and lengths l1, l2, moments of inertia
// I_i = m_i l_i^2 / 12 about their midpoints) hangs from a pivot on the cart. theta1, theta2
// are the absolute angles of the links, measured anti-clockwise from upright. With
// q = [x, theta1, theta2] the Lagrangian L = dq' H(q) dq / 2 - V(q) has the symmetric
// positive-definite mass matrix (c_i = cos(theta_i), c12 = cos(theta1 - theta2))
//
//   H = [ M + m1 + m2              -(m1 / 2 + m2) l1 c1     -m2 l2 c2 / 2   ]
//       [ -(m1 / 2 + m2) l1 c1     (m1 / 3 + m2) l1^2       m2 l1 l2 c12 / 2 ]
//       [ -m2 l2 c2 / 2            m2 l1 l2 c12 / 2         m2 l2^2 / 3      ]
//
// and the potential V = (m1 / 2 + m2) g l1 c1 + m2 g l2 c2 / 2. The equations of motion are
// H ddq = tau with (s_i = sin(theta_i), s12 = sin(theta1 - theta2))
//
//   tau = [ u - b v - (m1 / 2 + m2) l1 dtheta1^2 s1 - m2 l2 dtheta2^2 s2 / 2 ]
//         [ (m1 / 2 + m2) g l1 s1 - m2 l1 l2 dtheta2^2 s12 / 2             ]
//         [ m2 l2 (g s2 + l1 dtheta1^2 s12) / 2                             ].
//
// (The seed's third equation writes m2 where the second link's mass belongs; the original code
// and this one use the second link's mass.) With the state
// z = [x, v, dtheta1, dtheta2, theta1, theta2]: dz/dt = [v, ddx, ddtheta1, ddtheta2, dtheta1, dtheta2].
//
// Mechanical energy: E = dq' H dq / 2 + V. It is what the original's dynamics_cdp(t, z) (its
// two-argument branch) returns.
#include <span>
#include <string>
#include <vector>

#include "pilco/plant/dynamics.hpp"
#include "pilco/plant/physical_parameters.hpp"

namespace pilco {

/// Defaults: the values of the original cart-double-pendulum scenario.
struct CartDoublePendulumParams {
  double cart_mass = 0.5;     ///< M [kg], > 0
  double link1_mass = 0.5;    ///< m1 [kg], > 0
  double link2_mass = 0.5;    ///< m2 [kg], > 0
  double link1_length = 0.6;  ///< l1 [m], > 0
  double link2_length = 0.6;  ///< l2 [m], > 0
  double friction = 0.1;      ///< b [N s / m] between cart and track, >= 0
  double gravity = 9.82;      ///< g [m / s^2], > 0
};

/// The parameters' names, meanings and bounds, declared once: the constructor checks them and
/// the scenario registry makes the plant block of them.
std::span<const PhysicalParameter<CartDoublePendulumParams>> cartDoublePendulumParameters();
/// The plant type `cart_double_pendulum` of scenario files.
PhysicalPlantType<CartDoublePendulumParams> cartDoublePendulumType();

class CartDoublePendulum final : public Dynamics {
 public:
  /// Throws InvalidArgument naming the offending parameter.
  explicit CartDoublePendulum(CartDoublePendulumParams params = {});

  [[nodiscard]] const CartDoublePendulumParams& params() const { return params_; }

  [[nodiscard]] Index stateDim() const override { return 6; }
  [[nodiscard]] Index controlDim() const override { return 1; }
  [[nodiscard]] std::vector<std::string> stateNames() const override {
    return {"x", "v", "dtheta1", "dtheta2", "theta1", "theta2"};
  }
  [[nodiscard]] std::vector<Index> angleStates() const override { return {4, 5}; }
  [[nodiscard]] bool hasEnergy() const override { return true; }

 private:
  void doDerivative(const Eigen::Ref<const Vec>& z, const Eigen::Ref<const Vec>& u,
                    Eigen::Ref<Vec> dz) const override;
  [[nodiscard]] double doEnergy(const Eigen::Ref<const Vec>& z) const override;
  [[nodiscard]] Eigen::Matrix3d massMatrix(double theta1, double theta2) const;

  CartDoublePendulumParams params_;
};

}  // namespace pilco
