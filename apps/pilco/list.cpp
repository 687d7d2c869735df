// `pilco list`: lists every registered component with its description and its parameters
// (defaults, bounds), from the registries' own descriptions.
#include <iostream>
#include <memory>
#include <string>
#include <variant>

#include "command.hpp"
#include "pilco/scenario/registry.hpp"

namespace pilco::app {

namespace {

constexpr const char* kDescription =
    "List the registered plants, policies, costs and dynamics models";

struct ListOptions {
  std::string family;  ///< empty: all
};

void printFields(const spec::Node& node, const std::string& indent) {
  for (const auto& p : node.properties) {
    const spec::Node& s = *p.spec;
    if (s.kind == spec::Kind::Object) {
      std::cout << indent << p.name << ":";
      if (!s.description.empty()) std::cout << "  " << s.description;
      std::cout << "\n";
      printFields(s, indent + "  ");
      continue;
    }
    std::cout << indent << p.name << " (" << spec::expected(s) << ")";
    if (s.defaultValue) {
      std::cout << ", default " << spec::toYaml(*s.defaultValue).substr(0, spec::toYaml(*s.defaultValue).size() - 1);
    } else if (p.required) {
      std::cout << ", required";
    }
    std::cout << "\n";
    if (!s.description.empty()) std::cout << indent << "    " << s.description << "\n";
  }
}

void printExtra(const std::monostate&) {}

/// A policy type's section of a policy file (--policy), from its declared layout.
void printExtra(const PolicyFileFormat& format) {
  std::cout << "    in a policy file (after type, inputs, max_control):\n";
  for (const PolicyFileField& f : format.layout.fields) std::cout << "      " << f.key << ": " << f.description << "\n";
}

template <class RegistryT>
void printFamily(const RegistryT& registry, const std::string& key,
                 const std::vector<spec::Property>& common = {}) {
  std::cout << key << " types (" << key << ": {type: ...}):\n";
  if (!common.empty()) {
    std::cout << "\n  keys of every " << key << " type:\n";
    spec::Node keys;
    keys.properties = common;
    printFields(keys, "    ");
  }
  for (const auto& entry : registry.entries()) {
    std::cout << "\n  " << entry.type << "\n    " << entry.description << "\n";
    if (entry.block->properties.empty()) {
      std::cout << "    (no parameters)\n";
    } else {
      printFields(*entry.block, "    ");
    }
    printExtra(entry.extra);
  }
  std::cout << "\n";
}

int runList(const ListOptions& options) {
  const std::string& f = options.family;
  if (f.empty() || f == "plant") printFamily(plants(), "plant");
  if (f.empty() || f == "policy") printFamily(policies(), "policy");
  if (f.empty() || f == "cost") printFamily(costs(), "cost", commonCostKeys());
  if (f.empty() || f == "dynmodel") printFamily(dynamicsModels(), "dynmodel");
  return kSuccess;
}

}  // namespace

Command setupList(CLI::App& parent) {
  auto options = std::make_shared<ListOptions>();
  auto* sub = parent.add_subcommand("list", kDescription);
  sub->footer(
      "List every registered component with its description and parameters (type, bounds,\n"
      "default). The scenario blocks plant, policy, cost and dynmodel choose one by 'type:'.");
  sub->add_option("FAMILY", options->family, "Only this family")
      ->check(CLI::IsMember({"plant", "policy", "cost", "dynmodel"}));
  return {sub, [options] { return runList(*options); }};
}

}  // namespace pilco::app
