#pragma once
// The pendulum swing-up plant (seed, section 5.1; the original's dynamics_pendulum.m).
//
// A rigid rod of mass m and length l turns about one end; theta is measured anti-clockwise
// from hanging down and a torque u acts at the pivot against viscous friction b. With the
// moment of inertia about the pivot J = m l^2 / 4 + m l^2 / 12 = m l^2 / 3, the Lagrangian
// L = J dtheta^2 / 2 + m g l cos(theta) / 2 gives
//
//   J ddtheta = u - b dtheta - (1/2) m g l sin(theta),
//
// and with the state z = [dtheta, theta]
//
//   dz/dt = [ (u - b z1 - m g l sin(z2) / 2) / J,  z1 ].
//
// Mechanical energy: E = J dtheta^2 / 2 - m g l cos(theta) / 2 (zero potential at the pivot).
#include <span>
#include <string>
#include <vector>

#include "pilco/plant/dynamics.hpp"
#include "pilco/plant/physical_parameters.hpp"

namespace pilco {

/// Defaults: the values of the original pendulum scenario (commit a0b48b7).
struct PendulumParams {
  double mass = 1.0;       ///< m [kg], > 0
  double length = 1.0;     ///< l [m], > 0
  double friction = 0.01;  ///< b [N m s / rad], >= 0
  double gravity = 9.82;   ///< g [m / s^2], > 0
};

/// The parameters' names, meanings and bounds, declared once: the constructor checks them and
/// the scenario registry makes the plant block of them.
std::span<const PhysicalParameter<PendulumParams>> pendulumParameters();
/// The plant type `pendulum` of scenario files.
PhysicalPlantType<PendulumParams> pendulumType();

class Pendulum final : public Dynamics {
 public:
  /// Throws InvalidArgument naming the offending parameter (non-positive mass, length or
  /// gravity, negative friction, anything non-finite).
  explicit Pendulum(PendulumParams params = {});

  [[nodiscard]] const PendulumParams& params() const { return params_; }

  [[nodiscard]] Index stateDim() const override { return 2; }
  [[nodiscard]] Index controlDim() const override { return 1; }
  [[nodiscard]] std::vector<std::string> stateNames() const override { return {"dtheta", "theta"}; }
  [[nodiscard]] std::vector<Index> angleStates() const override { return {1}; }
  [[nodiscard]] bool hasEnergy() const override { return true; }

 private:
  void doDerivative(const Eigen::Ref<const Vec>& z, const Eigen::Ref<const Vec>& u,
                    Eigen::Ref<Vec> dz) const override;
  [[nodiscard]] double doEnergy(const Eigen::Ref<const Vec>& z) const override;

  PendulumParams params_;
  double inertia_;  ///< J = m l^2 / 3
};

}  // namespace pilco
