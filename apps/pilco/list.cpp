// `pilco list`: lists every registered component with its description and its parameters
// (defaults, bounds).
// Planned: in this version it only says that it is not available (exit code 3).
#include <memory>
#include <string>

#include "command.hpp"

namespace pilco::app {

namespace {

constexpr const char* kDescription =
    "List the registered plants, policies, costs and dynamics models";

struct ListOptions {
};

int runList(const ListOptions& /*options*/) {
  return reportNotAvailable("list", "scenario files");
}

}  // namespace

Command setupList(CLI::App& parent) {
  auto options = std::make_shared<ListOptions>();
  auto* sub = parent.add_subcommand("list", plannedDescription(kDescription));
  return {sub, [options] { return runList(*options); }};
}

}  // namespace pilco::app
