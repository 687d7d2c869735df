// The strict scenario loader: every problem is an InputError naming the file, the 1-based line
// and column, the field path and what was expected; each case edits one line of a valid file.
#include <catch2/catch.hpp>

#include <string>
#include <vector>

#include "pilco/core/error.hpp"
#include "pilco/io/io_error.hpp"
#include "pilco/io/spec.hpp"
#include "pilco/scenario/scenario.hpp"
#include "scenario_testing.hpp"

using namespace pilco;
using namespace pilco::test;

namespace {

/// The message of the InputError that parsing `lines` throws ("" if none is thrown).
std::string errorOf(const std::vector<std::string>& lines) {
  try {
    (void)parseLines(lines);
  } catch (const spec::InputError& e) {
    return e.what();
  }
  return "";
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

}  // namespace

TEST_CASE("the test scenario is valid", "[scenario][loader]") {
  const Scenario sc = parseLines(cartPoleLines());
  CHECK(sc.name == "test");
  CHECK(sc.seed == 3);
  CHECK(sc.plantType == "cart_pole");
  CHECK(sc.policyType == "rbf");
  CHECK(sc.costType == "cart_pole_distance");
  CHECK(sc.dynmodelType == "gp");
  CHECK(sc.simulator.dt == 0.1);
  CHECK(sc.learning.horizon == 10);
  CHECK(sc.learning.iterations == 2);
  CHECK(sc.controls == std::vector<std::string>{"u"});
  CHECK(sc.odeStates == std::vector<std::string>{"x", "v", "dtheta", "theta"});
  CHECK(sc.fullStates == sc.odeStates);
  CHECK(sc.augmentedPredicted ==
        std::vector<std::string>{"x", "v", "dtheta", "theta", "sin(theta)", "cos(theta)"});
  // The 0-based layout the propagation uses: sin/cos of theta are entries 4 and 5.
  CHECK(sc.layout.stateDim == 4);
  CHECK(sc.layout.angles == std::vector<Index>{3});
  CHECK(sc.layout.dynamicsInputs == std::vector<Index>{0, 1, 2, 4, 5});
  CHECK(sc.layout.policyInputs == std::vector<Index>{0, 1, 2, 4, 5});
  CHECK(sc.layout.differenceTargets == std::vector<Index>{0, 1, 2, 3});
  CHECK(sc.predictedInFull == std::vector<Index>{0, 1, 2, 3});
  CHECK(sc.maxControl.size() == 1);
  CHECK(sc.maxControl(0) == 10.0);
  CHECK(sc.noiseStd.size() == 4);
  CHECK(sc.startStd(3) == 0.1);
}

TEST_CASE("an unknown key is named with its position and a suggestion", "[scenario][loader]") {
  const auto lines = withLine(cartPoleLines(), 5, "  samplng_time: 0.1");
  CHECK_THROWS_AS(parseLines(lines), spec::InputError);
  const std::string message = errorOf(lines);
  INFO(message);
  CHECK(message.rfind("test.yaml:5:3: field 'plant.samplng_time': unknown field", 0) == 0);
  CHECK(contains(message, "(did you mean 'sampling_time'?)"));
  // The keys that are allowed there are listed.
  CHECK(contains(message, "allowed here: type, parameters, sampling_time, control_hold"));

  SECTION("at the top level and inside a component") {
    const std::string top = errorOf(withLine(cartPoleLines(), 24, "lerning:"));
    INFO(top);
    CHECK(top.rfind("test.yaml:24:1: field 'lerning': unknown field (did you mean 'learning'?)", 0) == 0);
    const std::string cost = errorOf(withLinesAfter(cartPoleLines(), 21, {"  widht: 0.3"}));
    INFO(cost);
    CHECK(cost.rfind("test.yaml:22:3: field 'cost.widht': unknown field (did you mean 'width'?)", 0) == 0);
    const std::string param =
        errorOf(withLinesAfter(cartPoleLines(), 4, {"  parameters: {cart_mas: 1}"}));
    INFO(param);
    CHECK(param.rfind("test.yaml:5:16: field 'plant.parameters.cart_mas': unknown field "
                      "(did you mean 'cart_mass'?)",
                      0) == 0);
  }
  SECTION("no suggestion for a key unlike any allowed one") {
    const std::string far = errorOf(withLinesAfter(cartPoleLines(), 5, {"  zzzzzzzzzzzz: 1"}));
    INFO(far);
    CHECK(contains(far, "field 'plant.zzzzzzzzzzzz': unknown field; allowed here"));
    CHECK_FALSE(contains(far, "did you mean"));
  }
}

TEST_CASE("a missing required key is named", "[scenario][loader]") {
  const std::string plant = errorOf(withoutLine(cartPoleLines(), 5));
  INFO(plant);
  // Reported at the mapping that lacks it (the plant block starts at line 4, column 3).
  CHECK(plant.rfind("test.yaml:4:3: field 'plant.sampling_time': missing required field", 0) == 0);
  CHECK(contains(plant, "a number > 0"));

  const std::string learning = errorOf(withoutLine(cartPoleLines(), 26));
  INFO(learning);
  CHECK(contains(learning, "field 'learning.iterations': missing required field"));

  // A whole block.
  auto noCost = withoutLine(withoutLine(cartPoleLines(), 21), 20);
  const std::string cost = errorOf(noCost);
  INFO(cost);
  CHECK(cost.rfind("test.yaml:1:1: field 'cost': missing required field", 0) == 0);

  // A component without its type lists the types there are.
  const std::string type = errorOf(withLine(cartPoleLines(), 17, "  squash: true"));
  INFO(type);
  CHECK(contains(type, "field 'policy.type': missing required field"));
  CHECK(contains(type, "one of: rbf, linear"));
}

TEST_CASE("a value of the wrong type is rejected with what was expected", "[scenario][loader]") {
  SECTION("a word where a number is expected") {
    const std::string m = errorOf(withLine(cartPoleLines(), 5, "  sampling_time: fast"));
    INFO(m);
    CHECK(m.rfind("test.yaml:5:18: field 'plant.sampling_time': expected a number > 0 and <= 3600, got 'fast'", 0) == 0);
  }
  SECTION("a quoted number is a string, not a number") {
    const std::string m = errorOf(withLine(cartPoleLines(), 5, "  sampling_time: \"0.1\""));
    INFO(m);
    CHECK(m.rfind("test.yaml:5:18: field 'plant.sampling_time': expected a number > 0 and <= 3600, got the quoted string '0.1'", 0) == 0);
    const std::string single = errorOf(withLine(cartPoleLines(), 14, "  mean: [0, '0', 0, 0]"));
    INFO(single);
    CHECK(single.rfind("test.yaml:14:13: field 'start.mean[1]': expected a number, got the quoted string '0'", 0) == 0);
  }
  SECTION("a list where a number is expected, and a number where a list is") {
    const std::string list = errorOf(withLine(cartPoleLines(), 5, "  sampling_time: [0.1]"));
    INFO(list);
    CHECK(contains(list, "field 'plant.sampling_time': expected a number > 0 and <= 3600, got a list"));
    const std::string scalar = errorOf(withLine(cartPoleLines(), 19, "  max_control: 10"));
    INFO(scalar);
    CHECK(scalar.rfind("test.yaml:19:16: field 'policy.max_control': expected a list of at least 1 "
                       "items, each a number > 0, got '10'",
                       0) == 0);
  }
  SECTION("an empty value") {
    const std::string m = errorOf(withLine(cartPoleLines(), 5, "  sampling_time:"));
    INFO(m);
    CHECK(contains(m, "field 'plant.sampling_time': expected a number > 0 and <= 3600, got an empty value"));
  }
  SECTION("non-finite and overflowing numbers") {
    for (const std::string value : {".nan", ".inf", "-.inf", "inf", "1e999"}) {
      INFO(value);
      const std::string m = errorOf(withLine(cartPoleLines(), 5, "  sampling_time: " + value));
      CHECK(contains(m, "field 'plant.sampling_time': expected a number > 0 and <= 3600, got '" + value + "'"));
    }
  }
  SECTION("integers, booleans, strings and choices") {
    const std::string integer = errorOf(withLine(cartPoleLines(), 18, "  basis_functions: 2.5"));
    INFO(integer);
    CHECK(integer.rfind("test.yaml:18:20: field 'policy.basis_functions': expected an integer >= 1 and <= 10000, got '2.5'", 0) == 0);
    const std::string boolean = errorOf(withLinesAfter(cartPoleLines(), 19, {"  squash: yes"}));
    INFO(boolean);
    CHECK(contains(boolean, "test.yaml:20:11: field 'policy.squash': expected true or false, got 'yes'"));
    const std::string name = errorOf(withLine(cartPoleLines(), 1, "name: 42"));
    INFO(name);
    CHECK(contains(name, "test.yaml:1:7: field 'name': expected a name of at most 64 letters, digits, '.', '_' and '-', starting with a letter or digit, got the number '42' (quote it for a text)"));
    const std::string hold = errorOf(withLinesAfter(cartPoleLines(), 5, {"  control_hold: fho"}));
    INFO(hold);
    CHECK(contains(hold, "test.yaml:6:17: field 'plant.control_hold': unknown value 'fho' (did you "
                         "mean 'foh'?); expected one of: zoh, foh, lag"));
  }
}

TEST_CASE("a value out of range is rejected with the range", "[scenario][loader]") {
  const std::string dt = errorOf(withLine(cartPoleLines(), 5, "  sampling_time: -1"));
  INFO(dt);
  CHECK(dt.rfind("test.yaml:5:18: field 'plant.sampling_time': expected a number > 0 and <= 3600, got '-1'", 0) == 0);
  // The bound is exclusive: 0 is out of range as well.
  CHECK(contains(errorOf(withLine(cartPoleLines(), 5, "  sampling_time: 0")),
                 "expected a number > 0 and <= 3600, got '0'"));
  const std::string noise = errorOf(withLine(cartPoleLines(), 6, "  measurement_noise_std: [0.01, -0.01, 0.01, 0.01]"));
  INFO(noise);
  CHECK(noise.rfind("test.yaml:6:33: field 'plant.measurement_noise_std[1]': expected a number >= 0, got '-0.01'", 0) == 0);
  const std::string seed = errorOf(withLine(cartPoleLines(), 2, "seed: -1"));
  INFO(seed);
  CHECK(contains(seed, "field 'seed': expected an integer >= 0 and <= 9007199254740991, got '-1'"));
  const std::string horizon = errorOf(withLine(cartPoleLines(), 25, "  horizon: 0"));
  INFO(horizon);
  CHECK(contains(horizon, "field 'learning.horizon': expected an integer >= 1 and <= 10000, got '0'"));
  const std::string discount = errorOf(withLinesAfter(cartPoleLines(), 21, {"  discount: 0"}));
  INFO(discount);
  CHECK(contains(discount, "field 'cost.discount': expected a number > 0 and <= 1, got '0'"));
  // A noise-free plant is allowed (std 0).
  CHECK_NOTHROW(parseLines(withLine(cartPoleLines(), 6, "  measurement_noise_std: [0, 0, 0, 0]")));
}

TEST_CASE("an unknown component type lists the known types", "[scenario][loader]") {
  const std::string plant = errorOf(withLine(cartPoleLines(), 4, "  type: cart_pol"));
  INFO(plant);
  CHECK(plant.rfind("test.yaml:4:9: field 'plant.type': unknown type 'cart_pol' (did you mean "
                    "'cart_pole'?); known types: pendulum, cart_pole, pendubot, double_pendulum, "
                    "cart_double_pendulum, unicycle",
                    0) == 0);
  const std::string policy = errorOf(withLine(cartPoleLines(), 17, "  type: gaussian_process"));
  INFO(policy);
  CHECK(policy.rfind("test.yaml:17:9: field 'policy.type': unknown type 'gaussian_process'; known "
                     "types: rbf, linear",
                     0) == 0);
  const std::string cost = errorOf(withLine(cartPoleLines(), 21, "  type: cubic"));
  INFO(cost);
  CHECK(contains(cost, "field 'cost.type': unknown type 'cubic'"));
  CHECK(contains(cost, "known types: pendulum_distance, cart_pole_distance, double_pendulum_distance, "
                       "cart_double_pendulum_distance, unicycle_distance, saturating, quadratic, linear, hinge, sum"));
  const std::string model = errorOf(withLine(cartPoleLines(), 23, "  type: sparse_gp"));
  INFO(model);
  CHECK(contains(model, "test.yaml:23:9: field 'dynmodel.type': unknown type 'sparse_gp'"));
  CHECK(contains(model, "known types: gp"));
}

TEST_CASE("a duplicate key is an error", "[scenario][loader]") {
  const std::string inner = errorOf(withLinesAfter(cartPoleLines(), 5, {"  sampling_time: 0.2"}));
  INFO(inner);
  CHECK(inner.rfind("test.yaml:6:3: field 'plant.sampling_time': appears twice", 0) == 0);
  const std::string top = errorOf(withLinesAfter(cartPoleLines(), 2, {"seed: 4"}));
  INFO(top);
  CHECK(top.rfind("test.yaml:3:1: field 'seed': appears twice", 0) == 0);
}

TEST_CASE("numbers are read as they look: decimal, untagged or tagged as numbers", "[scenario][loader]") {
  SECTION("a leading zero is refused, not read as octal or decimal") {
    const std::string m = errorOf(withLine(cartPoleLines(), 25, "  horizon: 040"));
    CHECK(m == "test.yaml:25:12: field 'learning.horizon': '040' has a leading zero (octal to some YAML readers); "
               "write it without");
    CHECK(contains(errorOf(withLine(cartPoleLines(), 5, "  sampling_time: 00.1")), "'00.1' has a leading zero"));
    CHECK(contains(errorOf(withLine(cartPoleLines(), 14, "  mean: [0, -01, 0, 0]")), "'-01' has a leading zero"));
    CHECK(parseLines(withLine(cartPoleLines(), 5, "  sampling_time: 0.05")).simulator.dt == 0.05);
  }
  SECTION("a tag is respected: !!str makes a text, !!float and !!int numbers") {
    const std::string m = errorOf(withLine(cartPoleLines(), 5, "  sampling_time: !!str 0.1"));
    CHECK(m == "test.yaml:5:18: field 'plant.sampling_time': expected a number > 0 and <= 3600, got '0.1' tagged !!str");
    CHECK(contains(errorOf(withLine(cartPoleLines(), 25, "  horizon: !!float 10")), "got '10' tagged !!float"));
    CHECK(contains(errorOf(withLine(cartPoleLines(), 5, "  sampling_time: !custom 0.1")), "got '0.1' tagged !custom"));
    CHECK(parseLines(withLine(cartPoleLines(), 5, "  sampling_time: !!float 0.05")).simulator.dt == 0.05);
    CHECK(parseLines(withLine(cartPoleLines(), 25, "  horizon: !!int 12")).learning.horizon == 12);
    CHECK(parseLines(withLine(cartPoleLines(), 1, "name: !!str 42")).name == "42");
  }
  SECTION("the effective scenario holds each number in one decimal form") {
    const Scenario sc = parseLines(withLine(withLine(cartPoleLines(), 25, "  horizon: +12"), 5, "  sampling_time: 0.10"));
    CHECK(sc.learning.horizon == 12);
    CHECK(contains(effectiveYaml(sc), "  horizon: 12\n"));
    CHECK(contains(effectiveYaml(sc), "  sampling_time: 0.1\n"));
  }
}

TEST_CASE("a scenario's name is safe as part of a folder name", "[scenario][loader]") {
  for (const std::string bad : {"../../x", "/etc", "a/b", ".hidden", "-x", "a b", "x:y", "\xc3\xa9t\xc3\xa9", ""}) {
    INFO(bad);
    const std::string m = errorOf(withLine(cartPoleLines(), 1, "name: \"" + bad + "\""));
    CHECK(contains(m, "test.yaml:1:7: field 'name': expected a name of at most 64 letters, digits, '.', '_' and '-'"));
  }
  CHECK(contains(errorOf(withLine(cartPoleLines(), 1, "name: " + std::string(65, 'a'))), "field 'name'"));
  CHECK(parseLines(withLine(cartPoleLines(), 1, "name: cart-pole_v2.1")).name == "cart-pole_v2.1");
  // Without a name, the file's stem, made safe.
  CHECK(parseLines(withoutLine(cartPoleLines(), 1), "my runs/odd name!.yaml").name == "odd_name_");
  CHECK(parseLines(withoutLine(cartPoleLines(), 1), "dir/.yaml").name == "scenario.yaml");
}

TEST_CASE("text that yaml-cpp would misreport or take long over is refused with its cause", "[scenario][loader]") {
  SECTION("an unterminated quote") {
    const std::string m = errorOf(withLine(cartPoleLines(), 1, "name: \"test"));
    CHECK(m == "test.yaml:1:7: a quoted value opened here is not closed on its line (missing \")");
    CHECK(contains(errorOf(withLine(cartPoleLines(), 9, "  angles: ['theta]")),
                   "test.yaml:9:12: a quoted value opened here is not closed on its line (missing ')"));
    // Quotes inside comments and plain words are not quotes.
    CHECK_NOTHROW(parseLines(withLine(cartPoleLines(), 2, "seed: 3  # the pole's \"seed")));
  }
  SECTION("nesting deeper than the limit") {
    const std::string deep = "name: " + std::string(40, '[') + std::string(40, ']');
    const std::string m = errorOf(withLine(cartPoleLines(), 1, deep));
    CHECK(contains(m, "test.yaml:1:"));
    CHECK(contains(m, "mappings and lists nested more than 32 levels deep"));
    std::vector<std::string> block = {"plant:"};
    for (int i = 0; i < 40; ++i) block.push_back(std::string(static_cast<std::size_t>(2 * i + 2), ' ') + "k:");
    CHECK(contains(errorOf(block), "nested more than 32 levels deep"));
  }
  SECTION("a control character, as in a binary or damaged file") {
    std::string text = joinLines(cartPoleLines());
    text.insert(text.find("seed: 3") + 6, std::string(1, '\0'));
    CHECK_THROWS_WITH(parseScenario(text, "test.yaml"),
                      "test.yaml:2:7: a control character (byte 0x00) is not allowed in YAML text; is this a "
                      "binary or damaged file?");
    // The input on which yaml-cpp itself never returns.
    const std::string loops = std::string(",type:t)(tha, sin, (a), cocos0") + std::string(3, '\0') + "\x05\xa3$";
    CHECK_THROWS_WITH(parseScenario(loops, "test.yaml"), Catch::Contains("a control character (byte 0x00)"));
  }
  SECTION("a list where a text belongs") {
    CHECK(contains(errorOf(withLine(cartPoleLines(), 1, "name: [a, b]")), "field 'name': expected a name"));
    CHECK(contains(errorOf(withLine(cartPoleLines(), 1, "name: [a, b]")), "got a list"));
  }
}

TEST_CASE("malformed YAML and empty files are reported", "[scenario][loader]") {
  SECTION("an unclosed flow list") {
    const std::string m = errorOf(withLine(cartPoleLines(), 14, "  mean: [0, 0, 0, 0"));
    INFO(m);
    CHECK(contains(m, "malformed YAML"));
    CHECK(m.rfind("test.yaml:", 0) == 0);
  }
  SECTION("a key indented deeper than its siblings") {
    const std::string m = errorOf(withLine(cartPoleLines(), 5, "    sampling_time: 0.1"));
    INFO(m);
    CHECK(m.rfind("test.yaml:5:", 0) == 0);
    CHECK(contains(m, "malformed YAML"));
  }
  SECTION("a tab in the indentation") {
    const std::string m = errorOf(withLine(cartPoleLines(), 5, "\tsampling_time: 0.1"));
    INFO(m);
    CHECK(m == "test.yaml:5:1: a tab in the indentation; YAML indents with spaces only");
  }
  SECTION("empty files") {
    for (const std::string text : {"", "\n\n", "# only a comment\n", "~\n"}) {
      INFO("text: '" << text << "'");
      CHECK_THROWS_MATCHES(parseScenario(text, "empty.yaml"), spec::InputError,
                           MessageAt("empty.yaml: the file is empty"));
    }
  }
  SECTION("a document that is not a mapping") {
    CHECK_THROWS_MATCHES(parseScenario("just some text\n", "t.yaml"), spec::InputError,
                         MessageAt("t.yaml:1:1: the top level: expected a mapping, got 'just some text'"));
    CHECK_THROWS_MATCHES(parseScenario("- 1\n- 2\n", "t.yaml"), spec::InputError,
                         MessageHas("expected a mapping, got a list"));
  }
  SECTION("a missing file") {
    CHECK_THROWS_MATCHES(loadScenario(repositoryRoot() / "configs" / "no_such_scenario.yaml"),
                         IoError, MessageHas("no_such_scenario.yaml': No such file or directory"));
    CHECK_THROWS_MATCHES(loadScenario(repositoryRoot() / "configs"), IoError,
                         MessageHas("configs': a directory, not a file"));
    CHECK_THROWS_MATCHES(loadScenario("/dev/zero"), IoError,
                         MessageHas("'/dev/zero': not a regular file (a character device)"));
  }
}

TEST_CASE("lists must fit the plant's dimensions", "[scenario][loader]") {
  const std::string mean = errorOf(withLine(cartPoleLines(), 14, "  mean: [0, 0, 0]"));
  INFO(mean);
  CHECK(mean.rfind("test.yaml:14:9: field 'start.mean': has 3 entries, but the cart_pole plant has "
                   "4 ODE states (x, v, dtheta, theta)",
                   0) == 0);
  const std::string stds = errorOf(withLine(cartPoleLines(), 15, "  std: [0.1, 0.1, 0.1, 0.1, 0.1]"));
  INFO(stds);
  CHECK(contains(stds, "test.yaml:15:8: field 'start.std': has 5 entries"));
  const std::string noise = errorOf(withLine(cartPoleLines(), 6, "  measurement_noise_std: [0.01, 0.01, 0.01]"));
  INFO(noise);
  CHECK(noise.rfind("test.yaml:6:26: field 'plant.measurement_noise_std': has 3 entries, but the "
                    "cart_pole plant has 4 ODE states",
                    0) == 0);
  const std::string maxU = errorOf(withLine(cartPoleLines(), 19, "  max_control: [10, 10]"));
  INFO(maxU);
  CHECK(maxU.rfind("test.yaml:19:16: field 'policy.max_control': has 2 entries, but the cart_pole "
                   "plant has 1 control input",
                   0) == 0);
  CHECK_FALSE(contains(maxU, "control inputs"));
  const std::string scales = errorOf(withLinesAfter(cartPoleLines(), 18, {"  initial_length_scales: [1, 1]"}));
  INFO(scales);
  CHECK(contains(scales, "test.yaml:19:26: field 'policy.initial_length_scales': has 2 entries, "
                         "expected 5 (one per policy input)"));
}

TEST_CASE("variable names in indices must exist", "[scenario][loader]") {
  SECTION("an unknown state variable") {
    const std::string m = errorOf(withLine(cartPoleLines(), 8, "  state: [x, v, dtheta, thet]"));
    INFO(m);
    CHECK(m.rfind("test.yaml:8:25: field 'indices.state[3]': unknown variable 'thet'; expected one "
                  "of the plant's variables: x, v, dtheta, theta",
                  0) == 0);
  }
  SECTION("sin of a variable that is not an angle") {
    auto lines = withLine(cartPoleLines(), 9, "  angles: []");
    lines = withLine(lines, 10, "  dynamics_inputs: [x, v, dtheta, theta]");
    const std::string m = errorOf(lines);
    INFO(m);
    CHECK(m == "test.yaml:11:33: field 'indices.policy_inputs[3]': unknown variable "
               "'sin(theta)': 'theta' is not among indices.angles, so it has no sin/cos");
  }
  SECTION("an angle that is not a state variable") {
    const std::string m = errorOf(withLine(cartPoleLines(), 9, "  angles: [phi]"));
    INFO(m);
    CHECK(m.rfind("test.yaml:9:12: field 'indices.angles[0]': unknown variable 'phi'; expected one "
                  "of indices.state: x, v, dtheta, theta",
                  0) == 0);
  }
  SECTION("a difference target outside the state") {
    const std::string m = errorOf(withLine(cartPoleLines(), 12, "  difference_targets: [x, sin(theta)]"));
    INFO(m);
    CHECK(contains(m, "field 'indices.difference_targets[1]': unknown variable 'sin(theta)'; "
                      "expected one of indices.state"));
  }
  SECTION("a name given twice") {
    const std::string m = errorOf(withLine(cartPoleLines(), 12, "  difference_targets: [x, v, dtheta, theta, x]"));
    INFO(m);
    CHECK(m.rfind("test.yaml:12:45: field 'indices.difference_targets[4]': 'x' appears twice", 0) == 0);
    const std::string state = errorOf(withLine(cartPoleLines(), 8, "  state: [x, v, v, dtheta, theta]"));
    INFO(state);
    CHECK(contains(state, "test.yaml:8:17: field 'indices.state[2]': 'v' appears twice"));
  }
  SECTION("empty state and policy inputs") {
    CHECK_THROWS_MATCHES(parseLines(withLine(cartPoleLines(), 11, "  policy_inputs: []")),
                         spec::InputError,
                         MessageHas("field 'indices.policy_inputs': must name at least one variable"));
  }
}

TEST_CASE("state constraints must name ODE states and be ordered", "[scenario][loader]") {
  const std::string unknown = errorOf(withLinesAfter(
      cartPoleLines(), 6, {"  constraints:", "    - {state: x, min: -1, max: 1}", "    - {state: thetaa, min: -1, max: 1}"}));
  INFO(unknown);
  CHECK(unknown.rfind("test.yaml:9:7: field 'plant.constraints[1].state': unknown ODE state "
                      "'thetaa'; expected one of: x, v, dtheta, theta",
                      0) == 0);
  const std::string order = errorOf(withLinesAfter(cartPoleLines(), 6, {"  constraints:", "    - {state: x, min: 1, max: -1}"}));
  INFO(order);
  CHECK(contains(order, "test.yaml:8:7: field 'plant.constraints[0]': min must be below max"));

  const Scenario sc = parseLines(withLinesAfter(
      cartPoleLines(), 6, {"  constraints:", "    - {state: theta, min: -7, max: 7}", "    - {state: x, min: -2, max: 3}"}));
  REQUIRE(sc.constraints.size() == 2);
  CHECK(sc.constraints[0].state == 3);
  CHECK(sc.constraints[0].lower == -7.0);
  CHECK(sc.constraints[0].upper == 7.0);
  CHECK(sc.constraints[1].state == 0);
  CHECK(sc.constraints[1].lower == -2.0);
  CHECK(sc.constraints[1].upper == 3.0);
}

TEST_CASE("the control hold's time must fit the sampling time", "[scenario][loader]") {
  const std::string foh = errorOf(withLinesAfter(cartPoleLines(), 5, {"  control_hold: foh", "  hold_time: 0.2"}));
  INFO(foh);
  CHECK(foh.rfind("test.yaml:7:14: field 'plant.hold_time': the foh rise time must not exceed the "
                  "sampling time 0.1",
                  0) == 0);
  // The rise time may equal the sampling time; a lag's time constant may exceed it.
  const Scenario equal = parseLines(withLinesAfter(cartPoleLines(), 5, {"  control_hold: foh", "  hold_time: 0.1"}));
  CHECK(equal.simulator.hold == ControlHold::FirstOrder);
  CHECK(equal.simulator.tau == 0.1);
  const Scenario lag = parseLines(withLinesAfter(cartPoleLines(), 5, {"  control_hold: lag", "  hold_time: 0.2"}));
  CHECK(lag.simulator.hold == ControlHold::Lag);
  CHECK(lag.simulator.tau == 0.2);
}

TEST_CASE("the cost must find the variables it needs", "[scenario][loader]") {
  SECTION("a state variable") {
    auto lines = withLine(cartPoleLines(), 8, "  state: [v, dtheta, theta]");
    lines = withLine(lines, 10, "  dynamics_inputs: [v, dtheta, sin(theta), cos(theta)]");
    lines = withLine(lines, 11, "  policy_inputs: [v, dtheta, sin(theta), cos(theta)]");
    lines = withLine(lines, 12, "  difference_targets: [v, dtheta, theta]");
    const std::string m = errorOf(lines);
    INFO(m);
    CHECK(m.rfind("test.yaml:21:3: field 'cost': cost 'cart_pole_distance' needs the variable 'x' "
                  "in indices.state",
                  0) == 0);
  }
  SECTION("an angle") {
    auto lines = withLine(cartPoleLines(), 9, "  angles: []");
    lines = withLine(lines, 10, "  dynamics_inputs: [x, v, dtheta, theta]");
    lines = withLine(lines, 11, "  policy_inputs: [x, v, dtheta, theta]");
    const std::string m = errorOf(lines);
    INFO(m);
    CHECK(contains(m, "field 'cost': cost 'cart_pole_distance' needs the variable 'theta' in "
                      "indices.angles (and indices.state)"));
  }
  SECTION("a variable the cost does not weigh may be left out") {
    // loss_cp depends on x and theta only: v and dtheta need not be predicted.
    auto lines = withLine(cartPoleLines(), 8, "  state: [x, theta]");
    lines = withLine(lines, 10, "  dynamics_inputs: [x, sin(theta), cos(theta)]");
    lines = withLine(lines, 11, "  policy_inputs: [x, sin(theta), cos(theta)]");
    lines = withLine(lines, 12, "  difference_targets: [x, theta]");
    CHECK_NOTHROW(parseLines(lines));
  }
  SECTION("the generic saturating cost checks its target and weights") {
    auto lines = withLine(cartPoleLines(), 21, "  type: saturating");
    const auto withCost = [&](const std::string& target, const std::string& weights) {
      return withLinesAfter(lines, 21, {"  target: " + target, "  weights: " + weights});
    };
    const std::string identity6 =
        "[[1,0,0,0,0,0],[0,1,0,0,0,0],[0,0,1,0,0,0],[0,0,0,1,0,0],[0,0,0,0,1,0],[0,0,0,0,0,1]]";
    CHECK_NOTHROW(parseLines(withCost("[0, 0, 0, 3.14]", identity6)));
    CHECK_THROWS_MATCHES(parseLines(withCost("[0, 0, 0]", identity6)), spec::InputError,
                         MessageHas("field 'cost': cost.target has 3 entries, expected 4"));
    CHECK_THROWS_MATCHES(parseLines(withCost("[0, 0, 0, 0]", "[[1, 0], [0, 1]]")), spec::InputError,
                         MessageHas("cost.weights is 2 x 2, expected 6 x 6"));
    CHECK_THROWS_MATCHES(parseLines(withCost("[0, 0, 0, 0]", "[[1, 0], [0]]")), spec::InputError,
                         MessageHas("cost.weights: row 2 has 1 numbers, expected 2"));
    // Q must be symmetric positive semi-definite, as documented.
    const std::string skew =
        "[[1,1,0,0,0,0],[0,1,0,0,0,0],[0,0,1,0,0,0],[0,0,0,1,0,0],[0,0,0,0,1,0],[0,0,0,0,0,1]]";
    const std::string negative =
        "[[-1,0,0,0,0,0],[0,1,0,0,0,0],[0,0,1,0,0,0],[0,0,0,1,0,0],[0,0,0,0,1,0],[0,0,0,0,0,1]]";
    CHECK_THROWS_MATCHES(parseLines(withCost("[0, 0, 0, 0]", skew)), spec::InputError,
                         MessageAt("test.yaml:21:3: field 'cost': "));
    CHECK_THROWS_MATCHES(parseLines(withCost("[0, 0, 0, 0]", negative)), spec::InputError,
                         MessageAt("test.yaml:21:3: field 'cost': "));
  }
}

TEST_CASE("unicycle equations are a choice", "[scenario][loader]") {
  std::string text = readText(configPath("unicycle.yaml"));
  const std::string from = "equations: physical";
  const auto at = text.find(from);
  REQUIRE(at != std::string::npos);
  text.replace(at, from.size(), "equations: origina");
  CHECK_THROWS_MATCHES(parseScenario(text, "unicycle.yaml"), spec::InputError,
                       MessageHas("field 'plant.equations': unknown value 'origina' (did you mean "
                                  "'original'?); expected one of: physical, original"));
}

TEST_CASE("loader errors are InvalidArgument", "[scenario][loader]") {
  // Callers that catch the library's argument errors also catch input errors.
  CHECK_THROWS_AS(parseLines(withLine(cartPoleLines(), 5, "  sampling_time: -1")), InvalidArgument);
  CHECK_THROWS_AS(parseScenario("", "e.yaml"), InvalidArgument);
}

TEST_CASE("integers written with a fraction or an exponent", "[scenario][loader]") {
  // "10.0" and "1e1" are integers by value. Either they are accepted as the integers they
  // denote, or rejected as an InputError with a position; never another exception.
  const std::vector<std::pair<std::size_t, std::string>> cases{
      {2, "seed: 3.0"}, {18, "  basis_functions: 5.0"}, {25, "  horizon: 1e1"}, {26, "  iterations: 2.0"},
      {26, "  iterations: 100000000000000000000"}};
  for (const auto& [line, text] : cases) {
    INFO(text);
    const auto lines = withLine(cartPoleLines(), line, text);
    try {
      const Scenario sc = parseLines(lines);
      Rng rng(1);
      (void)buildInitialPolicy(sc, rng);
      CHECK(sc.seed == 3);
      CHECK(sc.learning.horizon == 10);
      CHECK((sc.learning.iterations == 2 || text == "  iterations: 100000000000000000000"));
      CHECK(sc.policyBlock["basis_functions"].as<double>() == 5.0);
    } catch (const spec::InputError& e) {
      CHECK_THAT(std::string(e.what()), Catch::StartsWith("test.yaml:" + std::to_string(line) + ":"));
    } catch (const std::exception& e) {
      FAIL_CHECK("not an InputError: " << e.what());
    }
  }
}

TEST_CASE("a second YAML document is not silently ignored", "[scenario][loader]") {
  auto lines = cartPoleLines();
  lines.push_back("---");
  lines.push_back("seed: 4");
  CHECK_THROWS_MATCHES(parseLines(lines), spec::InputError,
                       Catch::Matchers::Message("test.yaml:27:1: a second YAML document; the file holds exactly one"));
  // A document start before any content is not a second document.
  auto first = cartPoleLines();
  first.insert(first.begin(), {"# a comment", "---"});
  CHECK(parseLines(first).name == "test");
}

TEST_CASE("a duplicate key in a flow mapping is an error", "[scenario][loader]") {
  auto lines = withoutLine(withoutLine(withoutLine(cartPoleLines(), 15), 14), 13);
  lines = withLinesAfter(lines, 12, {"start: {mean: [0, 0, 0, 0], std: [0.1, 0.1, 0.1, 0.1], mean: [1, 1, 1, 1]}"});
  const std::string dup = errorOf(lines);
  INFO(dup);
  CHECK(dup.rfind("test.yaml:13:56: field 'start.mean': appears twice", 0) == 0);
}
