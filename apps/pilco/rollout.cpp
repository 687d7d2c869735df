// `pilco rollout SCENARIO`: simulates the plant under the current (or a random) policy and writes
// the trajectories to the run folder.
// Planned: in this version it only says that it is not available (exit code 3).
#include <memory>
#include <string>

#include "command.hpp"

namespace pilco::app {

namespace {

constexpr const char* kDescription =
    "Simulate the plant under the current policy and write the trajectories";

struct RolloutOptions {
  std::string scenario;  ///< path of the YAML scenario file
};

int runRollout(const RolloutOptions& /*options*/) {
  return reportNotAvailable("rollout", "scenario files");
}

}  // namespace

Command setupRollout(CLI::App& parent) {
  auto options = std::make_shared<RolloutOptions>();
  auto* sub = parent.add_subcommand("rollout", plannedDescription(kDescription));
  sub->add_option("SCENARIO", options->scenario, "Scenario file (YAML)");
  return {sub, [options] { return runRollout(*options); }};
}

}  // namespace pilco::app
