// `pilco schema`: prints the JSON Schema of scenario files or of sweep files, generated from the
// same spec the reader validates against (schemas/*.schema.json are this output, checked by a
// test).
#include <iostream>
#include <memory>
#include <string>

#include "command.hpp"
#include "output_paths.hpp"
#include "pilco/io/atomic_file.hpp"
#include "pilco/scenario/scenario.hpp"
#include "pilco/sweep/sweep_plan.hpp"

namespace pilco::app {

namespace {

constexpr const char* kDescription = "Print the JSON Schema of scenario files (or of sweep files)";

struct SchemaOptions {
  std::string out;  ///< file to write; empty: stdout
  std::string file = "scenario";
};

int runSchema(const SchemaOptions& options) {
  const std::string schema = options.file == "sweep" ? sweepJsonSchema() : scenarioJsonSchema();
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
      "Print the JSON Schema (draft-07) of scenario files (--file sweep: of sweep files), for\n"
      "editors and validators. Files point to it with '# yaml-language-server: $schema=<path>';\n"
      "schemas/ holds both.");
  sub->add_option("-o,--out", options->out, "Write the schema to this file (atomically) instead of stdout");
  sub->add_option("--file", options->file, "Which files: scenario or sweep")
      ->check(CLI::IsMember({"scenario", "sweep"}))
      ->capture_default_str();
  return {sub, [options] { return runSchema(*options); }};
}

}  // namespace pilco::app
