// `pilco check SCENARIO`: validates a scenario file (strict keys, file:line:col in every error)
// and prints it with every default filled in.
// Planned: in this version it only says that it is not available (exit code 3).
#include <memory>
#include <string>

#include "command.hpp"

namespace pilco::app {

namespace {

constexpr const char* kDescription =
    "Validate a scenario file and print its effective settings";

struct CheckOptions {
  std::string scenario;  ///< path of the YAML scenario file
};

int runCheck(const CheckOptions& /*options*/) {
  return reportNotAvailable("check", "scenario files");
}

}  // namespace

Command setupCheck(CLI::App& parent) {
  auto options = std::make_shared<CheckOptions>();
  auto* sub = parent.add_subcommand("check", plannedDescription(kDescription));
  sub->add_option("SCENARIO", options->scenario, "Scenario file (YAML)");
  return {sub, [options] { return runCheck(*options); }};
}

}  // namespace pilco::app
