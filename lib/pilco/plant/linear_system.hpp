#pragma once
// A linear time-invariant plant dz/dt = A z + B u with named states: a system described
// entirely in the scenario file, without code (e.g. a mass on a spring, a motor's current and
// speed, a linearised robot joint).
#include <string>
#include <vector>

#include "pilco/plant/dynamics.hpp"

namespace pilco {

class LinearSystem final : public Dynamics {
 public:
  /// A is n x n, B is n x m (m >= 1), both finite; `stateNames` has n distinct non-empty
  /// names. Throws InvalidArgument otherwise.
  LinearSystem(std::vector<std::string> stateNames, Mat A, Mat B);

  [[nodiscard]] Index stateDim() const override { return A_.rows(); }
  [[nodiscard]] Index controlDim() const override { return B_.cols(); }
  [[nodiscard]] std::vector<std::string> stateNames() const override { return names_; }
  [[nodiscard]] std::vector<Index> angleStates() const override { return {}; }
  [[nodiscard]] const Mat& A() const { return A_; }
  [[nodiscard]] const Mat& B() const { return B_; }

 private:
  void doDerivative(const Eigen::Ref<const Vec>& z, const Eigen::Ref<const Vec>& u,
                    Eigen::Ref<Vec> dz) const override;

  std::vector<std::string> names_;
  Mat A_, B_;
};

}  // namespace pilco
