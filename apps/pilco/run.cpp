// `pilco run SCENARIO`: runs the whole learning loop, stage after stage, writing every stage's
// files to the run folder.
// Planned: in this version it only says that it is not available (exit code 3).
#include <memory>
#include <string>

#include "command.hpp"

namespace pilco::app {

namespace {

constexpr const char* kDescription =
    "Run the whole learning loop: rollout, train, learn, evaluate";

struct RunOptions {
  std::string scenario;  ///< path of the YAML scenario file
};

int runRun(const RunOptions& /*options*/) {
  return reportNotAvailable("run", "policy learning");
}

}  // namespace

Command setupRun(CLI::App& parent) {
  auto options = std::make_shared<RunOptions>();
  auto* sub = parent.add_subcommand("run", plannedDescription(kDescription));
  sub->add_option("SCENARIO", options->scenario, "Scenario file (YAML)");
  return {sub, [options] { return runRun(*options); }};
}

}  // namespace pilco::app
