#pragma once
// A system without equations of motion (a real robot): the scenario names its states and
// controls, and its trials come from the system itself (`pilco run` applies each policy through
// a command of the user's, or waits for the recorded trajectory). It cannot be simulated.
#include <string>
#include <vector>

#include "pilco/plant/dynamics.hpp"

namespace pilco {

class ExternalSystem final : public Dynamics {
 public:
  /// `command` may be empty (trials recorded by hand). Throws InvalidArgument for no states,
  /// repeated names, angles that are not states, or no controls.
  ExternalSystem(std::vector<std::string> stateNames, Index controls, const std::vector<std::string>& angles,
                 std::string command);

  [[nodiscard]] Index stateDim() const override { return static_cast<Index>(names_.size()); }
  [[nodiscard]] Index controlDim() const override { return controls_; }
  [[nodiscard]] std::vector<std::string> stateNames() const override { return names_; }
  [[nodiscard]] std::vector<Index> angleStates() const override { return angles_; }
  /// The command that applies a policy and records its trial ("" when done by hand), with the
  /// placeholders {policy}, {actions}, {out}, {trial}, {horizon}, {dt}.
  [[nodiscard]] const std::string& command() const { return command_; }

 private:
  void doDerivative(const Eigen::Ref<const Vec>& z, const Eigen::Ref<const Vec>& u,
                    Eigen::Ref<Vec> dz) const override;

  std::vector<std::string> names_;
  Index controls_ = 0;
  std::vector<Index> angles_;
  std::string command_;
};

}  // namespace pilco
