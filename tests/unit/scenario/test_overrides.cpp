#include <catch2/catch.hpp>

#include <string>

#include "pilco/scenario/overrides.hpp"
#include "pilco/scenario/scenario.hpp"
#include "scenario_testing.hpp"

using namespace pilco;
using Catch::Matchers::Contains;

namespace {

const std::string kConfigs = (test::repositoryRoot() / "configs").string();

}  // namespace

TEST_CASE("overrides (--set) change the effective scenario, creating the blocks the file leaves out", "[scenario][overrides]") {
  const Scenario plain = loadScenario(kConfigs + "/pendulum.yaml");
  const Scenario sc = loadScenario(kConfigs + "/pendulum.yaml",
                                   {"learning.horizon=12", "start.mean.1=0.5", "learning.optimiser.fresh_starts=2",
                                    "start.std=[0.2, 0.3]"});
  CHECK(sc.learning.horizon == 12);
  CHECK(plain.learning.horizon != 12);
  CHECK(sc.startMean(1) == 0.5);
  CHECK(sc.startStd(0) == 0.2);
  CHECK(sc.learning.optimiser.freshStarts == 2);
  CHECK(sc.overrides.size() == 4);
  CHECK(sc.effective["learning"]["horizon"].as<int>() == 12);
  CHECK_THAT(effectiveYaml(sc), Contains("horizon: 12"));
}

TEST_CASE("a bad override is refused naming it and the field", "[scenario][overrides][invalid]") {
  const auto refused = [](const std::string& o) {
    try {
      (void)loadScenario(kConfigs + "/pendulum.yaml", {o});
    } catch (const InvalidArgument& e) {
      return std::string(e.what());
    }
    FAIL("accepted: " << o);
    return std::string();
  };
  CHECK_THAT(refused("learning.horizn=3"),
             Contains("--set learning.horizn=3: field 'learning.horizn': unknown field (did you mean 'horizon'?)"));
  CHECK(refused("learning.horizon=abc").starts_with("--set learning.horizon=abc: field 'learning.horizon': expected an integer"));
  CHECK_THAT(refused("horizon"), Contains("--set horizon: expected PATH=VALUE"));
  CHECK_THAT(refused("=3"), Contains("the path before '=' is empty"));
  CHECK_THAT(refused("a..b=3"), Contains("an empty key in the path 'a..b'"));
  CHECK_THAT(refused("start.mean.2=1"), Contains("'start.mean' is a list of 2 elements; '2' is not one of its indices (0 to 1)"));
  CHECK_THAT(refused("name.x=1"), Contains("'name' is a value, not a block with fields"));
  CHECK_THAT(refused("learning.horizon=[1"), Contains("--set learning.horizon=[1"));
  // Semantic checks after the spec's name the overrides that led to them.
  CHECK_THAT(refused("indices.angles=[dtheta]"), Contains("(with --set indices.angles=[dtheta])"));
}

TEST_CASE("the file's own errors still point into the file when overrides are given", "[scenario][overrides][invalid]") {
  try {
    (void)parseScenario("name: x\nhorizon: 3\n", "s.yaml", {"learning.horizon=4"});
    FAIL("accepted");
  } catch (const InvalidArgument& e) {
    CHECK_THAT(std::string(e.what()), Contains("s.yaml:2:1"));
  }
}
