#include "pilco/plant/external_system.hpp"

#include <algorithm>
#include <set>

#include "pilco/core/error.hpp"

namespace pilco {

ExternalSystem::ExternalSystem(std::vector<std::string> stateNames, Index controls,
                               const std::vector<std::string>& angles, std::string command)
    : names_(std::move(stateNames)), controls_(controls), command_(std::move(command)) {
  if (names_.empty()) throw InvalidArgument("state_names: at least one state");
  if (controls_ < 1) throw InvalidArgument("controls: at least 1");
  std::set<std::string> seen;
  for (const auto& n : names_)
    if (n.empty() || !seen.insert(n).second) throw InvalidArgument("state name '" + n + "' is empty or used twice");
  angles_ = angleIndices(names_, angles);
}

void ExternalSystem::doDerivative(const Eigen::Ref<const Vec>&, const Eigen::Ref<const Vec>&, Eigen::Ref<Vec>) const {
  throw NumericalError("an external system has no equations of motion: its trials come from the system");
}

}  // namespace pilco
