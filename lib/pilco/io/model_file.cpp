#include "pilco/io/model_file.hpp"

#include <yaml-cpp/yaml.h>

#include <array>
#include <cmath>
#include <functional>
#include <stdexcept>
#include <unordered_set>

#include "pilco/core/error.hpp"
#include "pilco/io/atomic_file.hpp"
#include "pilco/io/number_text.hpp"
#include "pilco/io/internal/file_reading.hpp"
#include "pilco/io/internal/yaml_text.hpp"
#include "pilco/io/spec.hpp"
#include "pilco/io/trajectory_file.hpp"

namespace pilco {
namespace {

/// The numeric members of a diagnostics entry, in file order.
struct DiagnosticsNumber {
  std::string_view key;
  double ModelOutputDiagnostics::*member;
  bool nonNegative;  // a std, a ratio or a time; the objectives may have either sign
};
const std::array<DiagnosticsNumber, 6> kDiagnosticsNumbers = {{
    {"noise_std", &ModelOutputDiagnostics::noise_std, true},
    {"signal_std", &ModelOutputDiagnostics::signal_std, true},
    {"signal_to_noise", &ModelOutputDiagnostics::signal_to_noise, true},
    {"objective_before", &ModelOutputDiagnostics::objective_before, false},
    {"objective_after", &ModelOutputDiagnostics::objective_after, false},
    {"seconds", &ModelOutputDiagnostics::seconds, true},
}};

using file_reading::count;
using file_reading::entryText;
using file_reading::inQuotes;
using file_reading::lead;
using file_reading::rowText;

std::string setText(std::size_t s) { return "set " + std::to_string(s + 1); }


/// The start of a message about `field`. `entry` >= 0 points at that row, set or entry of the
/// field's list, -1 at the field as a whole; a non-empty `key` at that key of a diagnostics
/// entry. Used for the position in a file; the writer names only the field.
using Where = std::function<std::string(std::string_view field, int entry, std::string_view key)>;

int position(std::size_t i) { return static_cast<int>(i); }
int position(Index i) { return static_cast<int>(i); }

// ------------------------------------------------------------------------------------------
// The rules on the values, shared by the writer and the reader (the reader checks the syntax
// and the row lengths while parsing, where it knows the position of every row).
// ------------------------------------------------------------------------------------------

std::string notFinite(double value) { return formatShortest(value) + " is not allowed (numbers must be finite)"; }

/// `set` >= 0: the matrix is that inducing set (named in messages, and the position).
void checkFinite(const Mat& a, std::string_view field, int set, const Where& at) {
  const std::string prefix = set >= 0 ? setText(static_cast<std::size_t>(set)) : std::string();
  for (Index i = 0; i < a.rows(); ++i) {
    for (Index j = 0; j < a.cols(); ++j) {
      if (!std::isfinite(a(i, j))) {
        throw InvalidArgument(at(field, set >= 0 ? set : position(i), "") + lead(prefix, ", ") + rowText(i) + ", " +
                              entryText(static_cast<std::size_t>(j)) + ": " + notFinite(a(i, j)));
      }
    }
  }
}

void checkColumns(const Mat& a, std::string_view field, Index expected, std::string_view reason, int set,
                  const Where& at) {
  if (a.rows() > 0 && a.cols() != expected) {
    const std::string prefix = set >= 0 ? setText(static_cast<std::size_t>(set)) : std::string();
    throw InvalidArgument(at(field, set >= 0 ? set : 0, "") + lead(prefix, ", ") + "row 1 has " +
                          count(a.cols(), "number", "numbers") + ", expected " + std::to_string(expected) + " (" +
                          std::string(reason) + ")");
  }
}

void checkRows(const Mat& a, std::string_view field, Index expected, std::string_view reason, const Where& at) {
  if (a.rows() != expected) {
    throw InvalidArgument(at(field, -1, "") + count(a.rows(), "row", "rows") + ", expected " +
                          std::to_string(expected) + " (" + std::string(reason) + ")");
  }
}

void checkNames(const std::vector<std::string>& names, std::string_view field, std::string_view noun,
                const Where& at) {
  if (names.empty()) throw InvalidArgument(at(field, -1, "") + "at least one " + std::string(noun) + " is required");
  std::unordered_set<std::string_view> seen;
  for (std::size_t i = 0; i < names.size(); ++i) {
    const std::string where = at(field, position(i), "") + entryText(i) + ": ";
    if (!isValidColumnName(names[i])) {
      throw InvalidArgument(where + "invalid name " + inQuotes(names[i]) + " (allowed: " +
                            std::string(kColumnNameCharacters) + ")");
    }
    if (!seen.insert(names[i]).second) throw InvalidArgument(where + "duplicate name " + inQuotes(names[i]));
  }
}

void checkInducing(const ModelFileData& d, const Where& at) {
  const std::size_t sets = d.inducing_inputs.size();
  const std::size_t E = d.outputs.size();
  if (sets != 0 && sets != 1 && sets != E) {
    throw InvalidArgument(at("inducing_inputs", -1, "") + count(sets, "set", "sets") + ", expected " +
                          (E == 1 ? std::string("0 (full GP) or 1 (sparse GP)")
                                  : "0 (full GP), 1 (shared by all outputs) or " + std::to_string(E) +
                                        " (one per output)"));
  }
  const auto D = static_cast<Index>(d.inputs.size());
  for (std::size_t s = 0; s < sets; ++s) {
    const Mat& set = d.inducing_inputs[s];
    if (set.rows() == 0) {
      throw InvalidArgument(at("inducing_inputs", position(s), "") + setText(s) +
                            ": at least one row is required (one per inducing input)");
    }
    checkColumns(set, "inducing_inputs", D, "one per input", position(s), at);
    if (set.rows() != d.inducing_inputs.front().rows()) {
      throw InvalidArgument(at("inducing_inputs", position(s), "") + setText(s) + ": " +
                            count(set.rows(), "row", "rows") + ", expected " +
                            std::to_string(d.inducing_inputs.front().rows()) +
                            " (as in set 1: every set has the same number of inducing inputs)");
    }
    checkFinite(set, "inducing_inputs", position(s), at);
  }
}

/// Empty, or printable ASCII only; returns the offending character's index, or -1 if fine.
Index badStatusCharacter(const std::string& status) {
  for (std::size_t i = 0; i < status.size(); ++i) {
    const auto c = static_cast<unsigned char>(status[i]);
    if (c < 0x20 || c > 0x7e) return static_cast<Index>(i);
  }
  return -1;
}

/// An optimiser status: non-empty printable ASCII. `where` leads the message.
void checkStatus(const std::string& status, const std::string& where) {
  if (status.empty()) throw InvalidArgument(where + "empty, expected the optimiser's status");
  const Index bad = badStatusCharacter(status);
  if (bad >= 0) {
    throw InvalidArgument(where + "character " + std::to_string(bad + 1) +
                          " is not printable ASCII (allowed: characters ' ' to '~')");
  }
}

void checkDiagnostics(const ModelFileData& d, const Where& at) {
  if (d.diagnostics.empty()) return;
  if (d.diagnostics.size() != d.outputs.size()) {
    throw InvalidArgument(at("diagnostics", -1, "") + count(d.diagnostics.size(), "entry", "entries") +
                          ", expected 0 or " + std::to_string(d.outputs.size()) + " (one per output)");
  }
  for (std::size_t i = 0; i < d.diagnostics.size(); ++i) {
    const ModelOutputDiagnostics& g = d.diagnostics[i];
    const std::string entry = entryText(i);
    const auto where = [&](std::string_view key) {
      return at("diagnostics", position(i), key) + entry + ", " + std::string(key) + ": ";
    };
    if (g.output != d.outputs[i]) {
      throw InvalidArgument(where("output") + "expected " + inQuotes(d.outputs[i]) + " (" + entry +
                            " of 'outputs'), got " + inQuotes(g.output));
    }
    for (const DiagnosticsNumber& number : kDiagnosticsNumbers) {
      const double value = g.*number.member;
      if (!std::isfinite(value)) throw InvalidArgument(where(number.key) + notFinite(value));
      if (number.nonNegative && value < 0.0) {
        throw InvalidArgument(where(number.key) + formatShortest(value) + " is negative");
      }
    }
    if (g.iterations < 0) throw InvalidArgument(where("iterations") + std::to_string(g.iterations) + " is negative");
    checkStatus(g.status, where("status"));
  }
}

void checkInducingTraining(const ModelFileData& d, const Where& at) {
  if (!d.inducing_training) return;
  const InducingTraining& t = *d.inducing_training;
  const auto where = [&](std::string_view key) { return at("inducing_training", -1, key) + std::string(key) + ": "; };
  if (d.inducing_inputs.empty())
    throw InvalidArgument(at("inducing_training", -1, "") + "given for a full GP (no inducing inputs)");
  if (!std::isfinite(t.objective_before)) throw InvalidArgument(where("objective_before") + notFinite(t.objective_before));
  if (!std::isfinite(t.objective_after)) throw InvalidArgument(where("objective_after") + notFinite(t.objective_after));
  if (t.iterations < 0) throw InvalidArgument(where("iterations") + std::to_string(t.iterations) + " is negative");
  if (t.evaluations < 0) throw InvalidArgument(where("evaluations") + std::to_string(t.evaluations) + " is negative");
  checkStatus(t.status, where("status"));
  if (t.objective != "fitc" && t.objective != "vfe")
    throw InvalidArgument(where("objective") + inQuotes(t.objective) + " is neither fitc nor vfe");
}

void checkData(const ModelFileData& d, const Where& at) {
  checkNames(d.inputs, "inputs", "input", at);
  checkNames(d.outputs, "outputs", "output", at);
  const auto D = static_cast<Index>(d.inputs.size());
  const auto E = static_cast<Index>(d.outputs.size());

  checkRows(d.hyper_parameters, "hyper_parameters", D + 2,
            std::to_string(D) + " log length-scales, the log signal std and the log noise std", at);
  checkColumns(d.hyper_parameters, "hyper_parameters", E, "one per output", -1, at);
  if (d.training_inputs.rows() == 0) {
    throw InvalidArgument(at("training_inputs", -1, "") + "at least one row is required (one per training point)");
  }
  checkColumns(d.training_inputs, "training_inputs", D, "one per input", -1, at);
  checkRows(d.training_targets, "training_targets", d.training_inputs.rows(), "one per row of 'training_inputs'", at);
  checkColumns(d.training_targets, "training_targets", E, "one per output", -1, at);
  checkFinite(d.hyper_parameters, "hyper_parameters", -1, at);
  checkFinite(d.training_inputs, "training_inputs", -1, at);
  checkFinite(d.training_targets, "training_targets", -1, at);
  checkInducing(d, at);
  checkInducingTraining(d, at);

  if (!std::isfinite(d.training_seconds)) {
    throw InvalidArgument(at("training_seconds", -1, "") + notFinite(d.training_seconds));
  }
  if (d.training_seconds < 0.0) {
    throw InvalidArgument(at("training_seconds", -1, "") + formatShortest(d.training_seconds) + " is negative");
  }
  checkDiagnostics(d, at);
}

// ------------------------------------------------------------------------------------------
// Writing (one pass into one string, reserved up front: linear in the size of the file)
// ------------------------------------------------------------------------------------------

bool isLetter(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_'; }

/// A status is printable ASCII: plain when it is a word, otherwise double-quoted with '"' and
/// '\' escaped (the only characters that need it).
void appendStatus(std::string& out, const std::string& status) {
  bool plain = isLetter(status.front()) && !isYamlReservedWord(status);
  for (char c : status) plain = plain && (isLetter(c) || (c >= '0' && c <= '9'));
  if (plain) {
    out += status;
    return;
  }
  out += '"';
  for (char c : status) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  out += '"';
}

void appendNames(std::string& out, const std::vector<std::string>& names) {
  out += '[';
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i > 0) out += ", ";
    appendYamlName(out, names[i]);
  }
  out += "]\n";
}

void appendRows(std::string& out, const Mat& a, std::string_view indent) {
  for (Index i = 0; i < a.rows(); ++i) {
    out += indent;
    out += "- [";
    for (Index j = 0; j < a.cols(); ++j) {
      if (j > 0) out += ", ";
      appendYamlNumber(out, a(i, j));
    }
    out += "]\n";
  }
}

void appendDiagnostics(std::string& out, const ModelOutputDiagnostics& g) {
  out += "  - {output: ";
  appendYamlName(out, g.output);
  for (const DiagnosticsNumber& number : kDiagnosticsNumbers) {
    if (number.key == "seconds") {
      out += ", iterations: ";
      out += std::to_string(g.iterations);
      out += ", status: ";
      appendStatus(out, g.status);
    }
    out += ", ";
    out += number.key;
    out += ": ";
    appendYamlNumber(out, g.*number.member);
  }
  out += "}\n";
}

std::string format(const ModelFileData& d, std::string_view what) {
  checkData(d, [&](std::string_view field, int, std::string_view) {
    return std::string(what) + ": field " + inQuotes(field) + ": ";
  });

  // At most 26 characters per number ("-2.2250738585072014e-308, "), plus the row brackets.
  Index numbers = d.hyper_parameters.size() + d.training_inputs.size() + d.training_targets.size();
  Index rows = d.hyper_parameters.rows() + d.training_inputs.rows();
  for (const Mat& set : d.inducing_inputs) {
    numbers += set.size();
    rows += set.rows();
  }
  std::string out;
  out.reserve(static_cast<std::size_t>(26 * numbers + 10 * rows) + 400 * (d.diagnostics.size() + 2));

  out += "# pilco dynamics model\ninputs: ";
  appendNames(out, d.inputs);
  out += "outputs: ";
  appendNames(out, d.outputs);
  out += "hyper_parameters:\n";
  appendRows(out, d.hyper_parameters, "  ");
  out += "training_inputs:\n";
  appendRows(out, d.training_inputs, "  ");
  out += "training_targets:\n";
  appendRows(out, d.training_targets, "  ");
  if (d.inducing_inputs.empty()) {
    out += "inducing_inputs: []\n";
  } else {
    out += "inducing_inputs:\n";
    const bool shared = d.inducing_inputs.size() == 1;
    for (std::size_t s = 0; s < d.inducing_inputs.size(); ++s) {
      // The comment only helps a human reader; the YAML is the same without it.
      out += shared ? std::string("  - # shared by all outputs\n") : "  - # output " + d.outputs[s] + "\n";
      appendRows(out, d.inducing_inputs[s], "    ");
    }
  }
  out += "training_seconds: ";
  appendYamlNumber(out, d.training_seconds);
  out += '\n';
  if (d.inducing_training) {
    const InducingTraining& t = *d.inducing_training;
    out += "inducing_training: {objective_before: ";
    appendYamlNumber(out, t.objective_before);
    out += ", objective_after: ";
    appendYamlNumber(out, t.objective_after);
    out += ", iterations: " + std::to_string(t.iterations);
    out += ", evaluations: " + std::to_string(t.evaluations);
    out += ", status: ";
    appendStatus(out, t.status);
    if (t.objective != "fitc") {
      out += ", objective: ";
      out += t.objective;
    }
    out += "}\n";
  }
  if (d.diagnostics.empty()) {
    out += "diagnostics: []\n";
  } else {
    out += "diagnostics:\n";
    for (const ModelOutputDiagnostics& g : d.diagnostics) appendDiagnostics(out, g);
  }
  return out;
}

// ------------------------------------------------------------------------------------------
// Reading: the spec checks the structure, kinds and keys; the shapes that tie one field to
// another are checked here, on the validated document, at the positions of its nodes.
// ------------------------------------------------------------------------------------------

std::vector<std::string> keysOf(const spec::Node& object) {
  std::vector<std::string> keys;
  for (const spec::Property& p : object.properties) keys.push_back(p.name);
  return keys;
}

const spec::Node& propertySpec(const spec::Node& object, std::string_view key) {
  for (const spec::Property& p : object.properties)
    if (p.name == key) return *p.spec;
  throw std::logic_error("model file spec: no key " + std::string(key));
}

std::vector<std::string> namesOf(const YAML::Node& list) {
  std::vector<std::string> names;
  for (const YAML::Node& name : list) names.push_back(name.Scalar());
  return names;
}

/// The data of a document validated against modelFileSpec, once its shapes are checked.
ModelFileData dataOf(const std::string& source, const YAML::Node& root) {
  const Where where = [&](std::string_view field, int entry, std::string_view key) {
    return file_reading::atField(source, root, field, entry, key);
  };
  ModelFileData d;
  d.inputs = namesOf(root["inputs"]);
  d.outputs = namesOf(root["outputs"]);
  // Before the matrices, whose row lengths are checked against the numbers of names.
  checkNames(d.inputs, "inputs", "input", where);
  checkNames(d.outputs, "outputs", "output", where);
  const auto D = static_cast<Index>(d.inputs.size());
  const auto E = static_cast<Index>(d.outputs.size());

  using file_reading::matrix;
  d.hyper_parameters = matrix(source, "hyper_parameters", root["hyper_parameters"], E, "one per output");
  d.training_inputs = matrix(source, "training_inputs", root["training_inputs"], D, "one per input");
  d.training_targets = matrix(source, "training_targets", root["training_targets"], E, "one per output");
  for (const YAML::Node& set : root["inducing_inputs"]) {
    d.inducing_inputs.push_back(
        matrix(source, "inducing_inputs", set, D, "one per input", setText(d.inducing_inputs.size())));
  }

  if (const YAML::Node seconds = root["training_seconds"]) d.training_seconds = spec::numberOf(seconds);
  if (const YAML::Node t = root["inducing_training"]) {
    d.inducing_training = InducingTraining{spec::numberOf(t["objective_before"]),
                                           spec::numberOf(t["objective_after"]),
                                           static_cast<long>(spec::wholeNumberOf(t["iterations"])),
                                           static_cast<long>(spec::wholeNumberOf(t["evaluations"])),
                                           t["status"].Scalar()};
    if (const YAML::Node o = t["objective"]) d.inducing_training->objective = o.Scalar();
  }
  if (const YAML::Node list = root["diagnostics"]) {
    for (const YAML::Node& entry : list) {
      ModelOutputDiagnostics g;
      g.output = entry["output"].Scalar();
      for (const DiagnosticsNumber& n : kDiagnosticsNumbers) g.*n.member = spec::numberOf(entry[std::string(n.key)]);
      g.iterations = static_cast<long>(spec::wholeNumberOf(entry["iterations"]));
      g.status = entry["status"].Scalar();
      d.diagnostics.push_back(std::move(g));
    }
  }
  checkData(d, where);
  return d;
}

}  // namespace

std::string formatModelYaml(const ModelFileData& data) { return format(data, "model data"); }

void writeModelFile(const std::filesystem::path& path, const ModelFileData& data) {
  writeFileAtomically(path, format(data, "model file '" + path.string() + "'"));
}

ModelFileData parseModelYaml(std::string_view text, std::string_view sourceName) {
  const std::string source(sourceName);
  const spec::Node& format = *modelFileSpec();
  const YAML::Node root = file_reading::loadMapping(text, source, keysOf(format));
  (void)spec::validate(root, format, source);
  return dataOf(source, root);
}

std::vector<std::string> modelFileKeys() { return keysOf(*modelFileSpec()); }
std::vector<std::string> modelDiagnosticsKeys() {
  return keysOf(*propertySpec(*modelFileSpec(), "diagnostics").items);
}
std::vector<std::string> modelInducingTrainingKeys() {
  return keysOf(propertySpec(*modelFileSpec(), "inducing_training"));
}

spec::NodePtr modelFileSpec() {
  using namespace spec;
  static const NodePtr format = [] {
    const auto names = [](std::string description, std::string one) {
      return labelled("entry", expecting("a list of at least one name",
                                         array(std::move(description), expecting("a name", string(std::move(one))), 1)));
    };
    const auto status = [] { return expecting("a text", string("the optimiser's final status, e.g. Solve_Succeeded")); };
    // Messages about an entry that is no mapping list what it should hold.
    const auto record = [](std::string description, std::vector<Property> keys) {
      const NodePtr fields = object(std::move(description), std::move(keys));
      std::vector<std::string> keyNames;
      for (const Property& p : fields->properties) keyNames.push_back(p.name);
      return expecting("a mapping with the keys " + joinNames(keyNames), fields);
    };
    const NodePtr diagnosticsEntry = record(
        "how the training of one output's GP went",
        {required("output", expecting("a name", string("the output's name, as at the same place in 'outputs'"))),
         required("noise_std", number("exp(log noise std)")),
         required("signal_std", number("exp(log signal std)")),
         required("signal_to_noise", number("signal_std / noise_std")),
         required("objective_before", number("the penalised negative log marginal likelihood before the optimisation")),
         required("objective_after", number("the same after the optimisation")),
         required("iterations", wholeNumber("the optimiser's iterations")),
         required("status", status()),
         required("seconds", number("the wall-clock time of this output's optimisation"))});
    auto inducing = std::make_shared<Node>(*labelled(
        "set", expecting("a list of sets of inducing inputs ([] for a full GP)",
                         array("the FITC inducing inputs: [] for a full GP, 1 set shared by all outputs or one set "
                               "per output, each m rows of D numbers",
                               numberRows("a set of inducing inputs")))));
    inducing->inPlace = true;
    return object(
        "a pilco dynamics model file: a trained GP model (hyper-parameters, training set, optional FITC inducing "
        "inputs) with the diagnostics of its training",
        {required("inputs", names("the model's input names: the dynamics inputs, then the controls", "an input name")),
         required("outputs", names("the model's output names, the predicted variables", "an output name")),
         required("hyper_parameters", numberRows("D + 2 rows of E numbers: the log length-scales, the log signal "
                                                 "std and the log noise std, one column per output")),
         required("training_inputs", numberRows("n rows of D numbers, one per training point")),
         required("training_targets", numberRows("n rows of E numbers, one per training point")),
         required("inducing_inputs", inducing),
         optional("training_seconds", number("the total training time in seconds (0 when absent: unknown)")),
         optional("inducing_training",
                  record("FITC only: the optimisation of the inducing inputs (the FITC negative log evidence)",
                         {required("objective_before", number("the objective before the optimisation")),
                          required("objective_after", number("the objective after the optimisation")),
                          required("iterations", wholeNumber("the optimiser's iterations")),
                          required("evaluations", wholeNumber("the objective's evaluations")),
                          required("status", status()),
                          optional("objective", string("what the inducing inputs were trained to: fitc "
                                                       "(FITC's evidence) or vfe (the variational bound)",
                                                       {"fitc", "vfe"}, "fitc"))})),
         optional("diagnostics",
                  labelled("entry", expecting("a list of entries, one per output",
                                              array("[] or one entry per output, in the order of 'outputs'",
                                                    diagnosticsEntry))))});
  }();
  return format;
}

std::string modelFileJsonSchema() {
  return spec::toJsonSchema(*modelFileSpec(), "pilco dynamics model file",
                            "https://pilco.invalid/schemas/model.schema.json");
}

ModelFileData readModelFile(const std::filesystem::path& path) { return parseModelYaml(readFile(path, kMaxModelFileBytes), path.string()); }

}  // namespace pilco
