// The effective scenario (every default filled in, in the spec's order), its YAML text, which
// reads back to the same scenario, and the scenario files in configs/.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include "pilco/core/random.hpp"
#include "pilco/plant/unicycle.hpp"
#include "pilco/scenario/scenario.hpp"
#include "scenario_testing.hpp"

using namespace pilco;
using namespace pilco::test;

namespace {

std::vector<std::string> keysOf(const YAML::Node& map) {
  std::vector<std::string> keys;
  for (const auto& entry : map) keys.push_back(entry.first.Scalar());
  return keys;
}

std::string scalarAt(const YAML::Node& node) { return node.IsScalar() ? node.Scalar() : "<not a scalar>"; }

/// Two scenarios describe the same task: every field the library uses is the same.
void requireEquivalent(const Scenario& a, const Scenario& b) {
  CHECK(a.name == b.name);
  CHECK(a.seed == b.seed);
  CHECK(a.plantType == b.plantType);
  CHECK(a.simulator.dt == b.simulator.dt);
  CHECK(a.simulator.hold == b.simulator.hold);
  CHECK(a.simulator.tau == b.simulator.tau);
  CHECK(a.simulator.relTol == b.simulator.relTol);
  CHECK(a.simulator.absTol == b.simulator.absTol);
  CHECK(bitEqual(a.noiseStd, b.noiseStd));
  REQUIRE(a.constraints.size() == b.constraints.size());
  for (std::size_t i = 0; i < a.constraints.size(); ++i) {
    CHECK(a.constraints[i].state == b.constraints[i].state);
    CHECK(a.constraints[i].lower == b.constraints[i].lower);
    CHECK(a.constraints[i].upper == b.constraints[i].upper);
  }
  CHECK(a.fullStates == b.fullStates);
  CHECK(a.predicted == b.predicted);
  CHECK(a.angles == b.angles);
  CHECK(a.dynamicsInputs == b.dynamicsInputs);
  CHECK(a.policyInputs == b.policyInputs);
  CHECK(a.differenceTargets == b.differenceTargets);
  CHECK(bitEqual(a.startMean, b.startMean));
  CHECK(bitEqual(a.startStd, b.startStd));
  CHECK(bitEqual(a.maxControl, b.maxControl));
  CHECK(a.policyType == b.policyType);
  CHECK(a.costType == b.costType);
  CHECK(a.dynmodelType == b.dynmodelType);
  CHECK(spec::toYaml(a.policyBlock) == spec::toYaml(b.policyBlock));
  CHECK(spec::toYaml(a.costBlock) == spec::toYaml(b.costBlock));
  CHECK(spec::toYaml(a.dynmodelBlock) == spec::toYaml(b.dynmodelBlock));
  CHECK(a.learning.horizon == b.learning.horizon);
  CHECK(a.learning.randomRollouts == b.learning.randomRollouts);
  CHECK(a.learning.iterations == b.learning.iterations);
  CHECK(a.learning.optimiser.maxIterations == b.learning.optimiser.maxIterations);
  CHECK(a.learning.optimiser.tolerance == b.learning.optimiser.tolerance);
  CHECK(a.learning.optimiser.memory == b.learning.optimiser.memory);
  // The same plant: the same right-hand side at a random state.
  Rng rng(17);
  const Vec z = rng.normalVector(a.dynamics->stateDim());
  const Vec u = rng.normalVector(a.dynamics->controlDim());
  CHECK(bitEqual(a.dynamics->derivative(z, u), b.dynamics->derivative(z, u)));
}

}  // namespace

TEST_CASE("the effective scenario fills in every default", "[scenario][effective]") {
  const Scenario sc = parseLines(cartPoleLines());
  const YAML::Node eff = sc.effective;
  const YAML::Node plant = eff["plant"];
  CHECK(scalarAt(plant["control_hold"]) == "zoh");
  CHECK(scalarAt(plant["hold_time"]) == "0.1");  // the sampling time
  CHECK(scalarAt(plant["ode_relative_tolerance"]) == "1e-12");
  CHECK(scalarAt(plant["ode_absolute_tolerance"]) == "1e-12");
  CHECK(plant["constraints"].IsSequence());
  CHECK(plant["constraints"].size() == 0);
  // The physical parameters default to the original's values.
  CHECK(scalarAt(plant["parameters"]["cart_mass"]) == "0.5");
  CHECK(scalarAt(plant["parameters"]["pole_mass"]) == "0.5");
  CHECK(scalarAt(plant["parameters"]["pole_length"]) == "0.5");
  CHECK(scalarAt(plant["parameters"]["friction"]) == "0.1");
  CHECK(scalarAt(plant["parameters"]["gravity"]) == "9.82");

  CHECK(scalarAt(eff["policy"]["squash"]) == "true");
  CHECK(scalarAt(eff["policy"]["initial_target_std"]) == "0.1");
  CHECK(scalarAt(eff["policy"]["basis_functions"]) == "5");  // as written
  CHECK_FALSE(eff["policy"]["initial_length_scales"]);       // no default: per-input rule

  CHECK(scalarAt(eff["cost"]["pole_length"]) == "0.5");
  CHECK(scalarAt(eff["cost"]["width"]) == "0.25");
  CHECK(scalarAt(eff["cost"]["exploration"]) == "0");
  CHECK(scalarAt(eff["cost"]["discount"]) == "1");

  CHECK(scalarAt(eff["dynmodel"]["inducing_points"]) == "300");
  CHECK(scalarAt(eff["dynmodel"]["full_iterations"]) == "300");
  CHECK(scalarAt(eff["dynmodel"]["sparse_iterations"]) == "500");
  CHECK(scalarAt(eff["dynmodel"]["signal_to_noise"]) == "1000");
  CHECK(scalarAt(eff["dynmodel"]["length_scale_ratio"]) == "100");

  CHECK(scalarAt(eff["learning"]["random_rollouts"]) == "1");
  CHECK(eff["learning"]["random_action_scale"].as<double>() == 1.0);
  const YAML::Node optimiser = eff["learning"]["optimiser"];
  REQUIRE(optimiser.IsMap());
  CHECK(keysOf(optimiser) ==
        std::vector<std::string>{"max_iterations", "max_evaluations", "tolerance", "memory", "quasi_newton_scaling",
                                 "evaluations_per_iteration",
                                 "stall_iterations", "stall_tolerance", "max_seconds", "max_step",
                                 "max_length_scale", "skip_predicted_rejections", "restart_when_stuck", "fresh_starts",
                                 "fresh_starts_until_solved", "fresh_start_margin"});
  CHECK(scalarAt(optimiser["max_iterations"]) == "150");
  CHECK(scalarAt(optimiser["max_evaluations"]) == "0");
  CHECK(scalarAt(optimiser["max_length_scale"]) == "0");
  CHECK(optimiser["tolerance"].as<double>() == 1e-6);
  CHECK(scalarAt(optimiser["memory"]) == "100");
  CHECK(scalarAt(optimiser["quasi_newton_scaling"]) == "step");
  CHECK(scalarAt(optimiser["evaluations_per_iteration"]) == "30");
  CHECK(scalarAt(optimiser["stall_iterations"]) == "20");
  CHECK(optimiser["stall_tolerance"].as<double>() == 1e-4);
  CHECK(optimiser["max_seconds"].as<double>() == 0.0);
  CHECK(scalarAt(optimiser["fresh_starts"]) == "0");
  CHECK(!optimiser["fresh_starts_until_solved"].as<bool>());
  CHECK(optimiser["fresh_start_margin"].as<double>() == 0.0);
  CHECK(scalarAt(optimiser["max_step"]) == "10");
  CHECK(optimiser["skip_predicted_rejections"].as<bool>());
  CHECK(optimiser["restart_when_stuck"].as<bool>());
  CHECK_FALSE(eff["learning"]["parameter_bounds"]);  // no bounds unless asked for
  CHECK(scalarAt(eff["learning"]["success"]["cost_below"]) == "0.2");
  CHECK(scalarAt(eff["learning"]["success"]["over_last"]) == "1");
  CHECK(eff["start"]["extra_means"].IsSequence());
  CHECK(eff["start"]["extra_means"].size() == 0);

  // The same defaults in the scenario's fields.
  CHECK(sc.simulator.hold == ControlHold::ZeroOrder);
  CHECK(sc.simulator.tau == 0.1);
  CHECK(sc.simulator.relTol == 1e-12);
  CHECK(sc.simulator.absTol == 1e-12);
  CHECK(sc.constraints.empty());
  CHECK(sc.learning.randomRollouts == 1);
  CHECK(sc.learning.optimiser.maxIterations == 150);
  CHECK(sc.learning.optimiser.tolerance == 1e-6);
  CHECK(sc.learning.optimiser.memory == 100);
  CHECK(sc.learning.optimiser.evaluationsPerIteration == 30);
  CHECK(std::isinf(sc.learning.optimiser.parameterMin));
  CHECK(std::isinf(sc.learning.optimiser.parameterMax));
  CHECK(sc.learning.success.costBelow == 0.2);
  CHECK(sc.learning.success.overLast == 1.0);
  CHECK(sc.extraStartMeans.empty());
}

TEST_CASE("the name and the seed have defaults", "[scenario][effective]") {
  const auto lines = withoutLine(withoutLine(cartPoleLines(), 2), 1);
  const Scenario sc = parseLines(lines, "some/dir/swing_up.yaml");
  CHECK(sc.name == "swing_up");
  CHECK(sc.seed == 1);
  CHECK(scalarAt(sc.effective["name"]) == "swing_up");
  CHECK(scalarAt(sc.effective["seed"]) == "1");
  CHECK(keysOf(sc.effective).front() == "name");
  CHECK(sc.source == "some/dir/swing_up.yaml");
}

TEST_CASE("the effective scenario lists its keys in the spec's order", "[scenario][effective]") {
  // Written in another order; the effective scenario uses the order of scenarioSpec().
  const std::vector<std::string> shuffled{
      "learning: {iterations: 2, horizon: 10}",
      "cost: {type: cart_pole_distance}",
      "dynmodel: {type: gp}",
      "policy: {max_control: [10], type: rbf}",
      "start: {std: [0.1, 0.1, 0.1, 0.1], mean: [0, 0, 0, 0]}",
      "indices:",
      "  policy_inputs: [x, v, dtheta, sin(theta), cos(theta)]",
      "  difference_targets: [x, v, dtheta, theta]",
      "  dynamics_inputs: [x, v, dtheta, sin(theta), cos(theta)]",
      "  state: [x, v, dtheta, theta]",
      "  angles: [theta]",
      "plant:",
      "  measurement_noise_std: [0.01, 0.01, 0.01, 0.01]",
      "  sampling_time: 0.1",
      "  type: cart_pole",
      "seed: 3",
      "name: test",
  };
  const Scenario sc = parseLines(shuffled);
  std::vector<std::string> specOrder;
  for (const auto& p : scenarioSpec().properties) {
    if (sc.effective[p.name]) specOrder.push_back(p.name);
  }
  CHECK(keysOf(sc.effective) == specOrder);
  CHECK(keysOf(sc.effective) == std::vector<std::string>{"name", "seed", "plant", "indices", "start",
                                                         "policy", "cost", "dynmodel", "learning"});
  CHECK(keysOf(sc.effective["indices"]) ==
        std::vector<std::string>{"state", "angles", "dynamics_inputs", "policy_inputs", "difference_targets"});
  CHECK(keysOf(sc.effective["policy"]) ==
        std::vector<std::string>{"type", "basis_functions", "initial_target_std", "max_control", "squash"});
  // The plant's keys, hold_time (defaulted to the sampling time) included, in the spec's order.
  CHECK(keysOf(sc.effective["plant"]) ==
        std::vector<std::string>{"type", "parameters", "sampling_time", "control_hold", "hold_time",
                                 "ode_relative_tolerance", "ode_absolute_tolerance",
                                 "measurement_noise_std", "constraints"});
}

TEST_CASE("the effective YAML reads back to the same scenario", "[scenario][effective]") {
  const Scenario sc = parseLines(cartPoleLines());
  const std::string text = effectiveYaml(sc);
  CHECK(text.rfind("# effective scenario of test.yaml", 0) == 0);
  const Scenario again = parseScenario(text, sc.source);
  requireEquivalent(again, sc);
}

TEST_CASE("the effective YAML is a fixed point", "[scenario][effective]") {
  // Reading the effective YAML and writing it again gives the same text, for the test scenario
  // and for every scenario file.
  std::vector<std::pair<std::string, Scenario>> scenarios;
  scenarios.emplace_back("test scenario", parseLines(cartPoleLines()));
  for (const auto& c : configCases()) scenarios.emplace_back(c.file, loadScenario(configPath(c.file)));
  for (const auto& [label, sc] : scenarios) {
    INFO(label);
    const std::string first = effectiveYaml(sc);
    const Scenario again = parseScenario(first, sc.source);
    requireEquivalent(again, sc);
    CHECK(effectiveYaml(again) == first);
  }
}

TEST_CASE("every scenario file in configs loads", "[scenario][configs]") {
  std::set<std::string> found;
  for (const auto& entry : std::filesystem::directory_iterator(repositoryRoot() / "configs")) {
    if (entry.path().extension() != ".yaml") continue;
    found.insert(entry.path().filename().string());
    INFO(entry.path().string());
    CHECK_NOTHROW(loadScenario(entry.path()));
  }
  std::set<std::string> expected;
  for (const auto& c : configCases()) expected.insert(c.file);
  CHECK(found == expected);

  for (const auto& c : configCases()) {
    INFO(c.file);
    const Scenario sc = loadScenario(configPath(c.file));
    CHECK(sc.source == configPath(c.file).string());
    CHECK(sc.plantType == c.plantType);
    CHECK(sc.seed == 1);
    CHECK(sc.name + ".yaml" == c.file);  // each file names itself after its file
    CHECK(sc.simulator.relTol == 1e-12);
    CHECK(sc.noiseStd.size() == sc.dynamics->stateDim());
    CHECK(sc.startMean.size() == sc.dynamics->stateDim());
    CHECK(sc.maxControl.size() == sc.dynamics->controlDim());
  }
}

TEST_CASE("scenario files give the settings of the original scenarios", "[scenario][configs]") {
  const Scenario cp = loadScenario(configPath("cartpole.yaml"));
  CHECK(cp.simulator.dt == 0.1);
  CHECK(cp.learning.horizon == 40);
  CHECK(cp.learning.iterations == 15);
  CHECK(cp.policyBlock["basis_functions"].as<int>() == 10);
  CHECK(cp.maxControl(0) == 10.0);
  CHECK(cp.layout.policyInputs == std::vector<Index>{0, 1, 2, 4, 5});

  const Scenario dp = loadScenario(configPath("double_pendulum.yaml"));
  CHECK(dp.controls == std::vector<std::string>{"u1", "u2"});

  const Scenario uni = loadScenario(configPath("unicycle.yaml"));
  CHECK(uni.policyType == "linear");
  CHECK(uni.learning.randomRollouts == 10);
  CHECK(uni.controls == std::vector<std::string>{"u1", "u2"});
  REQUIRE(uni.constraints.size() == 2);
  CHECK(uni.constraints[0].state == 7);   // theta, roll
  CHECK(uni.constraints[1].state == 10);  // psif, pitch
  CHECK(uni.constraints[0].upper == 1.5707963267948966);
  const auto* unicycle = dynamic_cast<const Unicycle*>(uni.dynamics.get());
  REQUIRE(unicycle != nullptr);
  CHECK(unicycle->model() == UnicycleModel::Physical);
  // xc and yc are augmented variables (after the 12 ODE states and dx, dy, dxc, dyc).
  CHECK(uni.fullStates.size() == 18);
  CHECK(uni.predictedInFull == std::vector<Index>{0, 1, 2, 3, 4, 16, 17, 7, 8, 10});
}

TEST_CASE("quoted strings that look like numbers survive the effective YAML", "[scenario][effective]") {
  // name: "2024" is a string (a plain 2024 would be a number and is rejected); the effective
  // YAML must write it so that it reads back as a string.
  const Scenario sc = parseLines(withLinesAfter(withLine(cartPoleLines(), 1, "name: \"2024\""), 1,
                                                {"description: '0.5'"}));
  CHECK(sc.name == "2024");
  const std::string text = effectiveYaml(sc);
  Scenario again;
  REQUIRE_NOTHROW(again = parseScenario(text, sc.source));
  CHECK(again.name == "2024");
  CHECK(effectiveYaml(again) == text);
}
