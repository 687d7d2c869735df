// `pilco train SCENARIO`: trains the GP dynamics model's hyper-parameters on the run folder's
// trajectories and writes the model.
// Planned: in this version it only says that it is not available (exit code 3).
#include <memory>
#include <string>

#include "command.hpp"

namespace pilco::app {

namespace {

constexpr const char* kDescription =
    "Train the GP dynamics model on the recorded trajectories";

struct TrainOptions {
  std::string scenario;  ///< path of the YAML scenario file
};

int runTrain(const TrainOptions& /*options*/) {
  return reportNotAvailable("train", "GP training");
}

}  // namespace

Command setupTrain(CLI::App& parent) {
  auto options = std::make_shared<TrainOptions>();
  auto* sub = parent.add_subcommand("train", plannedDescription(kDescription));
  sub->add_option("SCENARIO", options->scenario, "Scenario file (YAML)");
  return {sub, [options] { return runTrain(*options); }};
}

}  // namespace pilco::app
