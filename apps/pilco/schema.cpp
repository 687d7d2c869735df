// `pilco schema`: prints the JSON Schema of scenario, sweep, policy or model files, generated
// from the same spec (for policy files: the same layouts) the reader validates against
// (schemas/*.schema.json are this output, checked by a test).
#include <iostream>
#include <memory>
#include <string>

#include "command.hpp"
#include "output_paths.hpp"
#include "pilco/io/atomic_file.hpp"
#include "pilco/io/model_file.hpp"
#include "pilco/scenario/policy_io.hpp"
#include "pilco/scenario/scenario.hpp"
#include "pilco/sweep/sweep_plan.hpp"

namespace pilco::app {

namespace {

constexpr const char* kDescription = "Print the JSON Schema of scenario files (or of sweep, policy or model files)";

struct SchemaOptions {
  std::string out;  ///< file to write; empty: stdout
  std::string file = "scenario";
};

int runSchema(const SchemaOptions& options) {
  const std::string schema = options.file == "sweep"    ? sweepJsonSchema()
                             : options.file == "policy" ? policyFileJsonSchema()
                             : options.file == "model"  ? modelFileJsonSchema()
                                                        : scenarioJsonSchema();
  if (options.out.empty() || options.out == "-") {
    std::cout << schema;
  } else {
    requireWritableFile({"--out", options.out});
    writeFileAtomically(options.out, schema);
  }
  return kSuccess;
}

}  // namespace

Command setupSchema(CLI::App& parent) {
  auto options = std::make_shared<SchemaOptions>();
  auto* sub = parent.add_subcommand("schema", kDescription);
  sub->footer(
      "Print the JSON Schema (draft-07) of scenario files (--file sweep: of sweep files; --file\n"
      "policy: of policy files, from the registered policy types' layouts; --file model: of\n"
      "dynamics-model files), for editors and validators. Files point to it with\n"
      "'# yaml-language-server: $schema=<path>'; schemas/ holds all four.");
  sub->add_option("-o,--out", options->out, "Write the schema to this file (atomically) instead of stdout");
  sub->add_option("--file", options->file, "Which files: scenario, sweep, policy or model")
      ->check(CLI::IsMember({"scenario", "sweep", "policy", "model"}))
      ->capture_default_str();
  return {sub, [options] { return runSchema(*options); }};
}

}  // namespace pilco::app
