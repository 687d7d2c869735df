#pragma once
// A plant of your own without compiling: dz/dt given as one expression per state (muParser
// syntax: + - * / ^, sin cos tan exp log sqrt abs ..., the states, the controls u or u1..um, and
// named constants), read from the scenario file.
//
//   plant:
//     type: ode
//     parameters:
//       state_names: [dtheta, theta]
//       controls: 1
//       angles: [theta]
//       constants: [{name: m, value: 1}, {name: l, value: 1}, {name: b, value: 0.01}, {name: g, value: 9.82}]
//       derivatives:
//         - (u - b*dtheta - 0.5*m*g*l*sin(theta)) / (m*l^2/3)
//         - dtheta
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "pilco/core/error.hpp"
#include "pilco/plant/dynamics.hpp"

namespace pilco {

/// An expression that does not parse: which derivative, at which column (0-based) of it.
class ExpressionError : public InvalidArgument {
 public:
  ExpressionError(const std::string& message, std::size_t derivative, std::size_t at)
      : InvalidArgument(message), index(derivative), column(at) {}
  std::size_t index, column;
};

struct OdeConstant {
  std::string name;
  double value = 0;
};

class ExpressionOde final : public Dynamics {
 public:
  /// Throws InvalidArgument naming the derivative and the column of an expression that does
  /// not parse or uses a name that is not a state, a control or a constant; or for names that
  /// are not identifiers, repeat, or clash.
  ExpressionOde(std::vector<std::string> stateNames, Index controls, std::vector<std::string> angles,
                std::vector<OdeConstant> constants, std::vector<std::string> derivatives);
  ~ExpressionOde() override;

  [[nodiscard]] Index stateDim() const override { return static_cast<Index>(names_.size()); }
  [[nodiscard]] Index controlDim() const override { return controls_; }
  [[nodiscard]] std::vector<std::string> stateNames() const override { return names_; }
  [[nodiscard]] std::vector<Index> angleStates() const override { return angles_; }

  /// The control names the expressions use: "u" for one control, else "u1" .. "um".
  [[nodiscard]] static std::vector<std::string> controlNames(Index controls);

 private:
  void doDerivative(const Eigen::Ref<const Vec>& z, const Eigen::Ref<const Vec>& u,
                    Eigen::Ref<Vec> dz) const override;

  struct Parsers;  // muParser stays out of the header
  std::vector<std::string> names_;
  Index controls_ = 0;
  std::vector<Index> angles_;
  std::unique_ptr<Parsers> parsers_;
  mutable std::mutex mutex_;  // the parsers read their variables from shared storage
};

}  // namespace pilco
