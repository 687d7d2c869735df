// `pilco schema`: prints the JSON Schema of scenario files, generated from the same spec the
// loader validates against (schemas/scenario.schema.json is this output, checked by a test).
#include <iostream>
#include <memory>
#include <string>

#include "command.hpp"
#include "output_paths.hpp"
#include "pilco/io/atomic_file.hpp"
#include "pilco/scenario/scenario.hpp"

namespace pilco::app {

namespace {

constexpr const char* kDescription = "Print the JSON Schema of scenario files";

struct SchemaOptions {
  std::string out;  ///< file to write; empty: stdout
};

int runSchema(const SchemaOptions& options) {
  const std::string schema = scenarioJsonSchema();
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
      "Print the JSON Schema (draft-07) of scenario files, for editors and validators.\n"
      "Scenario files point to it with '# yaml-language-server: $schema=<path>'.");
  sub->add_option("-o,--out", options->out, "Write the schema to this file (atomically) instead of stdout");
  return {sub, [options] { return runSchema(*options); }};
}

}  // namespace pilco::app
