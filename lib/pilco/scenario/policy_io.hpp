#pragma once
// Policies to and from policy files (io/policy_file.hpp), checked against a scenario: the
// file's inputs must be the scenario's indices.policy_inputs and its outputs its controls.
#include <filesystem>
#include <memory>
#include <string>

#include "pilco/io/policy_file.hpp"
#include "pilco/io/spec.hpp"
#include "pilco/policy/policy.hpp"
#include "pilco/scenario/scenario.hpp"

namespace pilco {

/// Builds the policy a file describes (squashed when it has max_control). Throws
/// InvalidArgument naming `source` when it does not fit the scenario.
std::unique_ptr<Policy> policyFromFile(const Scenario& scenario, const PolicyFileData& data,
                                       const std::string& source);

/// The file contents of a policy of a registered type, squashed or not.
PolicyFileData policyFileData(const Scenario& scenario, const Policy& policy);

/// The policy of the file at `path` (the registered types' layouts), checked against the
/// scenario as policyFromFile does.
std::unique_ptr<Policy> readPolicy(const Scenario& scenario, const std::filesystem::path& path);

/// policyFileData written atomically to `path`.
void writePolicy(const std::filesystem::path& path, const Scenario& scenario, const Policy& policy);

/// The structure of policy files as a spec: the one the reader validates against, from the
/// registered types' layouts, with the registry entries' descriptions (the extents between
/// keys only the reader checks).
spec::NodePtr policyFileSpec();

/// policyFileSpec as a JSON Schema (schemas/policy.schema.json).
std::string policyFileJsonSchema();

}  // namespace pilco
