// `pilco act SCENARIO --policy POLICY`: the policy as a filter, for a controller loop or for
// checking a deployed policy. Reads states as CSV (a header naming at least the scenario's
// indices.state variables, then one state per line) and writes one line of controls per state,
// flushed at once, so that another program can talk to it line by line.
#include <algorithm>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "command.hpp"
#include "options.hpp"
#include "pilco/core/error.hpp"
#include "pilco/deploy/policy_export.hpp"
#include "pilco/io/number_text.hpp"
#include "pilco/io/policy_file.hpp"
#include "pilco/io/trajectory_file.hpp"
#include "pilco/scenario/policy_io.hpp"
#include "pilco/scenario/scenario.hpp"

namespace pilco::app {

namespace {

constexpr const char* kDescription = "Apply a policy to states read as CSV (stdin), writing controls as CSV (stdout)";

struct ActOptions {
  std::string scenario;
  std::vector<std::string> overrides;
  std::string policy;
  std::string in = "-";
};


int runAct(const ActOptions& options) {
  const Scenario scenario = loadScenario(options.scenario, options.overrides);
  const auto policy = readPolicy(scenario, options.policy);
  std::ifstream file;
  if (options.in != "-") {
    file.open(options.in);
    if (!file) throw InvalidArgument("cannot open --in " + options.in);
  }
  std::istream& in = options.in == "-" ? std::cin : file;
  const std::string source = options.in == "-" ? std::string("stdin") : options.in;
  std::string line;
  long lineNumber = 0;
  std::vector<Index> columns;  // per indices.state variable, its column
  std::size_t width = 0;
  while (std::getline(in, line)) {
    ++lineNumber;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string_view> f;
    splitCsvFields(line, f);
    if (columns.empty()) {
      for (const auto& name : scenario.predicted) {
        const auto it = std::find(f.begin(), f.end(), name);
        if (it == f.end())
          throw InvalidArgument(source + ":" + std::to_string(lineNumber) + ": the header has no column '" + name +
                                "' (the states are the scenario's indices.state)");
        columns.push_back(static_cast<Index>(it - f.begin()));
      }
      width = f.size();
      std::string header;
      for (std::size_t e = 0; e < scenario.controls.size(); ++e) header += (e > 0 ? "," : "") + scenario.controls[e];
      std::printf("%s\n", header.c_str());
      std::fflush(stdout);
      continue;
    }
    if (f.size() != width)
      throw InvalidArgument(source + ":" + std::to_string(lineNumber) + ": " + std::to_string(f.size()) +
                            " fields, expected " + std::to_string(width) + " (header has " + std::to_string(width) +
                            " columns)");
    Vec state(static_cast<Index>(columns.size()));
    for (std::size_t k = 0; k < columns.size(); ++k) {
      const std::string text(f[static_cast<std::size_t>(columns[k])]);
      const ParsedNumber n = parseNumber(text);
      if (n.status != NumberStatus::ok)
        throw InvalidArgument(source + ":" + std::to_string(lineNumber) + ": column '" + scenario.predicted[k] +
                              "': '" + text + "' is not a finite number");
      state(static_cast<Index>(k)) = n.value;
    }
    const Vec u = controlAtState(scenario, *policy, state);
    std::string out;
    for (Index e = 0; e < u.size(); ++e) {
      if (e > 0) out += ',';
      appendShortest(out, u(e));
    }
    std::printf("%s\n", out.c_str());
    std::fflush(stdout);
  }
  if (columns.empty()) throw InvalidArgument(source + ": no header line naming the state variables");
  return kSuccess;
}

}  // namespace

Command setupAct(CLI::App& parent) {
  auto options = std::make_shared<ActOptions>();
  auto* sub = parent.add_subcommand("act", kDescription);
  sub->footer(
      "Input: CSV whose header names (at least) the scenario's indices.state variables, in any\n"
      "order, other columns ignored; '#' lines are comments. Output: a header of the controls,\n"
      "then one line of controls per state line, written and flushed as each state arrives.\n"
      "The controls are those pilco applies in its rollouts (and the header of pilco export gives).");
  sub->add_option("SCENARIO", options->scenario, "Scenario file (YAML) the policy was learned for")->required();
  addOverrideOption(*sub, options->overrides);
  sub->add_option("--policy", options->policy, "Policy file (from pilco learn or pilco run)")
      ->required()
      ->check(CLI::ExistingFile);
  sub->add_option("--in", options->in, "CSV file of states (default -: stdin)")->capture_default_str();
  return {sub, [options] { return runAct(*options); }};
}

}  // namespace pilco::app
