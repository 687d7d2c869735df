#include "pilco/scenario/policy_io.hpp"

#include "pilco/core/counted.hpp"
#include "pilco/core/error.hpp"
#include "pilco/io/number_text.hpp"
#include "pilco/scenario/registry.hpp"

namespace pilco {

namespace {

std::string joinNumbers(const Vec& v) {
  std::string text;
  for (Index j = 0; j < v.size(); ++j) text += (j > 0 ? ", " : "") + formatShortest(v(j));
  return text;
}

}  // namespace

std::unique_ptr<Policy> policyFromFile(const Scenario& scenario, const PolicyFileData& data,
                                       const std::string& source) {
  if (data.inputs != scenario.policyInputs) {
    throw InvalidArgument(source + ": the policy's inputs [" + spec::joinNames(data.inputs) + "]" +
                          " are not the scenario's indices.policy_inputs " +
                          "[" + spec::joinNames(scenario.policyInputs) + "]");
  }
  const PolicyRegistry::Entry* entry = policies().lookup(data.type);
  if (entry == nullptr) throw InvalidArgument(source + ": unknown policy type '" + data.type + "'");
  std::unique_ptr<Policy> inner = entry->extra.read(data);
  if (inner->outputDim() != scenario.controlDim()) {
    throw InvalidArgument(source + ": the policy has " + std::to_string(inner->outputDim()) +
                          " outputs, but the " + scenario.plantType + " plant has " +
                          std::to_string(scenario.controlDim()) + " control input" +
                          (scenario.controlDim() == 1 ? "" : "s"));
  }
  // The scenario's control limits bound every policy applied to its plant.
  const bool scenarioSquashes = scenario.policyBlock["squash"] && scenario.policyBlock["squash"].as<bool>();
  if (data.max_control.size() == 0) {
    if (scenarioSquashes) {
      throw InvalidArgument(source + ": the policy has no max_control, so its controls are unbounded, but the "
                            "scenario's controls are limited to policy.max_control [" +
                            joinNumbers(scenario.maxControl) + "]");
    }
    return inner;
  }
  if (data.max_control.size() != scenario.maxControl.size()) {
    throw InvalidArgument(source + ": max_control has " + counted(data.max_control.size(), "entry", "entries") +
                          ", the scenario's policy.max_control " +
                          counted(scenario.maxControl.size(), "entry", "entries"));
  }
  for (Index j = 0; j < data.max_control.size(); ++j) {
    if (data.max_control(j) > scenario.maxControl(j)) {
      throw InvalidArgument(source + ": max_control entry " + std::to_string(j + 1) + " is " +
                            formatShortest(data.max_control(j)) + ", above the scenario's limit " +
                            formatShortest(scenario.maxControl(j)) + " (policy.max_control); the policy would "
                            "drive the plant beyond it");
    }
  }
  return std::make_unique<SquashedPolicy>(std::move(inner), data.max_control);
}

PolicyFileData policyFileData(const Scenario& scenario, const Policy& policy) {
  PolicyFileData data;
  data.inputs = scenario.policyInputs;
  const Policy* inner = &policy;
  if (const auto* squashed = dynamic_cast<const SquashedPolicy*>(&policy)) {
    data.max_control = squashed->maxU();
    inner = &squashed->inner();
  }
  for (const auto& e : policies().entries()) {
    if (e.extra.write(*inner, data)) {
      data.type = e.type;
      return data;
    }
  }
  throw InvalidArgument("policy file: only policies of the registered types (" + policies().typeList() +
                        "), squashed or not, can be written");
}

std::unique_ptr<Policy> readPolicy(const Scenario& scenario, const std::filesystem::path& path) {
  return policyFromFile(scenario, readPolicyFile(path, policyFileLayouts()), path.string());
}

void writePolicy(const std::filesystem::path& path, const Scenario& scenario, const Policy& policy) {
  writePolicyFile(path, policyFileData(scenario, policy), policyFileLayouts());
}

spec::NodePtr policyFileSpec() {
  return policyFileSpec(policyFileLayouts(),
                        [](const PolicyFileLayout& layout) { return policies().lookup(layout.type)->description; });
}

std::string policyFileJsonSchema() {
  return spec::toJsonSchema(*policyFileSpec(), "pilco policy file",
                            "https://pilco.invalid/schemas/policy.schema.json");
}

}  // namespace pilco
