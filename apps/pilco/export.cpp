// `pilco export SCENARIO --policy POLICY --format c`: the learned policy as a dependency-free
// C99 header, to run on a robot's controller.
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "command.hpp"
#include "logging.hpp"
#include "options.hpp"
#include "output_paths.hpp"
#include "pilco/deploy/policy_export.hpp"
#include "pilco/io/atomic_file.hpp"
#include "pilco/io/policy_file.hpp"
#include "pilco/scenario/policy_io.hpp"
#include "pilco/scenario/scenario.hpp"

namespace pilco::app {

namespace {

constexpr const char* kDescription = "Write a policy as a dependency-free C99 header for a controller";

struct ExportOptions {
  std::string scenario;
  std::vector<std::string> overrides;
  std::string policy;
  std::string format = "c";
  std::string name = "pilco_policy";
  std::string out;
};

int runExport(const ExportOptions& options) {
  if (!options.out.empty() && options.out != "-") {
    const NamedPath out{"--out", options.out};
    refuseOutputThatIsAnInput(out, {{"SCENARIO", options.scenario}, {"--policy", options.policy}});
    requireWritableFile(out);
  }
  const Scenario scenario = loadScenario(options.scenario, options.overrides);
  const auto policy = readPolicy(scenario, options.policy);
  const std::string header = policyHeaderC(scenario, *policy, options.name, options.policy);
  if (options.out.empty() || options.out == "-") {
    std::cout << header;
  } else {
    writeFileAtomically(options.out, header);
    logger("export")->info("{} written: #include it and call {}(state, control)", options.out, options.name);
  }
  return kSuccess;
}

}  // namespace

Command setupExport(CLI::App& parent) {
  auto options = std::make_shared<ExportOptions>();
  auto* sub = parent.add_subcommand("export", kDescription);
  sub->footer(
      "The header holds the policy's parameters as exact doubles and one function,\n"
      "  void NAME(const double state[NAME_STATE_DIM], double control[NAME_CONTROL_DIM]);\n"
      "that takes the state in the scenario's indices.state order (NAME_state_names), forms the\n"
      "policy inputs (the sine and cosine of angles) and returns the controls, squashed to\n"
      "+-max_control, as pilco applies the policy (pilco act gives the same numbers).\n"
      "Linear and RBF policies, squashed or not. It needs only <math.h> (link with -lm).");
  sub->add_option("SCENARIO", options->scenario, "Scenario file (YAML) the policy was learned for")->required();
  addOverrideOption(*sub, options->overrides);
  sub->add_option("--policy", options->policy, "Policy file (from pilco learn or pilco run)")
      ->required()
      ->check(CLI::ExistingFile);
  sub->add_option("--format", options->format, "Output format")->check(CLI::IsMember({"c"}))->capture_default_str();
  sub->add_option("--name", options->name, "C name of the function (and prefix of its constants)")
      ->capture_default_str();
  sub->add_option("-o,--out", options->out, "Header file to write (default: stdout)");
  return {sub, [options] { return runExport(*options); }};
}

}  // namespace pilco::app
