#include "pilco/plant/linear_system.hpp"

#include <set>

#include "pilco/core/error.hpp"

namespace pilco {

LinearSystem::LinearSystem(std::vector<std::string> stateNames, Mat A, Mat B)
    : names_(std::move(stateNames)), A_(std::move(A)), B_(std::move(B)) {
  const Index n = static_cast<Index>(names_.size());
  if (n == 0) throw InvalidArgument("linear system: state_names is empty");
  std::set<std::string> seen;
  for (const auto& name : names_) {
    if (name.empty()) throw InvalidArgument("linear system: an empty state name");
    if (!seen.insert(name).second) {
      throw InvalidArgument("linear system: state name '" + name + "' appears twice");
    }
  }
  if (A_.rows() != n || A_.cols() != n) {
    throw InvalidArgument("linear system: A is " + std::to_string(A_.rows()) + " x " +
                          std::to_string(A_.cols()) + ", expected " + std::to_string(n) + " x " +
                          std::to_string(n) + " (one row and column per state)");
  }
  if (B_.rows() != n || B_.cols() < 1) {
    throw InvalidArgument("linear system: B is " + std::to_string(B_.rows()) + " x " +
                          std::to_string(B_.cols()) + ", expected " + std::to_string(n) +
                          " rows (one per state) and at least one column (one per control)");
  }
  if (!A_.allFinite() || !B_.allFinite()) throw InvalidArgument("linear system: A or B is not finite");
}

void LinearSystem::doDerivative(const Eigen::Ref<const Vec>& z, const Eigen::Ref<const Vec>& u,
                                Eigen::Ref<Vec> dz) const {
  dz.noalias() = A_ * z + B_ * u;
}

}  // namespace pilco
