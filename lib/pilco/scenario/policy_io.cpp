#include "pilco/scenario/policy_io.hpp"

#include "pilco/core/error.hpp"

namespace pilco {

std::unique_ptr<Policy> policyFromFile(const Scenario& scenario, const PolicyFileData& data,
                                       const std::string& source) {
  if (data.inputs != scenario.policyInputs) {
    throw InvalidArgument(source + ": the policy's inputs [" + spec::joinNames(data.inputs) + "]" +
                          " are not the scenario's indices.policy_inputs " +
                          "[" + spec::joinNames(scenario.policyInputs) + "]");
  }
  std::unique_ptr<Policy> inner;
  if (data.type == "linear") {
    inner = std::make_unique<LinearPolicy>(data.weights, data.bias);
  } else if (data.type == "rbf") {
    inner = std::make_unique<RbfPolicy>(data.centres, data.targets, data.log_hyper);
  } else {
    throw InvalidArgument(source + ": unknown policy type '" + data.type + "'");
  }
  if (inner->outputDim() != scenario.controlDim()) {
    throw InvalidArgument(source + ": the policy has " + std::to_string(inner->outputDim()) +
                          " outputs, but the " + scenario.plantType + " plant has " +
                          std::to_string(scenario.controlDim()) + " control input" +
                          (scenario.controlDim() == 1 ? "" : "s"));
  }
  if (data.max_control.size() == 0) return inner;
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
  if (const auto* linear = dynamic_cast<const LinearPolicy*>(inner)) {
    data.type = "linear";
    data.weights = linear->weights();
    data.bias = linear->bias();
  } else if (const auto* rbf = dynamic_cast<const RbfPolicy*>(inner)) {
    data.type = "rbf";
    data.centres = rbf->centres();
    data.targets = rbf->targets();
    data.log_hyper = rbf->hyp();
  } else {
    throw InvalidArgument("policy file: only linear and RBF policies (squashed or not) can be written");
  }
  return data;
}

}  // namespace pilco
