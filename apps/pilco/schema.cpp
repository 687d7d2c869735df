// `pilco schema`: prints the JSON Schema of scenario files, generated from the component registry.
// Planned: in this version it only says that it is not available (exit code 3).
#include <memory>
#include <string>

#include "command.hpp"

namespace pilco::app {

namespace {

constexpr const char* kDescription =
    "Print the JSON Schema of scenario files";

struct SchemaOptions {
};

int runSchema(const SchemaOptions& /*options*/) {
  return reportNotAvailable("schema", "scenario files");
}

}  // namespace

Command setupSchema(CLI::App& parent) {
  auto options = std::make_shared<SchemaOptions>();
  auto* sub = parent.add_subcommand("schema", plannedDescription(kDescription));
  return {sub, [options] { return runSchema(*options); }};
}

}  // namespace pilco::app
