#include "pilco/io/policy_file.hpp"

#include <yaml-cpp/yaml.h>

#include <array>
#include <cmath>
#include <functional>
#include <unordered_set>

#include "pilco/core/error.hpp"
#include "pilco/io/atomic_file.hpp"
#include "pilco/io/number_text.hpp"
#include "pilco/io/internal/strict_yaml.hpp"
#include "pilco/io/internal/yaml_text.hpp"
#include "pilco/io/trajectory_file.hpp"

namespace pilco {
namespace {

constexpr std::array<std::string_view, 8> kKeys = {"type",    "inputs",  "max_control", "weights",
                                                   "bias",    "centres", "targets",     "log_hyper"};
constexpr std::array<std::string_view, 2> kLinearKeys = {"weights", "bias"};
constexpr std::array<std::string_view, 3> kRbfKeys = {"centres", "targets", "log_hyper"};

using strict_yaml::contains;
using strict_yaml::count;
using strict_yaml::entryText;
using strict_yaml::inQuotes;
using strict_yaml::rowText;

/// The start of a message about `field`; `entry` >= 0 points at that row or entry of the
/// field's list (used for the position in a file), -1 at the field as a whole.
using Where = std::function<std::string(std::string_view field, int entry)>;


void checkFinite(const Mat& a, std::string_view field, const Where& at) {
  for (Index i = 0; i < a.rows(); ++i) {
    for (Index j = 0; j < a.cols(); ++j) {
      if (!std::isfinite(a(i, j))) {
        throw InvalidArgument(at(field, static_cast<int>(i)) + rowText(i) + ", " + entryText(j) + ": " +
                              formatShortest(a(i, j)) + " is not allowed (numbers must be finite)");
      }
    }
  }
}

void checkFinite(const Vec& v, std::string_view field, const Where& at) {
  for (Index i = 0; i < v.size(); ++i) {
    if (!std::isfinite(v(i))) {
      throw InvalidArgument(at(field, static_cast<int>(i)) + entryText(i) + ": " + formatShortest(v(i)) +
                            " is not allowed (numbers must be finite)");
    }
  }
}

void checkColumns(const Mat& a, std::string_view field, Index expected, std::string_view reason, const Where& at) {
  if (a.rows() > 0 && a.cols() != expected) {
    throw InvalidArgument(at(field, 0) + "row 1 has " + count(a.cols(), "number") + ", expected " +
                          std::to_string(expected) + " (" + std::string(reason) + ")");
  }
}

void checkRows(const Mat& a, std::string_view field, Index expected, std::string_view reason, const Where& at) {
  if (a.rows() != expected) {
    throw InvalidArgument(at(field, -1) + count(a.rows(), "row") + ", expected " + std::to_string(expected) +
                          " (" + std::string(reason) + ")");
  }
}

void requireEmpty(const Mat& a, std::string_view field, std::string_view type, const Where& at) {
  if (a.size() != 0) throw InvalidArgument(at(field, -1) + "must be empty for type " + inQuotes(type));
}

void checkInputs(const std::vector<std::string>& inputs, const Where& at) {
  if (inputs.empty()) throw InvalidArgument(at("inputs", -1) + "at least one input is required");
  std::unordered_set<std::string_view> seen;
  for (std::size_t i = 0; i < inputs.size(); ++i) {
    const std::string where = at("inputs", static_cast<int>(i)) + entryText(static_cast<Index>(i)) + ": ";
    if (!isValidColumnName(inputs[i])) {
      throw InvalidArgument(where + "invalid name " + inQuotes(inputs[i]) + " (allowed: " +
                            std::string(kColumnNameCharacters) + ")");
    }
    if (!seen.insert(inputs[i]).second) throw InvalidArgument(where + "duplicate name " + inQuotes(inputs[i]));
  }
}

/// Every rule of the file format that concerns the values themselves (shared by the writer
/// and the reader; the reader checks the syntax and the row lengths while parsing).
void checkData(const PolicyFileData& d, const Where& at) {
  const bool linear = d.type == "linear";
  if (!linear && d.type != "rbf") {
    throw InvalidArgument(at("type", -1) + "expected 'linear' or 'rbf', got " + inQuotes(d.type));
  }
  checkInputs(d.inputs, at);
  const auto D = static_cast<Index>(d.inputs.size());

  Index E = 0;
  if (linear) {
    requireEmpty(d.centres, "centres", d.type, at);
    requireEmpty(d.targets, "targets", d.type, at);
    requireEmpty(d.log_hyper, "log_hyper", d.type, at);
    if (d.weights.rows() == 0) {
      throw InvalidArgument(at("weights", -1) + "at least one row is required (one per control output)");
    }
    checkColumns(d.weights, "weights", D, "one per input", at);
    E = d.weights.rows();
    if (d.bias.size() != E) {
      throw InvalidArgument(at("bias", -1) + count(d.bias.size(), "number") + ", expected " +
                            std::to_string(E) + " (one per row of 'weights')");
    }
    checkFinite(d.weights, "weights", at);
    checkFinite(d.bias, "bias", at);
  } else {
    requireEmpty(d.weights, "weights", d.type, at);
    requireEmpty(d.bias, "bias", d.type, at);
    if (d.centres.rows() == 0) {
      throw InvalidArgument(at("centres", -1) + "at least one row is required (one per basis function)");
    }
    checkColumns(d.centres, "centres", D, "one per input", at);
    checkRows(d.targets, "targets", d.centres.rows(), "one per row of 'centres'", at);
    if (d.targets.cols() == 0) {
      throw InvalidArgument(at("targets", 0) + "row 1 has 0 numbers, expected at least 1 (one per control output)");
    }
    E = d.targets.cols();
    checkRows(d.log_hyper, "log_hyper", D + 2,
              std::to_string(D) + " log length-scales, the log signal std and the log noise std", at);
    checkColumns(d.log_hyper, "log_hyper", E, "one per column of 'targets'", at);
    checkFinite(d.centres, "centres", at);
    checkFinite(d.targets, "targets", at);
    checkFinite(d.log_hyper, "log_hyper", at);
  }

  if (d.max_control.size() != 0 && d.max_control.size() != E) {
    throw InvalidArgument(at("max_control", -1) + count(d.max_control.size(), "number") + ", expected 0 " +
                          "(unsquashed) or " + std::to_string(E) + " (one per control output)");
  }
  checkFinite(d.max_control, "max_control", at);
  for (Index i = 0; i < d.max_control.size(); ++i) {
    if (!(d.max_control(i) > 0.0)) {
      throw InvalidArgument(at("max_control", static_cast<int>(i)) + entryText(i) + ": " +
                            formatShortest(d.max_control(i)) + " is not positive");
    }
  }
}

// ------------------------------------------------------------------------------------------
// Writing
// ------------------------------------------------------------------------------------------

void appendVector(std::string& out, const Vec& v) {
  out += '[';
  for (Index i = 0; i < v.size(); ++i) {
    if (i > 0) out += ", ";
    appendYamlNumber(out, v(i));
  }
  out += "]\n";
}

void appendMatrix(std::string& out, const Mat& a) {
  out += '\n';
  for (Index i = 0; i < a.rows(); ++i) {
    out += "  - [";
    for (Index j = 0; j < a.cols(); ++j) {
      if (j > 0) out += ", ";
      appendYamlNumber(out, a(i, j));
    }
    out += "]\n";
  }
}

std::string format(const PolicyFileData& d, std::string_view what) {
  checkData(d, [&](std::string_view field, int) { return std::string(what) + ": field " + inQuotes(field) + ": "; });
  std::string out = "# pilco policy file\ntype: " + d.type + "\ninputs: [";
  for (std::size_t i = 0; i < d.inputs.size(); ++i) {
    if (i > 0) out += ", ";
    appendYamlName(out, d.inputs[i]);
  }
  out += "]\nmax_control: ";
  appendVector(out, d.max_control);
  if (d.type == "linear") {
    out += "weights:";
    appendMatrix(out, d.weights);
    out += "bias: ";
    appendVector(out, d.bias);
  } else {
    out += "centres:";
    appendMatrix(out, d.centres);
    out += "targets:";
    appendMatrix(out, d.targets);
    out += "log_hyper:";
    appendMatrix(out, d.log_hyper);
  }
  return out;
}

// ------------------------------------------------------------------------------------------
// Reading
// ------------------------------------------------------------------------------------------

class Reader {
 public:
  explicit Reader(std::string_view source) : doc_(source, kKeys) {}

  PolicyFileData read(std::string_view text);

 private:
  strict_yaml::Reader doc_;
};

PolicyFileData Reader::read(std::string_view text) {
  doc_.load(text);
  PolicyFileData d;
  const YAML::Node& type = doc_.require("type", " ('linear' or 'rbf')");
  if (!type.IsScalar() || (type.Scalar() != "linear" && type.Scalar() != "rbf")) {
    throw InvalidArgument(doc_.at("type", type) + "expected 'linear' or 'rbf'" +
                          (type.IsScalar() ? ", got " + inQuotes(type.Scalar()) : std::string()));
  }
  d.type = type.Scalar();
  const bool linear = d.type == "linear";
  for (const auto& [key, entry] : doc_.fields()) {
    if (linear ? contains(kRbfKeys, key) : contains(kLinearKeys, key)) {
      throw InvalidArgument(doc_.at(entry.first.Mark()) + "key " + inQuotes(key) + " is not allowed for type " +
                            inQuotes(d.type));
    }
  }

  const Where where = [this](std::string_view field, int entry) { return doc_.atField(field, entry); };
  d.inputs = doc_.names("inputs", doc_.require("inputs", ""));
  // Before the matrices, whose row lengths are checked against the number of inputs.
  checkInputs(d.inputs, where);
  d.max_control = doc_.vector("max_control", doc_.require("max_control", " (use [] for an unsquashed policy)"));
  const auto D = static_cast<Index>(d.inputs.size());
  const std::string forType = " (required for type " + inQuotes(d.type) + ")";
  if (linear) {
    d.weights = doc_.matrix("weights", doc_.require("weights", forType), D, "one per input");
    d.bias = doc_.vector("bias", doc_.require("bias", forType));
  } else {
    d.centres = doc_.matrix("centres", doc_.require("centres", forType), D, "one per input");
    d.targets = doc_.matrix("targets", doc_.require("targets", forType), -1, "");
    const YAML::Node& logHyper = doc_.require("log_hyper", forType);
    d.log_hyper = d.targets.cols() > 0
                      ? doc_.matrix("log_hyper", logHyper, d.targets.cols(), "one per column of 'targets'")
                      : doc_.matrix("log_hyper", logHyper, -1, "");
  }
  checkData(d, where);
  return d;
}

}  // namespace

std::string formatPolicyYaml(const PolicyFileData& data) { return format(data, "policy data"); }

void writePolicyFile(const std::filesystem::path& path, const PolicyFileData& data) {
  writeFileAtomically(path, format(data, "policy file '" + path.string() + "'"));
}

PolicyFileData parsePolicyYaml(std::string_view text, std::string_view sourceName) {
  return Reader(sourceName).read(text);
}

std::span<const std::string_view> policyFileKeys() { return kKeys; }

PolicyFileData readPolicyFile(const std::filesystem::path& path) {
  return parsePolicyYaml(readFile(path, kMaxModelFileBytes), path.string());
}

}  // namespace pilco
