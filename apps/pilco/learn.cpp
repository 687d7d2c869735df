// `pilco learn SCENARIO`: optimises the policy parameters on the trained GP model and writes them.
// Planned: in this version it only says that it is not available (exit code 3).
#include <memory>
#include <string>

#include "command.hpp"

namespace pilco::app {

namespace {

constexpr const char* kDescription =
    "Optimise the policy parameters on the learned dynamics model";

struct LearnOptions {
  std::string scenario;  ///< path of the YAML scenario file
};

int runLearn(const LearnOptions& /*options*/) {
  return reportNotAvailable("learn", "policy learning");
}

}  // namespace

Command setupLearn(CLI::App& parent) {
  auto options = std::make_shared<LearnOptions>();
  auto* sub = parent.add_subcommand("learn", plannedDescription(kDescription));
  sub->add_option("SCENARIO", options->scenario, "Scenario file (YAML)");
  return {sub, [options] { return runLearn(*options); }};
}

}  // namespace pilco::app
