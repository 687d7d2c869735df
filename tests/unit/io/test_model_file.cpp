// Dynamics-model files: exact round trips of full and sparse models and the strict reader.
#include <limits>
#include <tuple>

#include "io_testing.hpp"
#include "pilco/core/error.hpp"
#include "pilco/io/atomic_file.hpp"
#include "pilco/io/model_file.hpp"

using namespace pilco;
using namespace pilco::test;
using Catch::Matchers::Message;

namespace {

const std::string kDiagnosticsX =
    "  - {output: x, noise_std: 0.01, signal_std: 2.5, signal_to_noise: 250, objective_before: 12.5, "
    "objective_after: -3.25, iterations: 42, status: Solve_Succeeded, seconds: 0.5}";
const std::string kDiagnosticsV =
    "  - {output: v, noise_std: 0.02, signal_std: 1, signal_to_noise: 50, objective_before: 8, "
    "objective_after: -1, iterations: 17, status: Maximum_Iterations_Exceeded, seconds: 0.25}";

/// A valid full-GP file (D = 3 inputs, E = 2 outputs, n = 3 training points), one entry per
/// line, so that tests can edit single lines; the line numbers are those of the messages.
std::vector<std::string> fullLines() {
  return {
      "# pilco dynamics model",  // 1
      "inputs: [x, v, u]",       // 2
      "outputs: [x, v]",         // 3
      "hyper_parameters:",       // 4
      "  - [0.1, 0.2]",          // 5
      "  - [0.3, 0.4]",          // 6
      "  - [-0.5, 0]",           // 7
      "  - [1, 1.5]",            // 8
      "  - [-4.6, -4]",          // 9
      "training_inputs:",        // 10
      "  - [0, 0, 1]",           // 11
      "  - [0.5, 1, -1]",        // 12
      "  - [1, -2, 0.25]",       // 13
      "training_targets:",       // 14
      "  - [0.1, 0.2]",          // 15
      "  - [0.3, 0.4]",          // 16
      "  - [0.5, 0.6]",          // 17
      "inducing_inputs: []",     // 18
      "training_seconds: 1.25",  // 19
      "diagnostics:",            // 20
      kDiagnosticsX,             // 21
      kDiagnosticsV,             // 22
  };
}

/// `lines` with line `number` (1-based) replaced by `replacement` (any number of lines).
std::vector<std::string> withLines(std::vector<std::string> lines, std::size_t number,
                                   const std::vector<std::string>& replacement) {
  lines.erase(lines.begin() + static_cast<std::ptrdiff_t>(number - 1));
  lines.insert(lines.begin() + static_cast<std::ptrdiff_t>(number - 1), replacement.begin(), replacement.end());
  return lines;
}

std::vector<std::string> withLine(std::vector<std::string> lines, std::size_t number, const std::string& replacement) {
  return withLines(std::move(lines), number, {replacement});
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

/// The full file with one shared set of two inducing inputs (lines 18-21; diagnostics at 24, 25).
std::vector<std::string> sharedLines() {
  return withLines(fullLines(), 18,
                   {"inducing_inputs:",            // 18
                    "  - # shared by all outputs",  // 19
                    "    - [0, 0, 0]",              // 20
                    "    - [1, 1, 1]"});            // 21
}

/// The full file with one set of two inducing inputs per output (lines 18-24).
std::vector<std::string> perOutputLines() {
  return withLines(fullLines(), 18,
                   {"inducing_inputs:",    // 18
                    "  - # output x",      // 19
                    "    - [0, 0, 0]",     // 20
                    "    - [1, 1, 1]",     // 21
                    "  - # output v",      // 22
                    "    - [2, 2, 2]",     // 23
                    "    - [-3, 3, 0.5]"}  // 24
  );
}

std::string join(const std::vector<std::string>& lines) {
  std::string text;
  for (const std::string& line : lines) text += line + "\n";
  return text;
}

/// The 1-based column of the first `part` in `line`, as a string for the expected messages.
std::string column(const std::string& line, const std::string& part) {
  const std::size_t found = line.find(part);
  REQUIRE(found != std::string::npos);
  return std::to_string(found + 1);
}

ModelFileData parse(const std::string& text) { return parseModelYaml(text, "model.yaml"); }
ModelFileData parse(const std::vector<std::string>& lines) { return parse(join(lines)); }

void requireSameModel(const ModelFileData& actual, const ModelFileData& expected) {
  CHECK(actual.inputs == expected.inputs);
  CHECK(actual.outputs == expected.outputs);
  requireBitEqual(actual.hyper_parameters, expected.hyper_parameters, "hyper_parameters");
  requireBitEqual(actual.training_inputs, expected.training_inputs, "training_inputs");
  requireBitEqual(actual.training_targets, expected.training_targets, "training_targets");
  REQUIRE(actual.inducing_inputs.size() == expected.inducing_inputs.size());
  for (std::size_t s = 0; s < expected.inducing_inputs.size(); ++s) {
    requireBitEqual(actual.inducing_inputs[s], expected.inducing_inputs[s], "inducing set " + std::to_string(s + 1));
  }
  CHECK(bits(actual.training_seconds) == bits(expected.training_seconds));
  REQUIRE(actual.inducing_training.has_value() == expected.inducing_training.has_value());
  if (expected.inducing_training) {
    const InducingTraining& a = *actual.inducing_training;
    const InducingTraining& e = *expected.inducing_training;
    CHECK(bits(a.objective_before) == bits(e.objective_before));
    CHECK(bits(a.objective_after) == bits(e.objective_after));
    CHECK(a.iterations == e.iterations);
    CHECK(a.evaluations == e.evaluations);
    CHECK(a.status == e.status);
    CHECK(a.objective == e.objective);
  }
  REQUIRE(actual.diagnostics.size() == expected.diagnostics.size());
  for (std::size_t i = 0; i < expected.diagnostics.size(); ++i) {
    const ModelOutputDiagnostics& a = actual.diagnostics[i];
    const ModelOutputDiagnostics& e = expected.diagnostics[i];
    INFO("diagnostics entry " << i + 1);
    CHECK(a.output == e.output);
    CHECK(bits(a.noise_std) == bits(e.noise_std));
    CHECK(bits(a.signal_std) == bits(e.signal_std));
    CHECK(bits(a.signal_to_noise) == bits(e.signal_to_noise));
    CHECK(bits(a.objective_before) == bits(e.objective_before));
    CHECK(bits(a.objective_after) == bits(e.objective_after));
    CHECK(a.iterations == e.iterations);
    CHECK(a.status == e.status);
    CHECK(bits(a.seconds) == bits(e.seconds));
  }
}

double nonNegative(Rng& rng) { return std::abs(randomDouble(rng)); }

/// Printable ASCII of random length 1..30, with the characters YAML treats specially.
std::string randomStatus(Rng& rng) {
  const auto length = 1 + static_cast<std::size_t>(rng.engine()() % 30);
  std::string status;
  for (std::size_t i = 0; i < length; ++i) status += static_cast<char>(' ' + rng.engine()() % 95);
  return status;
}

/// A model with random bits everywhere; `sets` inducing sets of m points.
ModelFileData randomModel(Rng& rng, Index D, Index E, Index n, std::size_t sets, Index m) {
  ModelFileData d;
  const std::vector<std::string> names = {"x",    "v", "dtheta", "sin(theta)", "cos(theta)", "q[1]",
                                          "true", "-y", "_z",    "u",          "u2",         "N"};
  d.inputs.assign(names.begin(), names.begin() + D);
  d.outputs.assign(names.rbegin(), names.rbegin() + E);
  d.hyper_parameters = randomMatrix(rng, D + 2, E);
  d.training_inputs = randomMatrix(rng, n, D);
  d.training_targets = randomMatrix(rng, n, E);
  for (std::size_t s = 0; s < sets; ++s) d.inducing_inputs.push_back(randomMatrix(rng, m, D));
  d.training_inputs(0, 0) = -0.0;
  d.training_targets(0, 0) = std::numeric_limits<double>::denorm_min();
  d.hyper_parameters(0, 0) = 1e300;
  d.training_seconds = nonNegative(rng);
  if (sets > 0) {
    d.inducing_training = InducingTraining{randomDouble(rng), randomDouble(rng),
                                           static_cast<long>(rng.engine()() >> 1),
                                           static_cast<long>(rng.engine()() >> 1), randomStatus(rng),
                                           (rng.engine()() & 1) != 0 ? "vfe" : "fitc"};
  }
  for (Index i = 0; i < E; ++i) {
    ModelOutputDiagnostics g;
    g.output = d.outputs[static_cast<std::size_t>(i)];
    g.noise_std = nonNegative(rng);
    g.signal_std = nonNegative(rng);
    g.signal_to_noise = nonNegative(rng);
    g.objective_before = randomDouble(rng);
    g.objective_after = randomDouble(rng);
    g.iterations = static_cast<long>(rng.engine()() >> 1);
    g.status = randomStatus(rng);
    g.seconds = nonNegative(rng);
    d.diagnostics.push_back(g);
  }
  d.diagnostics[0].status = "Solve_Succeeded";
  return d;
}

}  // namespace

TEST_CASE("formatModelYaml writes the documented layout with exact numbers", "[io][model_file]") {
  ModelFileData d;
  d.inputs = {"x", "sin(theta)", "u"};
  d.outputs = {"x", "true"};
  d.hyper_parameters.resize(5, 2);
  d.hyper_parameters << 0.1, -0.0,  //
      1e-300, 2.0,                  //
      1.0 / 3.0, 3.0,               //
      0.0, 1.5,                     //
      -4.5, -4.0;
  d.training_inputs.resize(1, 3);
  d.training_inputs << 0.0, 0.5, 1.0;
  d.training_targets.resize(1, 2);
  d.training_targets << 0.25, -1.0;
  d.inducing_inputs = {Mat(1, 3), Mat(1, 3)};
  d.inducing_inputs[0] << 1.0, 2.0, 2.0;
  d.inducing_inputs[1] << 4.0, 5.0, 6.0;
  d.training_seconds = 1.25;
  d.diagnostics = {{"x", 0.01, 2.5, 250.0, 12.5, -3.25, 42, "Solve_Succeeded", 0.5},
                   {"true", 1e-300, 1.0, 1e300, 8.0, -0.0, 0, "Error: \"bad\" \\ path", 0.0}};
  CHECK(formatModelYaml(d) ==
        "# pilco dynamics model\n"
        "inputs: [x, sin(theta), u]\n"
        "outputs: [x, \"true\"]\n"
        "hyper_parameters:\n"
        "  - [0.1, -0.0]\n"
        "  - [1e-300, 2]\n"
        "  - [0.3333333333333333, 3]\n"
        "  - [0, 1.5]\n"
        "  - [-4.5, -4]\n"
        "training_inputs:\n"
        "  - [0, 0.5, 1]\n"
        "training_targets:\n"
        "  - [0.25, -1]\n"
        "inducing_inputs:\n"
        "  - # output x\n"
        "    - [1, 2, 2]\n"
        "  - # output true\n"
        "    - [4, 5, 6]\n"
        "training_seconds: 1.25\n"
        "diagnostics:\n"
        "  - {output: x, noise_std: 0.01, signal_std: 2.5, signal_to_noise: 250, objective_before: 12.5, "
        "objective_after: -3.25, iterations: 42, status: Solve_Succeeded, seconds: 0.5}\n"
        "  - {output: \"true\", noise_std: 1e-300, signal_std: 1, signal_to_noise: 1e+300, objective_before: 8, "
        "objective_after: -0.0, iterations: 0, status: \"Error: \\\"bad\\\" \\\\ path\", seconds: 0}\n");

  d.inducing_inputs.resize(1);
  d.diagnostics.clear();
  d.training_seconds = 0.0;
  const std::string shared = formatModelYaml(d);
  CHECK(shared.find("inducing_inputs:\n  - # shared by all outputs\n    - [1, 2, 2]\ntraining_seconds: 0\n"
                    "diagnostics: []\n") != std::string::npos);
  d.inducing_inputs.clear();
  const std::string full = formatModelYaml(d);
  CHECK(full.find("  - [0.25, -1]\ninducing_inputs: []\ntraining_seconds: 0\ndiagnostics: []\n") != std::string::npos);
}

TEST_CASE("the example model files are read with every field in place", "[io][model_file]") {
  const ModelFileData d = parse(fullLines());
  CHECK(d.inputs == std::vector<std::string>{"x", "v", "u"});
  CHECK(d.outputs == std::vector<std::string>{"x", "v"});
  REQUIRE(d.hyper_parameters.rows() == 5);
  REQUIRE(d.hyper_parameters.cols() == 2);
  CHECK(d.hyper_parameters(0, 1) == 0.2);
  CHECK(d.hyper_parameters(4, 0) == -4.6);
  REQUIRE(d.training_inputs.rows() == 3);
  REQUIRE(d.training_inputs.cols() == 3);
  CHECK(d.training_inputs(1, 0) == 0.5);
  CHECK(d.training_inputs(2, 1) == -2.0);
  CHECK(d.training_inputs(2, 2) == 0.25);
  REQUIRE(d.training_targets.rows() == 3);
  REQUIRE(d.training_targets.cols() == 2);
  CHECK(d.training_targets(2, 1) == 0.6);
  CHECK(d.inducing_inputs.empty());
  CHECK(d.training_seconds == 1.25);
  REQUIRE(d.diagnostics.size() == 2);
  const ModelOutputDiagnostics& x = d.diagnostics[0];
  CHECK(x.output == "x");
  CHECK(x.noise_std == 0.01);
  CHECK(x.signal_std == 2.5);
  CHECK(x.signal_to_noise == 250.0);
  CHECK(x.objective_before == 12.5);
  CHECK(x.objective_after == -3.25);
  CHECK(x.iterations == 42);
  CHECK(x.status == "Solve_Succeeded");
  CHECK(x.seconds == 0.5);
  CHECK(d.diagnostics[1].output == "v");
  CHECK(d.diagnostics[1].iterations == 17);
  CHECK(d.diagnostics[1].status == "Maximum_Iterations_Exceeded");

  const ModelFileData shared = parse(sharedLines());
  REQUIRE(shared.inducing_inputs.size() == 1);
  REQUIRE(shared.inducing_inputs[0].rows() == 2);
  REQUIRE(shared.inducing_inputs[0].cols() == 3);
  CHECK(shared.inducing_inputs[0](1, 2) == 1.0);

  const ModelFileData perOutput = parse(perOutputLines());
  REQUIRE(perOutput.inducing_inputs.size() == 2);
  REQUIRE(perOutput.inducing_inputs[1].rows() == 2);
  REQUIRE(perOutput.inducing_inputs[1].cols() == 3);
  CHECK(perOutput.inducing_inputs[1](1, 0) == -3.0);
  CHECK(perOutput.inducing_inputs[1](1, 2) == 0.5);
}

TEST_CASE("full, shared-inducing and per-output-inducing models round-trip bit for bit", "[io][model_file]") {
  Rng rng(31);
  for (const auto& [D, E, n, sets, m] :
       {std::tuple<Index, Index, Index, std::size_t, Index>{1, 1, 1, 0, 0},
        {6, 4, 40, 0, 0},
        {1, 1, 1, 1, 1},
        {6, 4, 40, 1, 9},
        {6, 4, 40, 4, 9},
        {12, 3, 5, 3, 2}}) {
    INFO("D " << D << ", E " << E << ", n " << n << ", sets " << sets << ", m " << m);
    const ModelFileData d = randomModel(rng, D, E, n, sets, m);
    requireSameModel(parse(formatModelYaml(d)), d);
  }
  ScratchDirectory dir;
  const ModelFileData d = randomModel(rng, 5, 2, 17, 2, 4);
  writeModelFile(dir / "model.yaml", d);
  requireSameModel(readModelFile(dir / "model.yaml"), d);
  CHECK(dir.entries() == std::vector<std::string>{"model.yaml"});
}

TEST_CASE("a training set of the size of a long experiment round-trips", "[io][model_file]") {
  Rng rng(32);
  const ModelFileData d = randomModel(rng, 7, 4, 3000, 1, 300);
  requireSameModel(parse(formatModelYaml(d)), d);
}

TEST_CASE("training_seconds and diagnostics are optional", "[io][model_file]") {
  const ModelFileData bare = parse(without(fullLines(), 19, 22));
  CHECK(bare.training_seconds == 0.0);
  CHECK(bare.diagnostics.empty());
  CHECK(bare.training_targets.rows() == 3);
  const ModelFileData empty = parse(withLine(without(fullLines(), 21, 22), 20, "diagnostics: []"));
  CHECK(empty.diagnostics.empty());
  CHECK(empty.training_seconds == 1.25);
  // Without the diagnostics, the written file is read back the same.
  ModelFileData d = parse(fullLines());
  d.diagnostics.clear();
  requireSameModel(parse(formatModelYaml(d)), d);
}

TEST_CASE("the inducing inputs' training record is read and checked", "[io][model_file]") {
  const std::string record =
      "inducing_training: {objective_before: -3180.25, objective_after: -3239.75, iterations: 307, "
      "evaluations: 325, status: Stalled}";
  const ModelFileData d = parse(withExtra(sharedLines(), record));
  REQUIRE(d.inducing_training);
  CHECK(d.inducing_training->objective_before == -3180.25);
  CHECK(d.inducing_training->objective_after == -3239.75);
  CHECK(d.inducing_training->iterations == 307);
  CHECK(d.inducing_training->evaluations == 325);
  CHECK(d.inducing_training->status == "Stalled");
  CHECK(d.inducing_training->objective == "fitc");  // absent: FITC's evidence
  CHECK_FALSE(parse(sharedLines()).inducing_training);  // optional
  requireSameModel(parse(formatModelYaml(d)), d);
  // The variational bound is named, and a FITC record is written without the key, as before.
  std::string vfe = record;
  vfe.insert(vfe.size() - 1, ", objective: vfe");
  const ModelFileData dv = parse(withExtra(sharedLines(), vfe));
  CHECK(dv.inducing_training->objective == "vfe");
  CHECK(formatModelYaml(dv).find("status: Stalled, objective: vfe}") != std::string::npos);
  CHECK(formatModelYaml(d).find("objective:") == std::string::npos);
  requireSameModel(parse(formatModelYaml(dv)), dv);
  std::string badObjective = record;
  badObjective.insert(badObjective.size() - 1, ", objective: sgpr");
  CHECK_THROWS_WITH(parse(withExtra(sharedLines(), badObjective)), Catch::Contains("inducing_training.objective"));

  CHECK_THROWS_WITH(parse(withExtra(fullLines(), record)),
                    Catch::Contains("field 'inducing_training': given for a full GP"));
  std::string unknown = record;
  unknown.replace(unknown.find("evaluations"), 11, "evals");
  CHECK_THROWS_WITH(parse(withExtra(sharedLines(), unknown)), Catch::Contains("field 'inducing_training.evals': unknown field"));
  std::string missing = record;
  missing.erase(missing.find(", iterations: 307"), 17);
  CHECK_THROWS_WITH(parse(withExtra(sharedLines(), missing)), Catch::Contains("field 'inducing_training.iterations': missing required field"));
  std::string negative = record;
  negative.replace(negative.find("325"), 3, "-1");
  CHECK_THROWS_WITH(parse(withExtra(sharedLines(), negative)),
                    Catch::Contains("field 'inducing_training': evaluations: -1 is negative"));
  std::string notFinite = record;
  notFinite.replace(notFinite.find("-3239.75"), 8, ".nan");
  CHECK_THROWS_WITH(parse(withExtra(sharedLines(), notFinite)),
                    Catch::Contains("field 'inducing_training.objective_after': expected a number, got '.nan'"));
}

TEST_CASE("any YAML spelling of the model is read, keys in any order", "[io][model_file]") {
  const ModelFileData d = parse(
      "diagnostics:\n"
      "  - output: \"x\"\n"
      "    status: 'Solve Succeeded'\n"
      "    iterations: 3\n"
      "    noise_std: 1e-2\n    signal_std: 1\n    signal_to_noise: 100\n"
      "    objective_before: 1\n    objective_after: 0\n    seconds: 0\n"
      "inducing_inputs: [[[1, 2e-3]]]\n"
      "training_targets: [[5]]\n"
      "training_inputs: [[3, 4]]\n"
      "hyper_parameters: [[1], [2], [3], [4]]\n"
      "outputs:\n  - x\n"
      "inputs: ['x', u]\n");
  CHECK(d.inputs == std::vector<std::string>{"x", "u"});
  CHECK(d.outputs == std::vector<std::string>{"x"});
  REQUIRE(d.hyper_parameters.rows() == 4);
  CHECK(d.hyper_parameters(3, 0) == 4.0);
  CHECK(d.training_inputs(0, 1) == 4.0);
  CHECK(d.training_targets(0, 0) == 5.0);
  REQUIRE(d.inducing_inputs.size() == 1);
  CHECK(d.inducing_inputs[0](0, 1) == 2e-3);
  REQUIRE(d.diagnostics.size() == 1);
  CHECK(d.diagnostics[0].status == "Solve Succeeded");
  CHECK(d.diagnostics[0].noise_std == 0.01);
  CHECK(d.diagnostics[0].iterations == 3);
}

TEST_CASE("the model reader rejects rows of the wrong length with their position", "[io][model_file]") {
  REQUIRE_THROWS_MATCHES(
      parse(withLine(fullLines(), 5, "  - [0.1, 0.2, 0.3]")), InvalidArgument,
      Message("model.yaml:5:5: field 'hyper_parameters': row 1 has 3 numbers, expected 2 (one per output)"));
  REQUIRE_THROWS_MATCHES(
      parse(withLine(fullLines(), 12, "  - [0.5, 1]")), InvalidArgument,
      Message("model.yaml:12:5: field 'training_inputs': row 2 has 2 numbers, expected 3 (one per input)"));
  REQUIRE_THROWS_MATCHES(
      parse(withLine(fullLines(), 16, "  - [0.3]")), InvalidArgument,
      Message("model.yaml:16:5: field 'training_targets': row 2 has 1 number, expected 2 (one per output)"));
  REQUIRE_THROWS_MATCHES(
      parse(withLine(sharedLines(), 21, "    - [1, 1]")), InvalidArgument,
      Message("model.yaml:21:7: field 'inducing_inputs': set 1, row 2 has 2 numbers, expected 3 (one per input)"));
  REQUIRE_THROWS_MATCHES(
      parse(withLine(perOutputLines(), 23, "    - [2, 2, 2, 2]")), InvalidArgument,
      Message("model.yaml:23:7: field 'inducing_inputs': set 2, row 1 has 4 numbers, expected 3 (one per input)"));

  // A written file with D = 6: line 1 comment, 2 inputs, 3 outputs, 4 header, 5-12 the
  // D + 2 hyper-parameter rows, 13 header, so row 12 of the training inputs is on line 25.
  Rng rng(33);
  const ModelFileData d = randomModel(rng, 6, 4, 20, 0, 0);
  std::vector<std::string> lines;
  const std::string text = formatModelYaml(d);
  for (std::size_t start = 0; start < text.size();) {
    const std::size_t end = text.find('\n', start);
    lines.push_back(text.substr(start, end - start));
    start = end + 1;
  }
  REQUIRE(lines.at(12) == "training_inputs:");
  REQUIRE_THROWS_MATCHES(
      parse(withLine(lines, 25, "  - [1, 2, 3, 4, 5]")), InvalidArgument,
      Message("model.yaml:25:5: field 'training_inputs': row 12 has 5 numbers, expected 6 (one per input)"));
}

TEST_CASE("the model reader rejects inconsistent shapes across fields", "[io][model_file]") {
  REQUIRE_THROWS_MATCHES(parse(without(fullLines(), 9, 9)), InvalidArgument,
                         Message("model.yaml:5:3: field 'hyper_parameters': 4 rows, expected 5 (3 log length-scales, "
                                 "the log signal std and the log noise std)"));
  REQUIRE_THROWS_MATCHES(
      parse(without(fullLines(), 17, 17)), InvalidArgument,
      Message("model.yaml:15:3: field 'training_targets': 2 rows, expected 3 (one per row of 'training_inputs')"));
  std::vector<std::string> noTraining = without(fullLines(), 11, 17);
  noTraining[9] = "training_inputs: []";
  noTraining.insert(noTraining.begin() + 10, "training_targets: []");
  REQUIRE_THROWS_MATCHES(
      parse(noTraining), InvalidArgument,
      Message("model.yaml:10:18: field 'training_inputs': at least one row is required (one per training point)"));

  REQUIRE_THROWS_MATCHES(parse(withLine(fullLines(), 18, "inducing_inputs: [[[0, 0, 0]], [[1, 1, 1]], [[2, 2, 2]]]")),
                         InvalidArgument,
                         Message("model.yaml:18:18: field 'inducing_inputs': 3 sets, expected 0 (full GP), 1 (shared "
                                 "by all outputs) or 2 (one per output)"));
  REQUIRE_THROWS_MATCHES(
      parse(withLine(fullLines(), 18, "inducing_inputs: [[]]")), InvalidArgument,
      Message("model.yaml:18:19: field 'inducing_inputs': set 1: at least one row is required (one per inducing "
              "input)"));
  REQUIRE_THROWS_MATCHES(parse(withLine(fullLines(), 18, "inducing_inputs: [[[0, 0, 0], [1, 1, 1]], [[2, 2, 2]]]")),
                         InvalidArgument,
                         Message("model.yaml:18:43: field 'inducing_inputs': set 2: 1 row, expected 2 (as in set 1: "
                                 "every set has the same number of inducing inputs)"));

  REQUIRE_THROWS_MATCHES(parse(without(fullLines(), 22, 22)), InvalidArgument,
                         Message("model.yaml:21:3: field 'diagnostics': 1 entry, expected 0 or 2 (one per output)"));
  REQUIRE_THROWS_MATCHES(parse(withExtra(fullLines(), kDiagnosticsV)), InvalidArgument,
                         Message("model.yaml:21:3: field 'diagnostics': 3 entries, expected 0 or 2 (one per output)"));
  std::string wrongOutput = kDiagnosticsV;
  wrongOutput.replace(wrongOutput.find("output: v"), 9, "output: x");
  REQUIRE_THROWS_MATCHES(parse(withLine(fullLines(), 22, wrongOutput)), InvalidArgument,
                         Message("model.yaml:22:14: field 'diagnostics': entry 2, output: expected 'v' (entry 2 of "
                                 "'outputs'), got 'x'"));
  // Swapped entries: the order must be that of 'outputs'.
  REQUIRE_THROWS_MATCHES(parse(withLines(without(fullLines(), 22, 22), 21, {kDiagnosticsV, kDiagnosticsX})),
                         InvalidArgument,
                         Message("model.yaml:21:14: field 'diagnostics': entry 1, output: expected 'x' (entry 1 of "
                                 "'outputs'), got 'v'"));
}

TEST_CASE("the model reader rejects unknown, duplicate and missing keys", "[io][model_file]") {
  REQUIRE_THROWS_MATCHES(parse(withExtra(fullLines(), "colour: blue")), InvalidArgument,
                         Message("model.yaml:23:1: field 'colour': unknown field; allowed here: inputs, outputs, "
                                 "hyper_parameters, training_inputs, training_targets, inducing_inputs, "
                                 "training_seconds, inducing_training, diagnostics"));
  REQUIRE_THROWS_MATCHES(parse(withExtra(fullLines(), "training_seconds: 2")), InvalidArgument,
                         Message("model.yaml:23:1: field 'training_seconds': appears twice"));
  REQUIRE_THROWS_MATCHES(parse(without(fullLines(), 2, 2)), InvalidArgument,
                         Message("model.yaml:2:1: field 'inputs': missing required field (the model's input names: "
                                 "the dynamics inputs, then the controls; a list of at least one name)"));
  REQUIRE_THROWS_MATCHES(parse(without(fullLines(), 3, 3)), InvalidArgument,
                         Message("model.yaml:2:1: field 'outputs': missing required field (the model's output "
                                 "names, the predicted variables; a list of at least one name)"));
  REQUIRE_THROWS_MATCHES(parse(without(fullLines(), 4, 9)), InvalidArgument,
                         MessageContains("model.yaml:2:1: field 'hyper_parameters': missing required field (D + 2 "
                                         "rows of E numbers"));
  REQUIRE_THROWS_MATCHES(parse(without(fullLines(), 10, 13)), InvalidArgument,
                         Message("model.yaml:2:1: field 'training_inputs': missing required field (n rows of D "
                                 "numbers, one per training point; a list of rows, each a list of numbers)"));
  REQUIRE_THROWS_MATCHES(parse(without(fullLines(), 14, 17)), InvalidArgument,
                         Message("model.yaml:2:1: field 'training_targets': missing required field (n rows of E "
                                 "numbers, one per training point; a list of rows, each a list of numbers)"));
  REQUIRE_THROWS_MATCHES(parse(without(fullLines(), 18, 18)), InvalidArgument,
                         MessageContains("model.yaml:2:1: field 'inducing_inputs': missing required field (the "
                                         "FITC inducing inputs: [] for a full GP"));

  const std::string& line = kDiagnosticsX;
  std::string unknown = line;
  unknown.replace(unknown.find("status"), 6, "state");
  REQUIRE_THROWS_MATCHES(parse(withLine(fullLines(), 21, unknown)), InvalidArgument,
                         Message("model.yaml:21:" + column(unknown, "state") +
                                 ": field 'diagnostics': entry 1, state: unknown field (did you mean 'status'?); "
                                 "allowed here: output, noise_std, signal_std, signal_to_noise, objective_before, "
                                 "objective_after, iterations, status, seconds"));
  std::string duplicate = line;
  duplicate.replace(duplicate.find("seconds"), 7, "noise_std");
  REQUIRE_THROWS_MATCHES(parse(withLine(fullLines(), 21, duplicate)), InvalidArgument,
                         Message("model.yaml:21:" + std::to_string(duplicate.rfind("noise_std") + 1) +
                                 ": field 'diagnostics': entry 1, noise_std: appears twice"));
  std::string missing = line;
  missing.erase(missing.find(", iterations: 42"), 16);
  REQUIRE_THROWS_MATCHES(parse(withLine(fullLines(), 21, missing)), InvalidArgument,
                         Message("model.yaml:21:5: field 'diagnostics': entry 1, iterations: missing required field (the "
                                 "optimiser's iterations; a whole number)"));
}

TEST_CASE("the model reader rejects values of the wrong kind", "[io][model_file]") {
  REQUIRE_THROWS_MATCHES(parse(withLine(fullLines(), 2, "inputs: x")), InvalidArgument,
                         Message("model.yaml:2:9: field 'inputs': expected a list of at least one name, got 'x'"));
  REQUIRE_THROWS_MATCHES(parse(withLine(fullLines(), 3, "outputs: [x, [v]]")), InvalidArgument,
                         Message("model.yaml:3:14: field 'outputs': entry 2: expected a name, got a list"));
  REQUIRE_THROWS_MATCHES(parse(withLine(without(fullLines(), 5, 9), 4, "hyper_parameters: 3")), InvalidArgument,
                         Message("model.yaml:4:19: field 'hyper_parameters': expected a list of rows, each a "
                                 "list of numbers, got '3'"));
  REQUIRE_THROWS_MATCHES(parse(withLine(fullLines(), 11, "  - 7")), InvalidArgument,
                         Message("model.yaml:11:5: field 'training_inputs': row 1: expected a list of numbers, got '7'"));
  REQUIRE_THROWS_MATCHES(parse(withLine(fullLines(), 15, "  - [0.1, \"0.2\"]")), InvalidArgument,
                         Message("model.yaml:15:11: field 'training_targets': row 1, entry 2: expected a number, got "
                                 "the quoted string '0.2'"));
  REQUIRE_THROWS_MATCHES(parse(withLine(fullLines(), 15, "  - [0.1, abc]")), InvalidArgument,
                         Message("model.yaml:15:11: field 'training_targets': row 1, entry 2: expected a number, got 'abc'"));
  REQUIRE_THROWS_MATCHES(parse(withLine(fullLines(), 15, "  - [[0.1], 0.2]")), InvalidArgument,
                         Message("model.yaml:15:6: field 'training_targets': row 1, entry 1: expected a number, got a list"));
  REQUIRE_THROWS_MATCHES(parse(withLine(fullLines(), 15, "  - [1e999, 0.2]")), InvalidArgument,
                         Message("model.yaml:15:6: field 'training_targets': row 1, entry 1: expected a number, got "
                                 "'1e999'"));

  REQUIRE_THROWS_MATCHES(parse(withLine(fullLines(), 18, "inducing_inputs: {a: 1}")), InvalidArgument,
                         Message("model.yaml:18:18: field 'inducing_inputs': expected a list of sets of inducing "
                                 "inputs ([] for a full GP), got a mapping"));
  REQUIRE_THROWS_MATCHES(parse(withLine(fullLines(), 18, "inducing_inputs:")), InvalidArgument,
                         MessageContains("field 'inducing_inputs': expected a list of sets of inducing inputs"));
  REQUIRE_THROWS_MATCHES(parse(withLine(fullLines(), 18, "inducing_inputs: [5]")), InvalidArgument,
                         Message("model.yaml:18:19: field 'inducing_inputs': set 1: expected a list of rows, each a "
                                 "list of numbers, got '5'"));
  REQUIRE_THROWS_MATCHES(parse(withLine(fullLines(), 18, "inducing_inputs: [[5]]")), InvalidArgument,
                         Message("model.yaml:18:20: field 'inducing_inputs': set 1, row 1: expected a list of "
                                 "numbers, got '5'"));
  REQUIRE_THROWS_MATCHES(parse(withLine(perOutputLines(), 24, "    - [-3, 3, x]")), InvalidArgument,
                         Message("model.yaml:24:15: field 'inducing_inputs': set 2, row 2, entry 3: expected a "
                                 "number, got 'x'"));

  REQUIRE_THROWS_MATCHES(parse(withLine(fullLines(), 19, "training_seconds: [1]")), InvalidArgument,
                         Message("model.yaml:19:19: field 'training_seconds': expected a number, got a list"));
  REQUIRE_THROWS_MATCHES(parse(withLine(fullLines(), 19, "training_seconds: fast")), InvalidArgument,
                         Message("model.yaml:19:19: field 'training_seconds': expected a number, got 'fast'"));
  REQUIRE_THROWS_MATCHES(parse(withLine(fullLines(), 19, "training_seconds:")), InvalidArgument,
                         MessageContains("field 'training_seconds': expected a number"));

  REQUIRE_THROWS_MATCHES(parse(withLines(without(fullLines(), 21, 22), 20, {"diagnostics: 5"})), InvalidArgument,
                         Message("model.yaml:20:14: field 'diagnostics': expected a list of entries, one per output, got '5'"));
  REQUIRE_THROWS_MATCHES(parse(withLine(fullLines(), 21, "  - 5")), InvalidArgument,
                         Message("model.yaml:21:5: field 'diagnostics': entry 1: expected a mapping with the keys "
                                 "output, noise_std, signal_std, signal_to_noise, objective_before, objective_after, "
                                 "iterations, status, seconds, got '5'"));
  REQUIRE_THROWS_MATCHES(parse(withLine(fullLines(), 21, "  - {[a]: 1}")), InvalidArgument,
                         Message("model.yaml:21:6: field 'diagnostics': entry 1: keys must be plain names"));

  // One value of the first diagnostics entry replaced: {original, replacement, text at the reported
  // column, message after "entry 1, "}.
  const std::vector<std::tuple<std::string, std::string, std::string, std::string>> cases = {
      {"output: x", "output: [x]", "[x]", "output: expected a name, got a list"},
      {"noise_std: 0.01", "noise_std: abc", "abc", "noise_std: expected a number, got 'abc'"},
      {"signal_std: 2.5", "signal_std: '2.5'", "'2.5'", "signal_std: expected a number, got the quoted string '2.5'"},
      {"iterations: 42", "iterations: 4.5", "4.5", "iterations: expected a whole number, got '4.5'"},
      {"iterations: 42", "iterations: 1e3", "1e3", "iterations: expected a whole number, got '1e3'"},
      {"iterations: 42", "iterations: \"42\"", "\"42\"",
       "iterations: expected a whole number, got the quoted string '42'"},
      {"iterations: 42", "iterations: [42]", "[42]", "iterations: expected a whole number, got a list"},
      {"iterations: 42", "iterations: 99999999999999999999", "9999",
       "iterations: expected a whole number, got '99999999999999999999', out of range"},
      {"status: Solve_Succeeded", "status: [ok]", "[ok]", "status: expected a text, got a list"},
  };
  for (const auto& [original, replacement, at, message] : cases) {
    INFO(replacement);
    std::string line = kDiagnosticsX;
    line.replace(line.find(original), original.size(), replacement);
    REQUIRE_THROWS_MATCHES(parse(withLine(fullLines(), 21, line)), InvalidArgument,
                           Message("model.yaml:21:" + column(line, at) + ": field 'diagnostics': entry 1, " + message));
  }
}

TEST_CASE("the model reader rejects non-finite numbers everywhere", "[io][model_file]") {
  for (const std::string bad : {".nan", ".NaN", ".inf", "-.Inf", "+.INF", "nan", "inf", "-infinity"}) {
    INFO(bad);
    const std::string notAllowed = "expected a number, got '" + bad + "'";
    REQUIRE_THROWS_MATCHES(parse(withLine(fullLines(), 8, "  - [1, " + bad + "]")), InvalidArgument,
                           Message("model.yaml:8:9: field 'hyper_parameters': row 4, entry 2: " + notAllowed));
    REQUIRE_THROWS_MATCHES(parse(withLine(fullLines(), 13, "  - [" + bad + ", -2, 0.25]")), InvalidArgument,
                           Message("model.yaml:13:6: field 'training_inputs': row 3, entry 1: " + notAllowed));
    REQUIRE_THROWS_MATCHES(parse(withLine(fullLines(), 17, "  - [0.5, " + bad + "]")), InvalidArgument,
                           Message("model.yaml:17:11: field 'training_targets': row 3, entry 2: " + notAllowed));
    REQUIRE_THROWS_MATCHES(parse(withLine(sharedLines(), 20, "    - [0, 0, " + bad + "]")), InvalidArgument,
                           Message("model.yaml:20:14: field 'inducing_inputs': set 1, row 1, entry 3: " + notAllowed));
    REQUIRE_THROWS_MATCHES(parse(withLine(fullLines(), 19, "training_seconds: " + bad)), InvalidArgument,
                           Message("model.yaml:19:19: field 'training_seconds': " + notAllowed));
    std::string line = kDiagnosticsV;
    line.replace(line.find("objective_after: -1"), 19, "objective_after: " + bad);
    REQUIRE_THROWS_MATCHES(parse(withLine(fullLines(), 22, line)), InvalidArgument,
                           Message("model.yaml:22:" + std::to_string(line.find(bad) + 1) +
                                   ": field 'diagnostics': entry 2, objective_after: " + notAllowed));
  }
}

TEST_CASE("the model reader checks names, signs and statuses", "[io][model_file]") {
  REQUIRE_THROWS_MATCHES(parse(withLine(fullLines(), 2, "inputs: [x, \"a b\", u]")), InvalidArgument,
                         Message("model.yaml:2:13: field 'inputs': entry 2: invalid name 'a b' (allowed: letters, "
                                 "digits and _ . ( ) [ ] -)"));
  REQUIRE_THROWS_MATCHES(parse(withLine(fullLines(), 2, "inputs: [x, v, x]")), InvalidArgument,
                         Message("model.yaml:2:16: field 'inputs': entry 3: duplicate name 'x'"));
  REQUIRE_THROWS_MATCHES(parse(withLine(fullLines(), 3, "outputs: [v, v]")), InvalidArgument,
                         Message("model.yaml:3:14: field 'outputs': entry 2: duplicate name 'v'"));
  REQUIRE_THROWS_MATCHES(parse(withLine(fullLines(), 3, "outputs: []")), InvalidArgument,
                         Message("model.yaml:3:10: field 'outputs': expected a list of at least one name, got 0 items"));
  REQUIRE_THROWS_MATCHES(parse(withLine(fullLines(), 2, "inputs: []")), InvalidArgument,
                         Message("model.yaml:2:9: field 'inputs': expected a list of at least one name, got 0 items"));
  REQUIRE_THROWS_MATCHES(parse(withLine(fullLines(), 19, "training_seconds: -1")), InvalidArgument,
                         Message("model.yaml:19:19: field 'training_seconds': -1 is negative"));

  const std::vector<std::tuple<std::string, std::string, std::string, std::string>> cases = {
      {"noise_std: 0.01", "noise_std: -0.01", "-0.01", "noise_std: -0.01 is negative"},
      {"signal_std: 2.5", "signal_std: -2.5", "-2.5", "signal_std: -2.5 is negative"},
      {"signal_to_noise: 250", "signal_to_noise: -250", "-250", "signal_to_noise: -250 is negative"},
      {"seconds: 0.5", "seconds: -1e-9", "-1e-9", "seconds: -1e-09 is negative"},
      {"iterations: 42", "iterations: -3", "-3, status", "iterations: -3 is negative"},
      {"status: Solve_Succeeded", "status: ''", "''", "status: empty, expected the optimiser's status"},
      {"status: Solve_Succeeded", "status: \"ok\\tthen\"", "\"ok", "status: character 3 is not printable ASCII "
                                                                   "(allowed: characters ' ' to '~')"},
  };
  for (const auto& [original, replacement, at, message] : cases) {
    INFO(replacement);
    std::string line = kDiagnosticsX;
    line.replace(line.find(original), original.size(), replacement);
    REQUIRE_THROWS_MATCHES(parse(withLine(fullLines(), 21, line)), InvalidArgument,
                           Message("model.yaml:21:" + column(line, at) + ": field 'diagnostics': entry 1, " + message));
  }
  // The objectives may have either sign, and -0.0 is not negative.
  std::string line = kDiagnosticsX;
  line.replace(line.find("objective_before: 12.5"), 22, "objective_before: -12.5");
  line.replace(line.find("seconds: 0.5"), 12, "seconds: -0.0");
  const ModelFileData d = parse(withLine(fullLines(), 21, line));
  CHECK(d.diagnostics[0].objective_before == -12.5);
  CHECK(std::signbit(d.diagnostics[0].seconds));
}

TEST_CASE("the model reader rejects invalid YAML and documents that are not one mapping", "[io][model_file]") {
  REQUIRE_THROWS_MATCHES(parse(withLine(fullLines(), 2, "inputs: [x, v")), InvalidArgument,
                         MessageContains("malformed YAML: end of sequence flow not found"));
  REQUIRE_THROWS_MATCHES(parse(withLine(fullLines(), 2, "inputs: [x, v")), InvalidArgument,
                         MessageContains("model.yaml:"));
  for (const std::string empty : {"", "# nothing\n", "~\n"}) {
    REQUIRE_THROWS_MATCHES(parse(empty), InvalidArgument,
                           Message("model.yaml: empty document, expected a mapping with the keys inputs, outputs, "
                                   "hyper_parameters, training_inputs, training_targets, inducing_inputs, "
                                   "training_seconds, inducing_training, diagnostics"));
  }
  REQUIRE_THROWS_MATCHES(parse("- inputs\n- outputs\n"), InvalidArgument,
                         MessageContains("model.yaml:1:1: expected a mapping with the keys inputs, outputs"));
  REQUIRE_THROWS_MATCHES(parse(join(fullLines()) + "---\n" + join(fullLines())), InvalidArgument,
                         MessageContains("a second YAML document; the file holds exactly one"));
  REQUIRE_THROWS_MATCHES(parse(withExtra(fullLines(), "[a]: 1")), InvalidArgument,
                         Message("model.yaml:23:1: the top level: keys must be plain names"));
}

TEST_CASE("the model writer rejects inconsistent or non-finite data", "[io][model_file]") {
  Rng rng(34);
  const ModelFileData d = randomModel(rng, 3, 2, 4, 2, 3);
  const auto rejects = [](const ModelFileData& bad, const std::string& message) {
    REQUIRE_THROWS_MATCHES(formatModelYaml(bad), InvalidArgument, Message("model data: field " + message));
  };
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  constexpr double inf = std::numeric_limits<double>::infinity();

  ModelFileData bad = d;
  bad.inputs[1] = "a: b";
  rejects(bad, "'inputs': entry 2: invalid name 'a: b' (allowed: letters, digits and _ . ( ) [ ] -)");
  bad = d;
  bad.outputs[1] = bad.outputs[0];
  rejects(bad, "'outputs': entry 2: duplicate name '" + d.outputs[0] + "'");
  bad = d;
  bad.hyper_parameters.conservativeResize(4, 2);
  rejects(bad, "'hyper_parameters': 4 rows, expected 5 (3 log length-scales, the log signal std and the log noise "
               "std)");
  bad = d;
  bad.hyper_parameters.conservativeResize(5, 1);
  rejects(bad, "'hyper_parameters': row 1 has 1 number, expected 2 (one per output)");
  bad = d;
  bad.training_inputs.resize(0, 3);
  bad.training_targets.resize(0, 2);
  rejects(bad, "'training_inputs': at least one row is required (one per training point)");
  bad = d;
  bad.training_inputs.conservativeResize(4, 2);
  rejects(bad, "'training_inputs': row 1 has 2 numbers, expected 3 (one per input)");
  bad = d;
  bad.training_targets.conservativeResize(3, 2);
  rejects(bad, "'training_targets': 3 rows, expected 4 (one per row of 'training_inputs')");
  bad = d;
  bad.training_targets.conservativeResize(4, 3);
  rejects(bad, "'training_targets': row 1 has 3 numbers, expected 2 (one per output)");
  bad = d;
  bad.inducing_inputs.push_back(d.inducing_inputs[0]);
  rejects(bad, "'inducing_inputs': 3 sets, expected 0 (full GP), 1 (shared by all outputs) or 2 (one per output)");
  bad = d;
  bad.inducing_inputs[1].conservativeResize(3, 2);
  rejects(bad, "'inducing_inputs': set 2, row 1 has 2 numbers, expected 3 (one per input)");
  bad = d;
  bad.inducing_inputs[1].conservativeResize(2, 3);
  rejects(bad, "'inducing_inputs': set 2: 2 rows, expected 3 (as in set 1: every set has the same number of "
               "inducing inputs)");
  bad = d;
  bad.inducing_inputs[0].resize(0, 3);
  rejects(bad, "'inducing_inputs': set 1: at least one row is required (one per inducing input)");

  bad = d;
  bad.hyper_parameters(4, 1) = nan;
  rejects(bad, "'hyper_parameters': row 5, entry 2: nan is not allowed (numbers must be finite)");
  bad = d;
  bad.training_inputs(3, 0) = -inf;
  rejects(bad, "'training_inputs': row 4, entry 1: -inf is not allowed (numbers must be finite)");
  bad = d;
  bad.training_targets(1, 1) = inf;
  rejects(bad, "'training_targets': row 2, entry 2: inf is not allowed (numbers must be finite)");
  bad = d;
  bad.inducing_inputs[1](2, 2) = nan;
  rejects(bad, "'inducing_inputs': set 2, row 3, entry 3: nan is not allowed (numbers must be finite)");
  bad = d;
  bad.training_seconds = inf;
  rejects(bad, "'training_seconds': inf is not allowed (numbers must be finite)");
  bad = d;
  bad.training_seconds = -2.0;
  rejects(bad, "'training_seconds': -2 is negative");

  bad = d;
  bad.diagnostics.pop_back();
  rejects(bad, "'diagnostics': 1 entry, expected 0 or 2 (one per output)");
  bad = d;
  bad.diagnostics[1].output = "elsewhere";
  rejects(bad, "'diagnostics': entry 2, output: expected '" + d.outputs[1] + "' (entry 2 of 'outputs'), got "
               "'elsewhere'");
  bad = d;
  bad.diagnostics[0].objective_before = nan;
  rejects(bad, "'diagnostics': entry 1, objective_before: nan is not allowed (numbers must be finite)");
  bad = d;
  bad.diagnostics[1].noise_std = -1.0;
  rejects(bad, "'diagnostics': entry 2, noise_std: -1 is negative");
  bad = d;
  bad.diagnostics[1].iterations = -1;
  rejects(bad, "'diagnostics': entry 2, iterations: -1 is negative");
  bad = d;
  bad.diagnostics[0].status.clear();
  rejects(bad, "'diagnostics': entry 1, status: empty, expected the optimiser's status");
  bad = d;
  bad.diagnostics[0].status = "line\nbreak";
  rejects(bad, "'diagnostics': entry 1, status: character 5 is not printable ASCII (allowed: characters ' ' to '~')");
  bad = d;
  bad.diagnostics[0].status = "caf\xc3\xa9";
  rejects(bad, "'diagnostics': entry 1, status: character 4 is not printable ASCII (allowed: characters ' ' to '~')");

  ModelFileData single = randomModel(rng, 2, 1, 3, 2, 2);
  rejects(single, "'inducing_inputs': 2 sets, expected 0 (full GP) or 1 (sparse GP)");

  ScratchDirectory dir;
  const fs::path target = dir / "model.yaml";
  REQUIRE_THROWS_MATCHES(writeModelFile(target, single), InvalidArgument,
                         Message("model file '" + target.string() + "': field 'inducing_inputs': 2 sets, expected 0 "
                                 "(full GP) or 1 (sparse GP)"));
  CHECK(dir.entries().empty());
}

TEST_CASE("readModelFile names the file in its messages and reports a missing file as IoError", "[io][model_file]") {
  ScratchDirectory dir;
  REQUIRE_THROWS_MATCHES(readModelFile(dir / "none.yaml"), IoError,
                         Message("cannot open '" + (dir / "none.yaml").string() + "': No such file or directory"));
  writePlain(dir / "m.yaml", join(withLine(fullLines(), 12, "  - [0.5, 1]")));
  REQUIRE_THROWS_MATCHES(readModelFile(dir / "m.yaml"), InvalidArgument,
                         Message((dir / "m.yaml").string() +
                                 ":12:5: field 'training_inputs': row 2 has 2 numbers, expected 3 (one per input)"));
}

TEST_CASE("the reader reads the seed corpus and refuses every broken model file", "[io][model_file]") {
  // The same files the model schema's tests validate: what the schema accepts or rejects, the
  // reader does too.
  const fs::path data = fs::path(PILCO_REFERENCE_DIR).parent_path();
  std::size_t good = 0;
  for (const auto& entry : fs::directory_iterator(data.parent_path() / "fuzz" / "corpus" / "model_file")) {
    INFO(entry.path().string());
    CHECK_NOTHROW(readModelFile(entry.path()));
    ++good;
  }
  CHECK(good >= 4);
  std::size_t broken = 0;
  for (const auto& entry : fs::directory_iterator(data / "broken_models")) {
    INFO(entry.path().string());
    REQUIRE_THROWS_MATCHES(readModelFile(entry.path()), InvalidArgument, MessageContains(entry.path().string() + ":"));
    ++broken;
  }
  CHECK(broken >= 5);
}
