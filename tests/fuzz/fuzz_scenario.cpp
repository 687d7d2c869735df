// libFuzzer harness of the scenario reader: the fuzz bytes are the text of a scenario file,
// read as `pilco check FILE` reads it (parseScenario is loadScenario after the file is read:
// spec validation, cross-field and dimension checks against the plant), then printed as the
// effective scenario. See fuzz_common.hpp for what is caught and what is a finding.
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_common.hpp"
#include "pilco/scenario/scenario.hpp"

namespace {

constexpr const char* kSource = "fuzz.yaml";

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const pilco::fuzz::InputScope scope(data, size);
  if (pilco::fuzz::skipKnownYamlHang(pilco::fuzz::asText(data, size))) return 0;
  using namespace pilco;
  const std::string text(fuzz::asText(data, size));
  fuzz::expectAnyOutcome([&] {
    const Scenario scenario = parseScenario(text, kSource);
    const std::string effective = effectiveYaml(scenario);
    if (!fuzz::roundTrip()) return;
    // `pilco check` of its own output gives the same effective scenario (tests/cli does this
    // for every config).
    std::string again;
    try {
      again = effectiveYaml(parseScenario(effective, kSource));
    } catch (const std::exception& e) {
      fuzz::fail(std::string("the effective scenario is rejected: ") + e.what() + "\n" + effective);
    }
    if (again != effective) fuzz::fail("the effective scenario changes when read back:\n" + effective + "\n---\n" + again);
  });
  return 0;
}
