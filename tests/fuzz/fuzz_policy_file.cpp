// libFuzzer harness of the policy file reader: the fuzz bytes are the text of a policy file,
// parsed (parsePolicyYaml, what readPolicyFile does after reading the file) and built against
// the context scenario as `pilco rollout/learn/evaluate --policy` do (policyFromFile). See
// fuzz_common.hpp for what is caught and what is a finding.
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_common.hpp"
#include "pilco/io/policy_file.hpp"
#include "pilco/scenario/policy_io.hpp"
#include "pilco/scenario/registry.hpp"

namespace {

constexpr const char* kSource = "fuzz-policy.yaml";

bool same(const pilco::PolicyFileData& a, const pilco::PolicyFileData& b) {
  using pilco::fuzz::sameBits;
  if (a.type != b.type || a.inputs != b.inputs || !sameBits(a.max_control, b.max_control) ||
      a.parameters.size() != b.parameters.size()) {
    return false;
  }
  for (const auto& [key, value] : a.parameters)
    if (!sameBits(value, b.parameter(key))) return false;
  return true;
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  (void)pilco::fuzz::contextScenario();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const pilco::fuzz::InputScope scope(data, size);
  if (pilco::fuzz::skipKnownYamlHang(pilco::fuzz::asText(data, size))) return 0;
  using namespace pilco;
  const std::string_view text = fuzz::asText(data, size);
  fuzz::expectAnyOutcome([&] {
    const PolicyFileData policy = parsePolicyYaml(text, kSource, pilco::policyFileLayouts());
    if (fuzz::roundTrip()) {
      fuzz::checkRoundTrip(
          policy, [](const PolicyFileData& d) { return formatPolicyYaml(d, pilco::policyFileLayouts()); },
          [](const std::string& t) { return parsePolicyYaml(t, "round-trip.yaml", pilco::policyFileLayouts()); },
          [](const PolicyFileData& a, const PolicyFileData& b) { return same(a, b); }, "policy file");
    }
    const auto built = policyFromFile(fuzz::contextScenario(), policy, kSource);
    (void)built;
  });
  return 0;
}
