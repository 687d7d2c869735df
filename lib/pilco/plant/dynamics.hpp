#pragma once
// Continuous-time equations of motion dz/dt = f(z, u) of a plant, the counterpart of the
// original package's dynamics_*.m files (seed, chapter 5).
#include <string>
#include <vector>

#include "pilco/core/types.hpp"

namespace pilco {

/// The right-hand side of a plant's ODE. Public non-virtual entry points check dimensions once
/// and call the private hooks. Implementations are immutable after construction, so one object
/// may be shared by several simulations and threads.
class Dynamics {
 public:
  virtual ~Dynamics() = default;

  /// Number of ODE states and of control inputs.
  [[nodiscard]] virtual Index stateDim() const = 0;
  [[nodiscard]] virtual Index controlDim() const = 0;
  /// Names of the ODE states in order (e.g. "x", "v", "dtheta", "theta"); scenario files refer
  /// to state variables by these names.
  [[nodiscard]] virtual std::vector<std::string> stateNames() const = 0;
  /// Indices (into the ODE state) of the variables that are angles.
  [[nodiscard]] virtual std::vector<Index> angleStates() const = 0;

  /// dz/dt at state z under the control u. Throws InvalidArgument on wrong sizes.
  void derivative(const Eigen::Ref<const Vec>& z, const Eigen::Ref<const Vec>& u,
                  Eigen::Ref<Vec> dz) const;
  [[nodiscard]] Vec derivative(const Vec& z, const Vec& u) const;

  /// Whether the plant defines a mechanical energy (kinetic plus potential) that is conserved
  /// when friction is zero and no control acts.
  [[nodiscard]] virtual bool hasEnergy() const { return false; }
  /// The mechanical energy at z. Throws InvalidArgument when hasEnergy() is false.
  [[nodiscard]] double energy(const Eigen::Ref<const Vec>& z) const;

  /// Plant-specific variables computed from the ODE state (the original's plant.augment), e.g.
  /// the unicycle's velocities and position in its own frame. Most plants have none.
  [[nodiscard]] virtual std::vector<std::string> augmentedNames() const { return {}; }
  /// The augmented variables at z, in the order of augmentedNames().
  [[nodiscard]] Vec augment(const Eigen::Ref<const Vec>& z) const;

 private:
  virtual void doDerivative(const Eigen::Ref<const Vec>& z, const Eigen::Ref<const Vec>& u,
                            Eigen::Ref<Vec> dz) const = 0;
  [[nodiscard]] virtual double doEnergy(const Eigen::Ref<const Vec>& z) const;
  [[nodiscard]] virtual Vec doAugment(const Eigen::Ref<const Vec>& z) const;
};

/// The positions of `angles` among `stateNames`, for plants whose file names their variables.
/// Throws InvalidArgument for an angle that is not a state.
[[nodiscard]] std::vector<Index> angleIndices(const std::vector<std::string>& stateNames,
                                              const std::vector<std::string>& angles);

}  // namespace pilco
