// `pilco evaluate SCENARIO`: predicts the state and cost distributions over the horizon and
// compares them with rollouts.
// Planned: in this version it only says that it is not available (exit code 3).
#include <memory>
#include <string>

#include "command.hpp"

namespace pilco::app {

namespace {

constexpr const char* kDescription =
    "Predict the state and cost distributions and compare them with rollouts";

struct EvaluateOptions {
  std::string scenario;  ///< path of the YAML scenario file
};

int runEvaluate(const EvaluateOptions& /*options*/) {
  return reportNotAvailable("evaluate", "policy learning");
}

}  // namespace

Command setupEvaluate(CLI::App& parent) {
  auto options = std::make_shared<EvaluateOptions>();
  auto* sub = parent.add_subcommand("evaluate", plannedDescription(kDescription));
  sub->add_option("SCENARIO", options->scenario, "Scenario file (YAML)");
  return {sub, [options] { return runEvaluate(*options); }};
}

}  // namespace pilco::app
