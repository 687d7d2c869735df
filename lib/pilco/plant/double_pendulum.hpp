#pragma once
// The double pendulum with one actuator (the pendubot; seed, section 5.2, the original's
// dynamics_pendubot.m) or two (seed, section 5.3, dynamics_dp.m).
//
// Two rods (masses m1, m2, lengths l1, l2, moments of inertia I_i = m_i l_i^2 / 12 about their
// midpoints) hang from a fixed pivot; theta1 and theta2 are the absolute angles of the links,
// measured anti-clockwise from upright. With q = [theta1, theta2] the Lagrangian
// L = dq' H(q) dq / 2 - V(q) has the symmetric positive-definite mass matrix
//
//   H = [ l1^2 (m1 / 4 + m2) + I1          m2 l1 l2 cos(theta1 - theta2) / 2 ]
//       [ m2 l1 l2 cos(theta1 - theta2) / 2    m2 l2^2 / 4 + I2                ]
//
// and the potential V = (m1 / 2 + m2) g l1 cos(theta1) + m2 g l2 cos(theta2) / 2. The equations
// of motion are H ddq = tau with
//
//   tau1 = (m1 / 2 + m2) g l1 sin(theta1) - m2 l1 l2 dtheta2^2 sin(theta1 - theta2) / 2
//          + u1 - b1 dtheta1,
//   tau2 = m2 l2 (l1 dtheta1^2 sin(theta1 - theta2) + g sin(theta2)) / 2 + u2 - b2 dtheta2.
//
// As in the original, the controls and the friction torques enter as the generalised forces of
// the absolute angles. The pendubot has u2 = 0. With the state
// z = [dtheta1, dtheta2, theta1, theta2]: dz/dt = [ddtheta1, ddtheta2, dtheta1, dtheta2].
//
// Mechanical energy: E = dq' H dq / 2 + V. It is what the original's dynamics_pendubot(t, z)
// and dynamics_dp(t, z) (their two-argument branches) return.
#include <span>
#include <string>
#include <vector>

#include "pilco/plant/dynamics.hpp"
#include "pilco/plant/physical_parameters.hpp"

namespace pilco {

/// Defaults: the values of the original pendubot and double-pendulum scenarios (both files use
/// the same values).
struct DoublePendulumParams {
  double link1_mass = 0.5;    ///< m1 [kg], > 0
  double link2_mass = 0.5;    ///< m2 [kg], > 0
  double link1_length = 0.5;  ///< l1 [m], > 0
  double link2_length = 0.5;  ///< l2 [m], > 0
  double friction1 = 0.0;     ///< b1 [N m s / rad] at the first joint, >= 0
  double friction2 = 0.0;     ///< b2 [N m s / rad] at the second joint, >= 0
  double gravity = 9.82;      ///< g [m / s^2], > 0
};

/// The parameters' names, meanings and bounds, declared once: the constructor checks them and
/// the scenario registry makes the plant block of them.
std::span<const PhysicalParameter<DoublePendulumParams>> doublePendulumParameters();
/// The plant types `pendubot` (one actuator) and `double_pendulum` (two) of scenario files.
PhysicalPlantType<DoublePendulumParams> pendubotType();
PhysicalPlantType<DoublePendulumParams> doublePendulumType();

class DoublePendulum final : public Dynamics {
 public:
  /// `actuators` = 1: a torque at the shoulder only (the pendubot, one control); 2: torques at
  /// both joints (two controls). Throws InvalidArgument naming the offending parameter.
  DoublePendulum(DoublePendulumParams params, int actuators);

  [[nodiscard]] const DoublePendulumParams& params() const { return params_; }
  [[nodiscard]] int actuators() const { return actuators_; }

  [[nodiscard]] Index stateDim() const override { return 4; }
  [[nodiscard]] Index controlDim() const override { return actuators_; }
  [[nodiscard]] std::vector<std::string> stateNames() const override {
    return {"dtheta1", "dtheta2", "theta1", "theta2"};
  }
  [[nodiscard]] std::vector<Index> angleStates() const override { return {2, 3}; }
  [[nodiscard]] bool hasEnergy() const override { return true; }

 private:
  void doDerivative(const Eigen::Ref<const Vec>& z, const Eigen::Ref<const Vec>& u,
                    Eigen::Ref<Vec> dz) const override;
  [[nodiscard]] double doEnergy(const Eigen::Ref<const Vec>& z) const override;
  [[nodiscard]] Eigen::Matrix2d massMatrix(double theta1, double theta2) const;

  DoublePendulumParams params_;
  int actuators_;
};

}  // namespace pilco
