// `pilco check SCENARIO`: validates a scenario file (strict keys, file:line:col in every error)
// and prints it with every default filled in.
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "command.hpp"
#include "logging.hpp"
#include "options.hpp"
#include "pilco/core/counted.hpp"
#include "pilco/scenario/scenario.hpp"

namespace pilco::app {

namespace {

constexpr const char* kDescription = "Validate a scenario file and print its effective settings";

struct CheckOptions {
  std::string scenario;  ///< path of the YAML scenario file
  std::vector<std::string> overrides;  ///< --set PATH=VALUE
  bool quiet = false;
};

int runCheck(const CheckOptions& options) {
  const Scenario scenario = loadScenario(options.scenario, options.overrides);
  if (options.quiet) return kSuccess;
  logger("check")->info("{}: valid scenario '{}' ({} plant, {}, {})", options.scenario, scenario.name,
                        scenario.plantType, counted(scenario.odeStates.size(), "ODE state"),
                        counted(scenario.controls.size(), "control"));
  std::cout << effectiveYaml(scenario);
  return kSuccess;
}

}  // namespace

Command setupCheck(CLI::App& parent) {
  auto options = std::make_shared<CheckOptions>();
  auto* sub = parent.add_subcommand("check", kDescription);
  sub->footer(
      "Validate a scenario file and print it with every default filled in.\n"
      "Unknown or missing keys, wrong types, out-of-range values, wrong dimensions and unknown\n"
      "variable names are errors naming the file, line, column and field (exit code 2).");
  sub->add_option("SCENARIO", options->scenario, "Scenario file (YAML)")->required();
  addOverrideOption(*sub, options->overrides);
  sub->add_flag("-q,--quiet", options->quiet, "Only validate: print and log nothing on success");
  return {sub, [options] { return runCheck(*options); }};
}

}  // namespace pilco::app
