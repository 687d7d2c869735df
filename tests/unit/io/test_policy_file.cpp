// Policy parameter files: exact round trips of both policy types and the strict reader.
#include <limits>

#include "io_testing.hpp"
#include "pilco/core/error.hpp"
#include "pilco/io/atomic_file.hpp"
#include "pilco/io/policy_file.hpp"
#include "pilco/scenario/registry.hpp"

using namespace pilco;
using namespace pilco::test;
using Catch::Matchers::Message;

namespace {

/// A valid rbf file (D = 2 inputs, E = 1 output, n = 2 centres), one entry per line, so that
/// tests can edit single lines; the line numbers in the comments are those of the messages.
std::vector<std::string> rbfLines() {
  return {
      "# pilco policy file",  // 1
      "type: rbf",            // 2
      "inputs: [x, v]",       // 3
      "max_control: [10]",    // 4
      "centres:",             // 5
      "  - [0.5, 1]",         // 6
      "  - [-1, 2]",          // 7
      "targets:",             // 8
      "  - [3]",              // 9
      "  - [4]",              // 10
      "log_hyper:",           // 11
      "  - [0.1]",            // 12
      "  - [0.2]",            // 13
      "  - [0]",              // 14
      "  - [-4.6]",           // 15
  };
}

std::vector<std::string> linearLines() {
  return {
      "type: linear",         // 1
      "inputs: [x, v]",       // 2
      "max_control: []",      // 3
      "weights:",             // 4
      "  - [0.5, -1]",        // 5
      "bias: [0.25]",         // 6
  };
}

std::string join(const std::vector<std::string>& lines) {
  std::string text;
  for (const std::string& line : lines) text += line + "\n";
  return text;
}

/// `lines` with line `number` (1-based) replaced.
std::vector<std::string> withLine(std::vector<std::string> lines, std::size_t number, const std::string& replacement) {
  lines.at(number - 1) = replacement;
  return lines;
}

/// `lines` without the lines first..last (1-based, inclusive).
std::vector<std::string> without(std::vector<std::string> lines, std::size_t first, std::size_t last) {
  lines.erase(lines.begin() + static_cast<std::ptrdiff_t>(first - 1), lines.begin() + static_cast<std::ptrdiff_t>(last));
  return lines;
}

std::vector<std::string> withExtra(std::vector<std::string> lines, const std::string& extra) {
  lines.push_back(extra);
  return lines;
}

PolicyFileData parse(const std::string& text) { return parsePolicyYaml(text, "policy.yaml", policyFileLayouts()); }
PolicyFileData parse(const std::vector<std::string>& lines) { return parse(join(lines)); }

void requireSamePolicy(const PolicyFileData& actual, const PolicyFileData& expected) {
  CHECK(actual.type == expected.type);
  CHECK(actual.inputs == expected.inputs);
  requireBitEqual(actual.max_control, expected.max_control, "max_control");
  REQUIRE(actual.parameters.size() == expected.parameters.size());
  for (const auto& [key, value] : expected.parameters) requireBitEqual(actual.parameter(key), value, key);
}

Vec positiveVector(Rng& rng, Index n) {
  Vec v(n);
  for (Index i = 0; i < n; ++i) v(i) = std::abs(randomDouble(rng)) + std::numeric_limits<double>::denorm_min();
  return v;
}

PolicyFileData randomRbf(Rng& rng, Index D, Index E, Index n) {
  PolicyFileData d;
  d.type = "rbf";
  d.inputs = {"x", "v", "dtheta", "sin(theta)", "cos(theta)", "q[1]", "true", "-y", "_z"};
  d.inputs.resize(static_cast<std::size_t>(D));
  d.max_control = positiveVector(rng, E);
  d.parameters["centres"] = randomMatrix(rng, n, D);
  d.parameters["targets"] = randomMatrix(rng, n, E);
  d.parameters["log_hyper"] = randomMatrix(rng, D + 2, E);
  d.parameters["centres"](0, 0) = -0.0;
  d.parameters["targets"](0, 0) = std::numeric_limits<double>::denorm_min();
  d.parameters["log_hyper"](0, 0) = 1e300;
  return d;
}

}  // namespace

TEST_CASE("formatPolicyYaml writes the documented layout with exact numbers", "[io]") {
  PolicyFileData d;
  d.type = "linear";
  d.inputs = {"x", "sin(theta)", "q[1]", "true"};
  d.max_control = Vec(2);
  d.max_control << 10.0, 2.5;
  d.parameters["weights"].resize(2, 4);
  d.parameters["weights"] << 0.5, -0.0, 2.0, 1e-300,  //
      0.1, 3.0, -4.0, 1.0 / 3.0;
  d.parameters["bias"] = Mat(2, 1);
  d.parameters["bias"] << 0.0, -1.25;
  CHECK(formatPolicyYaml(d, policyFileLayouts()) ==
        "# pilco policy file\n"
        "type: linear\n"
        "inputs: [x, sin(theta), \"q[1]\", \"true\"]\n"
        "max_control: [10, 2.5]\n"
        "weights:\n"
        "  - [0.5, -0.0, 2, 1e-300]\n"
        "  - [0.1, 3, -4, 0.3333333333333333]\n"
        "bias: [0, -1.25]\n");
}

TEST_CASE("the example rbf file is read with every field in place", "[io]") {
  const PolicyFileData d = parse(join(rbfLines()));
  CHECK(d.type == "rbf");
  CHECK(d.inputs == std::vector<std::string>{"x", "v"});
  REQUIRE(d.max_control.size() == 1);
  CHECK(d.max_control(0) == 10.0);
  REQUIRE(d.parameter("centres").rows() == 2);
  REQUIRE(d.parameter("centres").cols() == 2);
  CHECK(d.parameter("centres")(0, 0) == 0.5);
  CHECK(d.parameter("centres")(0, 1) == 1.0);
  CHECK(d.parameter("centres")(1, 0) == -1.0);
  CHECK(d.parameter("centres")(1, 1) == 2.0);
  REQUIRE(d.parameter("targets").rows() == 2);
  REQUIRE(d.parameter("targets").cols() == 1);
  CHECK(d.parameter("targets")(1, 0) == 4.0);
  REQUIRE(d.parameter("log_hyper").rows() == 4);
  REQUIRE(d.parameter("log_hyper").cols() == 1);
  CHECK(d.parameter("log_hyper")(3, 0) == -4.6);
  CHECK(d.parameters.count("weights") == 0);
  CHECK(d.parameters.count("bias") == 0);
}

TEST_CASE("rbf policies with random values round-trip bit for bit", "[io]") {
  Rng rng(21);
  for (const auto& [D, E, n] : {std::tuple<Index, Index, Index>{1, 1, 1}, {5, 1, 10}, {9, 3, 25}}) {
    const PolicyFileData d = randomRbf(rng, D, E, n);
    requireSamePolicy(parse(formatPolicyYaml(d, policyFileLayouts())), d);
  }
  ScratchDirectory dir;
  const PolicyFileData d = randomRbf(rng, 5, 2, 7);
  writePolicyFile(dir / "policy.yaml", d, policyFileLayouts());
  requireSamePolicy(readPolicyFile(dir / "policy.yaml", policyFileLayouts()), d);
  CHECK(dir.entries() == std::vector<std::string>{"policy.yaml"});
}

TEST_CASE("linear policies with random values round-trip bit for bit", "[io]") {
  Rng rng(22);
  PolicyFileData d;
  d.type = "linear";
  d.inputs = {"x", "v", "dtheta", "theta"};
  d.parameters["weights"] = randomMatrix(rng, 2, 4);
  d.parameters["bias"] = randomMatrix(rng, 2, 1);
  d.parameters["bias"](1) = -0.0;
  requireSamePolicy(parse(formatPolicyYaml(d, policyFileLayouts())), d);  // unsquashed
  d.max_control = positiveVector(rng, 2);
  ScratchDirectory dir;
  writePolicyFile(dir / "linear.yaml", d, policyFileLayouts());
  requireSamePolicy(readPolicyFile(dir / "linear.yaml", policyFileLayouts()), d);
}

TEST_CASE("any YAML spelling of the structure is read, keys in any order", "[io]") {
  const PolicyFileData d = parse(
      "bias: [1]\n"
      "weights: [[1, 2e-3]]\n"
      "type: 'linear'\n"
      "inputs:\n  - \"x\"\n  - v\n"
      "max_control: [ ]\n");
  CHECK(d.type == "linear");
  CHECK(d.inputs == std::vector<std::string>{"x", "v"});
  CHECK(d.max_control.size() == 0);
  REQUIRE(d.parameter("weights").rows() == 1);
  REQUIRE(d.parameter("weights").cols() == 2);
  CHECK(d.parameter("weights")(0, 1) == 2e-3);
  CHECK(d.parameter("bias")(0) == 1.0);
}

TEST_CASE("the reader rejects rows of the wrong length with their position", "[io]") {
  REQUIRE_THROWS_MATCHES(parse(withLine(rbfLines(), 7, "  - [-1, 2, 3]")), InvalidArgument,
                         Message("policy.yaml:7:5: field 'centres': row 2 has 3 numbers, expected 2 (one per input)"));
  REQUIRE_THROWS_MATCHES(parse(withLine(rbfLines(), 10, "  - [4, 5]")), InvalidArgument,
                         Message("policy.yaml:10:5: field 'targets': row 2 has 2 numbers, expected 1 (as in row 1)"));
  REQUIRE_THROWS_MATCHES(
      parse(withLine(rbfLines(), 12, "  - [0.1, 0.3]")), InvalidArgument,
      Message("policy.yaml:12:5: field 'log_hyper': row 1 has 2 numbers, expected 1 (one per column of 'targets')"));
  REQUIRE_THROWS_MATCHES(parse(withLine(linearLines(), 5, "  - [0.5, -1, 3]")), InvalidArgument,
                         Message("policy.yaml:5:5: field 'weights': row 1 has 3 numbers, expected 2 (one per input)"));
}

TEST_CASE("the reader rejects inconsistent row counts and lengths across fields", "[io]") {
  REQUIRE_THROWS_MATCHES(parse(without(rbfLines(), 10, 10)), InvalidArgument,
                         Message("policy.yaml:9:3: field 'targets': 1 row, expected 2 (one per row of 'centres')"));
  REQUIRE_THROWS_MATCHES(
      parse(without(rbfLines(), 15, 15)), InvalidArgument,
      Message("policy.yaml:12:3: field 'log_hyper': 3 rows, expected 4 (2 log length-scales, the log signal std and "
              "the log noise std)"));
  REQUIRE_THROWS_MATCHES(parse(withLine(linearLines(), 6, "bias: [0.25, 1]")), InvalidArgument,
                         Message("policy.yaml:6:7: field 'bias': 2 numbers, expected 1 (one per row of 'weights')"));
  REQUIRE_THROWS_MATCHES(
      parse(withLine(rbfLines(), 4, "max_control: [10, 5]")), InvalidArgument,
      Message("policy.yaml:4:14: field 'max_control': 2 numbers, expected 0 (unsquashed) or 1 (one per control "
              "output)"));
  REQUIRE_THROWS_MATCHES(parse(withLine(without(rbfLines(), 6, 7), 5, "centres: []")), InvalidArgument,
                         Message("policy.yaml:5:10: field 'centres': at least one row is required (one per basis "
                                 "function)"));
  std::vector<std::string> noWeights = linearLines();
  noWeights[3] = "weights: []";
  noWeights.erase(noWeights.begin() + 4);
  REQUIRE_THROWS_MATCHES(parse(join(noWeights)), InvalidArgument,
                         Message("policy.yaml:4:10: field 'weights': at least one row is required (one per control "
                                 "output)"));
  std::vector<std::string> noOutputs = rbfLines();
  noOutputs[8] = "  - []";
  noOutputs[9] = "  - []";
  REQUIRE_THROWS_MATCHES(
      parse(join(noOutputs)), InvalidArgument,
      Message("policy.yaml:9:5: field 'targets': row 1 has 0 numbers, expected at least 1 (one per control output)"));
}

TEST_CASE("the reader rejects unknown, duplicate, missing and misplaced keys", "[io]") {
  REQUIRE_THROWS_MATCHES(parse(withExtra(rbfLines(), "colour: blue")), InvalidArgument,
                         Message("policy.yaml:16:1: field 'colour': unknown field; allowed here: type, inputs, "
                                 "max_control, centres, targets, log_hyper"));
  REQUIRE_THROWS_MATCHES(parse(withExtra(rbfLines(), "type: rbf")), InvalidArgument,
                         Message("policy.yaml:16:1: field 'type': appears twice"));
  REQUIRE_THROWS_MATCHES(parse(withExtra(rbfLines(), "bias: [0]")), InvalidArgument,
                         Message("policy.yaml:16:1: field 'bias': unknown field; allowed here: type, inputs, "
                                 "max_control, centres, targets, log_hyper"));
  REQUIRE_THROWS_MATCHES(parse(withExtra(linearLines(), "centres: [[1, 2]]")), InvalidArgument,
                         Message("policy.yaml:7:1: field 'centres': unknown field; allowed here: type, inputs, "
                                 "max_control, weights, bias"));
  REQUIRE_THROWS_MATCHES(parse(without(rbfLines(), 8, 10)), InvalidArgument,
                         Message("policy.yaml:2:1: field 'targets': missing required field (n rows of E numbers; a "
                                 "list of rows, each a list of numbers)"));
  REQUIRE_THROWS_MATCHES(parse(without(linearLines(), 6, 6)), InvalidArgument,
                         Message("policy.yaml:1:1: field 'bias': missing required field (E numbers; a list of "
                                 "numbers)"));
  REQUIRE_THROWS_MATCHES(parse(without(rbfLines(), 4, 4)), InvalidArgument,
                         Message("policy.yaml:2:1: field 'max_control': missing required field (squashing "
                                 "amplitudes, one per control output; [] for an unsquashed policy; a list of "
                                 "numbers)"));
  REQUIRE_THROWS_MATCHES(parse(without(rbfLines(), 3, 3)), InvalidArgument,
                         Message("policy.yaml:2:1: field 'inputs': missing required field (the policy's input "
                                 "variables, in order (the scenario's indices.policy_inputs); a list of at least one "
                                 "name)"));
  REQUIRE_THROWS_MATCHES(parse(without(rbfLines(), 2, 2)), InvalidArgument,
                         Message("policy.yaml:2:1: field 'type': missing required field (the component type; one "
                                 "of: linear, rbf)"));
  REQUIRE_THROWS_MATCHES(parse(withLine(rbfLines(), 2, "type: tanh")), InvalidArgument,
                         Message("policy.yaml:2:7: field 'type': unknown type 'tanh'; known types: linear, rbf"));
  REQUIRE_THROWS_MATCHES(parse(withLine(rbfLines(), 2, "type: [rbf]")), InvalidArgument,
                         Message("policy.yaml:2:7: field 'type': expected one of: linear, rbf, got a list"));
}

TEST_CASE("the reader rejects values of the wrong kind", "[io]") {
  REQUIRE_THROWS_MATCHES(parse(withLine(rbfLines(), 3, "inputs: x")), InvalidArgument,
                         Message("policy.yaml:3:9: field 'inputs': expected a list of at least one name, got 'x'"));
  REQUIRE_THROWS_MATCHES(parse(withLine(rbfLines(), 3, "inputs: [x, [v]]")), InvalidArgument,
                         Message("policy.yaml:3:13: field 'inputs': entry 2: expected a name, got a list"));
  REQUIRE_THROWS_MATCHES(parse(withLine(rbfLines(), 4, "max_control: 10")), InvalidArgument,
                         Message("policy.yaml:4:14: field 'max_control': expected a list of numbers, got '10'"));
  REQUIRE_THROWS_MATCHES(parse(withLine(rbfLines(), 4, "max_control:")), InvalidArgument,
                         MessageContains("field 'max_control': expected a list of numbers"));
  REQUIRE_THROWS_MATCHES(parse(withLine(rbfLines(), 4, "max_control: [\"10\"]")), InvalidArgument,
                         Message("policy.yaml:4:15: field 'max_control': entry 1: expected a number > 0, got the "
                                 "quoted string '10'"));
  REQUIRE_THROWS_MATCHES(parse(withLine(rbfLines(), 4, "max_control: [[10]]")), InvalidArgument,
                         Message("policy.yaml:4:15: field 'max_control': entry 1: expected a number > 0, got a list"));
  REQUIRE_THROWS_MATCHES(parse(withLine(rbfLines(), 6, "  - 7")), InvalidArgument,
                         Message("policy.yaml:6:5: field 'centres': row 1: expected a list of numbers, got '7'"));
  REQUIRE_THROWS_MATCHES(parse(withLine(without(rbfLines(), 6, 7), 5, "centres: {a: 1}")), InvalidArgument,
                         Message("policy.yaml:5:10: field 'centres': expected a list of rows, each a list of "
                                 "numbers, got a mapping"));
  REQUIRE_THROWS_MATCHES(parse(withLine(rbfLines(), 6, "  - [0.5, abc]")), InvalidArgument,
                         Message("policy.yaml:6:11: field 'centres': row 1, entry 2: expected a number, got 'abc'"));
  REQUIRE_THROWS_MATCHES(parse(withLine(rbfLines(), 6, "  - [0.5, 1e999]")), InvalidArgument,
                         Message("policy.yaml:6:11: field 'centres': row 1, entry 2: expected a number, got "
                                 "'1e999'"));
}

TEST_CASE("the reader reads numbers as they look: no leading zeros, tags respected", "[io]") {
  REQUIRE_THROWS_MATCHES(parse(withLine(rbfLines(), 4, "max_control: [010]")), InvalidArgument,
                         Message("policy.yaml:4:15: field 'max_control': entry 1: '010' has a leading zero (octal "
                                 "to some YAML readers); write it without"));
  REQUIRE_THROWS_MATCHES(parse(withLine(rbfLines(), 4, "max_control: [!!str 10]")), InvalidArgument,
                         Message("policy.yaml:4:15: field 'max_control': entry 1: expected a number > 0, got '10' "
                                 "tagged !!str"));
  CHECK(parse(withLine(rbfLines(), 4, "max_control: [!!float 10]")).max_control(0) == 10.0);
  CHECK(parse(withLine(rbfLines(), 4, "max_control: [0.5]")).max_control(0) == 0.5);
}

TEST_CASE("the reader rejects non-finite numbers", "[io]") {
  for (const std::string bad : {".nan", ".NaN", ".inf", "-.Inf", "+.INF", "nan", "inf", "-infinity"}) {
    INFO(bad);
    REQUIRE_THROWS_MATCHES(parse(withLine(rbfLines(), 9, "  - [" + bad + "]")), InvalidArgument,
                           Message("policy.yaml:9:6: field 'targets': row 1, entry 1: expected a number, got '" +
                                   bad + "'"));
  }
  REQUIRE_THROWS_MATCHES(parse(withLine(linearLines(), 6, "bias: [.nan]")), InvalidArgument,
                         Message("policy.yaml:6:8: field 'bias': entry 1: expected a number, got '.nan'"));
}

TEST_CASE("the reader checks the input names and the squashing amplitudes", "[io]") {
  REQUIRE_THROWS_MATCHES(parse(withLine(rbfLines(), 3, "inputs: [x, \"a b\"]")), InvalidArgument,
                         Message("policy.yaml:3:13: field 'inputs': entry 2: invalid name 'a b' (allowed: letters, "
                                 "digits and _ . ( ) [ ] -)"));
  REQUIRE_THROWS_MATCHES(parse(withLine(rbfLines(), 3, "inputs: [x, x]")), InvalidArgument,
                         Message("policy.yaml:3:13: field 'inputs': entry 2: duplicate name 'x'"));
  REQUIRE_THROWS_MATCHES(parse(withLine(rbfLines(), 3, "inputs: []")), InvalidArgument,
                         Message("policy.yaml:3:9: field 'inputs': expected a list of at least one name, got 0 items"));
  REQUIRE_THROWS_MATCHES(parse(withLine(rbfLines(), 4, "max_control: [0]")), InvalidArgument,
                         Message("policy.yaml:4:15: field 'max_control': entry 1: expected a number > 0, got '0'"));
  REQUIRE_THROWS_MATCHES(parse(withLine(rbfLines(), 4, "max_control: [-3]")), InvalidArgument,
                         Message("policy.yaml:4:15: field 'max_control': entry 1: expected a number > 0, got '-3'"));
}

TEST_CASE("the reader rejects invalid YAML and documents that are not one mapping", "[io]") {
  REQUIRE_THROWS_MATCHES(parse(withLine(rbfLines(), 3, "inputs: [x, v")), InvalidArgument,
                         MessageContains("malformed YAML: end of sequence flow not found"));
  REQUIRE_THROWS_MATCHES(parse(withLine(rbfLines(), 3, "inputs: [x, v")), InvalidArgument,
                         MessageContains("policy.yaml:"));
  for (const std::string empty : {"", "# nothing\n", "~\n"}) {
    REQUIRE_THROWS_MATCHES(parse(empty), InvalidArgument,
                           Message("policy.yaml: empty document, expected a mapping with the keys type, inputs, "
                                   "max_control, weights, bias, centres, targets, log_hyper"));
  }
  REQUIRE_THROWS_MATCHES(parse("- type\n- rbf\n"), InvalidArgument,
                         MessageContains("policy.yaml:1:1: expected a mapping with the keys"));
  REQUIRE_THROWS_MATCHES(parse(join(rbfLines()) + "---\n" + join(rbfLines())), InvalidArgument,
                         MessageContains("a second YAML document; the file holds exactly one"));
  REQUIRE_THROWS_MATCHES(parse(withExtra(rbfLines(), "[a]: 1")), InvalidArgument,
                         Message("policy.yaml:16:1: the top level: keys must be plain names"));
}

TEST_CASE("the writer rejects inconsistent or non-finite data", "[io]") {
  Rng rng(23);
  PolicyFileData d = randomRbf(rng, 3, 2, 4);
  PolicyFileData bad = d;
  bad.parameters["log_hyper"].conservativeResize(4, 2);
  REQUIRE_THROWS_MATCHES(formatPolicyYaml(bad, policyFileLayouts()), InvalidArgument,
                         Message("policy data: field 'log_hyper': 4 rows, expected 5 (3 log length-scales, the log "
                                 "signal std and the log noise std)"));
  bad = d;
  bad.parameters["log_hyper"].conservativeResize(5, 1);
  REQUIRE_THROWS_MATCHES(formatPolicyYaml(bad, policyFileLayouts()), InvalidArgument,
                         Message("policy data: field 'log_hyper': row 1 has 1 number, expected 2 (one per column of "
                                 "'targets')"));
  bad = d;
  bad.parameters["targets"].conservativeResize(3, 2);
  REQUIRE_THROWS_MATCHES(formatPolicyYaml(bad, policyFileLayouts()), InvalidArgument,
                         Message("policy data: field 'targets': 3 rows, expected 4 (one per row of 'centres')"));
  bad = d;
  bad.parameters["centres"].conservativeResize(4, 2);
  REQUIRE_THROWS_MATCHES(formatPolicyYaml(bad, policyFileLayouts()), InvalidArgument,
                         Message("policy data: field 'centres': row 1 has 2 numbers, expected 3 (one per input)"));
  bad = d;
  bad.parameters["targets"](1, 0) = std::numeric_limits<double>::quiet_NaN();
  REQUIRE_THROWS_MATCHES(formatPolicyYaml(bad, policyFileLayouts()), InvalidArgument,
                         Message("policy data: field 'targets': row 2, entry 1: nan is not allowed (numbers must be "
                                 "finite)"));
  bad = d;
  bad.max_control(1) = std::numeric_limits<double>::infinity();
  REQUIRE_THROWS_MATCHES(formatPolicyYaml(bad, policyFileLayouts()), InvalidArgument,
                         Message("policy data: field 'max_control': entry 2: inf is not allowed (numbers must be "
                                 "finite)"));
  bad = d;
  bad.parameters["bias"] = Vec::Zero(2);
  REQUIRE_THROWS_MATCHES(formatPolicyYaml(bad, policyFileLayouts()), InvalidArgument,
                         Message("policy data: field 'bias': must be empty for type 'rbf'"));
  bad = d;
  bad.type = "tanh";
  REQUIRE_THROWS_MATCHES(formatPolicyYaml(bad, policyFileLayouts()), InvalidArgument,
                         Message("policy data: field 'type': expected 'linear' or 'rbf', got 'tanh'"));
  bad = d;
  bad.inputs[1] = "a: b";
  REQUIRE_THROWS_MATCHES(formatPolicyYaml(bad, policyFileLayouts()), InvalidArgument,
                         MessageContains("policy data: field 'inputs': entry 2: invalid name 'a: b'"));

  PolicyFileData linear;
  linear.type = "linear";
  linear.inputs = {"x"};
  linear.parameters["weights"] = Mat::Ones(1, 1);
  linear.parameters["bias"] = Vec::Zero(1);
  linear.parameters["centres"] = Mat::Ones(1, 1);
  REQUIRE_THROWS_MATCHES(formatPolicyYaml(linear, policyFileLayouts()), InvalidArgument,
                         Message("policy data: field 'centres': must be empty for type 'linear'"));

  ScratchDirectory dir;
  const fs::path target = dir / "policy.yaml";
  REQUIRE_THROWS_MATCHES(writePolicyFile(target, linear, policyFileLayouts()), InvalidArgument,
                         Message("policy file '" + target.string() + "': field 'centres': must be empty for type "
                                 "'linear'"));
  CHECK(dir.entries().empty());
}

TEST_CASE("readPolicyFile names the file in its messages and reports a missing file as IoError", "[io]") {
  ScratchDirectory dir;
  REQUIRE_THROWS_MATCHES(readPolicyFile(dir / "none.yaml", policyFileLayouts()), IoError,
                         Message("cannot open '" + (dir / "none.yaml").string() + "': No such file or directory"));
  writePlain(dir / "p.yaml", join(withLine(rbfLines(), 7, "  - [-1, 2, 3]")));
  REQUIRE_THROWS_MATCHES(readPolicyFile(dir / "p.yaml", policyFileLayouts()), InvalidArgument,
                         Message((dir / "p.yaml").string() +
                                 ":7:5: field 'centres': row 2 has 3 numbers, expected 2 (one per input)"));
}

TEST_CASE("any declared layout is read and written: the type's keys, extents and messages", "[io]") {
  using Rule = PolicyFileExtent::Rule;
  // A made-up type beside the registered ones: its section has a gain matrix (E x D), an
  // offset list (E) and a table of D + 1 rows with as many columns as the gain has rows.
  std::vector<PolicyFileLayout> layouts(policyFileLayouts().begin(), policyFileLayouts().end());
  layouts.push_back({.type = "made_up",
                     .fields = {{.key = "gain",
                                 .description = "E rows of D numbers",
                                 .rows = {.reason = "one per control output"},
                                 .columns = {.rule = Rule::Inputs, .reason = "one per input"}},
                                {.key = "offset",
                                 .description = "E numbers",
                                 .numbers = true,
                                 .rows = {.rule = Rule::RowsOf, .key = "gain", .reason = "one per row of 'gain'"}},
                                {.key = "table",
                                 .description = "D + 1 rows of E numbers",
                                 .rows = {.rule = Rule::Inputs, .offset = 1, .reason = "{D} inputs and one more"},
                                 .columns = {.rule = Rule::RowsOf, .key = "gain", .reason = "one per row of 'gain'"}}},
                     .controlsKey = "gain"});
  PolicyFileData d;
  d.type = "made_up";
  d.inputs = {"x", "v"};
  d.max_control = Vec::Constant(1, 2.0);
  d.parameters["gain"] = (Mat(1, 2) << 0.5, -0.0).finished();
  d.parameters["offset"] = Mat::Constant(1, 1, 0.25);
  d.parameters["table"] = (Mat(3, 1) << 1.0, 2.0, 1e-300).finished();
  const std::string text = formatPolicyYaml(d, layouts);
  CHECK(text ==
        "# pilco policy file\n"
        "type: made_up\n"
        "inputs: [x, v]\n"
        "max_control: [2]\n"
        "gain:\n"
        "  - [0.5, -0.0]\n"
        "offset: [0.25]\n"
        "table:\n"
        "  - [1]\n"
        "  - [2]\n"
        "  - [1e-300]\n");
  requireSamePolicy(parsePolicyYaml(text, "p.yaml", layouts), d);

  PolicyFileData bad = d;
  bad.parameters["table"].conservativeResize(2, 1);
  REQUIRE_THROWS_MATCHES(formatPolicyYaml(bad, layouts), InvalidArgument,
                         Message("policy data: field 'table': 2 rows, expected 3 (2 inputs and one more)"));
  bad = d;
  bad.parameters["offset"] = Mat::Zero(2, 1);
  REQUIRE_THROWS_MATCHES(formatPolicyYaml(bad, layouts), InvalidArgument,
                         Message("policy data: field 'offset': 2 numbers, expected 1 (one per row of 'gain')"));
  bad = d;
  bad.parameters["centres"] = Mat::Ones(1, 2);
  REQUIRE_THROWS_MATCHES(formatPolicyYaml(bad, layouts), InvalidArgument,
                         Message("policy data: field 'centres': must be empty for type 'made_up'"));
  REQUIRE_THROWS_MATCHES(parsePolicyYaml(text + "bias: [1]\n", "p.yaml", layouts), InvalidArgument,
                         Message("p.yaml:12:1: field 'bias': unknown field; allowed here: type, inputs, max_control, gain, "
                                 "offset, table"));
  REQUIRE_THROWS_MATCHES(parsePolicyYaml("type: mlp\n", "p.yaml", layouts), InvalidArgument,
                         Message("p.yaml:1:7: field 'type': unknown type 'mlp'; known types: linear, made_up, rbf"));
  // The registered types alone do not know the made-up one.
  REQUIRE_THROWS_MATCHES(parsePolicyYaml(text, "p.yaml", policyFileLayouts()), InvalidArgument,
                         MessageContains("field 'type': unknown type 'made_up'; known types: linear, rbf"));
  const std::vector<std::string> keys = policyFileKeys(layouts);
  CHECK(keys == std::vector<std::string>{"type", "inputs", "max_control", "weights", "bias", "gain", "offset",
                                         "table", "centres", "targets", "log_hyper"});
}
