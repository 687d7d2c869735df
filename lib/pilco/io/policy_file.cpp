#include "pilco/io/policy_file.hpp"

#include <yaml-cpp/yaml.h>

#include <array>
#include <cmath>
#include <functional>
#include <map>
#include <unordered_set>

#include "pilco/core/error.hpp"
#include "pilco/io/atomic_file.hpp"
#include "pilco/io/number_text.hpp"
#include "pilco/io/yaml_text.hpp"
#include "pilco/io/trajectory_file.hpp"

namespace pilco {
namespace {

constexpr std::array<std::string_view, 8> kKeys = {"type",    "inputs",  "max_control", "weights",
                                                   "bias",    "centres", "targets",     "log_hyper"};
constexpr std::array<std::string_view, 2> kLinearKeys = {"weights", "bias"};
constexpr std::array<std::string_view, 3> kRbfKeys = {"centres", "targets", "log_hyper"};

template <std::size_t N>
bool contains(const std::array<std::string_view, N>& keys, std::string_view key) {
  for (std::string_view k : keys) {
    if (k == key) return true;
  }
  return false;
}

std::string inQuotes(std::string_view text) {
  std::string result = "'";
  result += text;
  result += '\'';
  return result;
}

std::string keyList() {
  std::string list;
  for (std::string_view key : kKeys) {
    if (!list.empty()) list += ", ";
    list += key;
  }
  return list;
}

/// The start of a message about `field`; `entry` >= 0 points at that row or entry of the
/// field's list (used for the position in a file), -1 at the field as a whole.
using Where = std::function<std::string(std::string_view field, int entry)>;

std::string count(Index n, std::string_view noun) {
  return std::to_string(n) + " " + std::string(noun) + (n == 1 ? "" : "s");
}

std::string entryText(Index i) { return "entry " + std::to_string(i + 1); }
std::string rowText(Index i) { return "row " + std::to_string(i + 1); }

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
  explicit Reader(std::string_view source) : source_(source) {}

  PolicyFileData read(std::string_view text);

 private:
  struct Entry {
    YAML::Node key, value;
  };

  [[nodiscard]] std::string at(const YAML::Mark& mark) const {
    if (mark.is_null()) return source_ + ": ";
    return source_ + ":" + std::to_string(mark.line + 1) + ":" + std::to_string(mark.column + 1) + ": ";
  }
  [[nodiscard]] std::string at(std::string_view field, const YAML::Node& node) const {
    return at(node.Mark()) + "field " + inQuotes(field) + ": ";
  }
  /// Where for checkData: the position of the field's value, or of one of its entries.
  [[nodiscard]] std::string atField(std::string_view field, int entry) const {
    const auto found = fields_.find(std::string(field));
    if (found == fields_.end()) return source_ + ": field " + inQuotes(field) + ": ";
    const YAML::Node& value = found->second.value;
    if (entry >= 0 && value.IsSequence() && static_cast<std::size_t>(entry) < value.size()) {
      return at(field, value[static_cast<std::size_t>(entry)]);
    }
    return at(field, value);
  }

  [[nodiscard]] const YAML::Node& require(const std::string& key, std::string_view why) const {
    const auto found = fields_.find(key);
    if (found == fields_.end()) throw InvalidArgument(source_ + ": missing key " + inQuotes(key) + std::string(why));
    return found->second.value;
  }

  double number(std::string_view field, const YAML::Node& node, const std::string& what) const;
  Vec vector(std::string_view field, const YAML::Node& node) const;
  Mat matrix(std::string_view field, const YAML::Node& node, Index expectedColumns, std::string_view reason) const;
  std::vector<std::string> names(std::string_view field, const YAML::Node& node) const;

  std::string source_;
  std::map<std::string, Entry> fields_;
};

double Reader::number(std::string_view field, const YAML::Node& node, const std::string& what) const {
  const std::string where = at(field, node) + what + ": ";
  if (!node.IsScalar()) throw InvalidArgument(where + "expected a number");
  const std::string& text = node.Scalar();
  if (node.Tag() == "!") throw InvalidArgument(where + "expected a number, got the quoted string " + inQuotes(text));
  const ParsedNumber parsed = parseNumber(text);
  std::string lower;
  for (char c : text) lower += static_cast<char>(c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c);
  const bool yamlNonFinite = lower == ".inf" || lower == "+.inf" || lower == "-.inf" || lower == ".nan";
  if (parsed.status == NumberStatus::not_finite || yamlNonFinite) {
    throw InvalidArgument(where + inQuotes(text) + " is not allowed (numbers must be finite)");
  }
  if (parsed.status == NumberStatus::out_of_range) {
    throw InvalidArgument(where + inQuotes(text) + " is out of the range of double");
  }
  if (parsed.status != NumberStatus::ok) throw InvalidArgument(where + inQuotes(text) + " is not a number");
  return parsed.value;
}

Vec Reader::vector(std::string_view field, const YAML::Node& node) const {
  if (!node.IsSequence()) throw InvalidArgument(at(field, node) + "expected a list of numbers");
  Vec v(static_cast<Index>(node.size()));
  for (std::size_t i = 0; i < node.size(); ++i) {
    v(static_cast<Index>(i)) = number(field, node[i], entryText(static_cast<Index>(i)));
  }
  return v;
}

/// A list of rows, each a list of `expectedColumns` numbers (-1: as many as the first row).
Mat Reader::matrix(std::string_view field, const YAML::Node& node, Index expectedColumns,
                   std::string_view reason) const {
  if (!node.IsSequence()) throw InvalidArgument(at(field, node) + "expected a list of rows, each a list of numbers");
  const auto rows = static_cast<Index>(node.size());
  if (rows > 0 && expectedColumns < 0 && node[0].IsSequence()) {
    expectedColumns = static_cast<Index>(node[0].size());
    reason = "as in row 1";
  }
  Mat a(rows, std::max<Index>(expectedColumns, 0));
  for (Index i = 0; i < rows; ++i) {
    const YAML::Node row = node[static_cast<std::size_t>(i)];
    if (!row.IsSequence()) throw InvalidArgument(at(field, row) + rowText(i) + ": expected a list of numbers");
    if (static_cast<Index>(row.size()) != expectedColumns) {
      throw InvalidArgument(at(field, row) + rowText(i) + " has " + count(static_cast<Index>(row.size()), "number") +
                            ", expected " + std::to_string(expectedColumns) + " (" + std::string(reason) +
                            ")");
    }
    for (Index j = 0; j < expectedColumns; ++j) {
      a(i, j) = number(field, row[static_cast<std::size_t>(j)], rowText(i) + ", " + entryText(j));
    }
  }
  return a;
}

std::vector<std::string> Reader::names(std::string_view field, const YAML::Node& node) const {
  if (!node.IsSequence()) throw InvalidArgument(at(field, node) + "expected a list of names");
  std::vector<std::string> result;
  for (std::size_t i = 0; i < node.size(); ++i) {
    if (!node[i].IsScalar()) {
      throw InvalidArgument(at(field, node[i]) + entryText(static_cast<Index>(i)) + ": expected a name");
    }
    result.push_back(node[i].Scalar());
  }
  return result;
}

PolicyFileData Reader::read(std::string_view text) {
  std::vector<YAML::Node> documents;
  try {
    documents = YAML::LoadAll(std::string(text));
  } catch (const YAML::Exception& e) {
    throw InvalidArgument(at(e.mark) + "invalid YAML: " + e.msg);
  }
  if (documents.empty() || documents[0].IsNull()) {
    throw InvalidArgument(source_ + ": empty document, expected a mapping with the keys " + keyList());
  }
  if (documents.size() > 1) throw InvalidArgument(at(documents[1].Mark()) + "more than one YAML document");
  const YAML::Node& root = documents[0];
  if (!root.IsMap()) throw InvalidArgument(at(root.Mark()) + "expected a mapping with the keys " + keyList());

  for (auto it = root.begin(); it != root.end(); ++it) {
    if (!it->first.IsScalar()) throw InvalidArgument(at(it->first.Mark()) + "expected a key name");
    const std::string key = it->first.Scalar();
    if (!contains(kKeys, key)) {
      throw InvalidArgument(at(it->first.Mark()) + "unknown key " + inQuotes(key) + " (known keys: " + keyList() + ")");
    }
    if (!fields_.emplace(key, Entry{it->first, it->second}).second) {
      throw InvalidArgument(at(it->first.Mark()) + "duplicate key " + inQuotes(key));
    }
  }

  PolicyFileData d;
  const YAML::Node& type = require("type", " ('linear' or 'rbf')");
  if (!type.IsScalar() || (type.Scalar() != "linear" && type.Scalar() != "rbf")) {
    throw InvalidArgument(at("type", type) + "expected 'linear' or 'rbf'" +
                          (type.IsScalar() ? ", got " + inQuotes(type.Scalar()) : std::string()));
  }
  d.type = type.Scalar();
  const bool linear = d.type == "linear";
  for (const auto& [key, entry] : fields_) {
    if (linear ? contains(kRbfKeys, key) : contains(kLinearKeys, key)) {
      throw InvalidArgument(at(entry.key.Mark()) + "key " + inQuotes(key) + " is not allowed for type " +
                            inQuotes(d.type));
    }
  }

  const Where where = [this](std::string_view field, int entry) { return atField(field, entry); };
  d.inputs = names("inputs", require("inputs", ""));
  // Before the matrices, whose row lengths are checked against the number of inputs.
  checkInputs(d.inputs, where);
  d.max_control = vector("max_control", require("max_control", " (use [] for an unsquashed policy)"));
  const auto D = static_cast<Index>(d.inputs.size());
  const std::string forType = " (required for type " + inQuotes(d.type) + ")";
  if (linear) {
    d.weights = matrix("weights", require("weights", forType), D, "one per input");
    d.bias = vector("bias", require("bias", forType));
  } else {
    d.centres = matrix("centres", require("centres", forType), D, "one per input");
    d.targets = matrix("targets", require("targets", forType), -1, "");
    const YAML::Node& logHyper = require("log_hyper", forType);
    d.log_hyper = d.targets.cols() > 0 ? matrix("log_hyper", logHyper, d.targets.cols(), "one per column of 'targets'")
                                       : matrix("log_hyper", logHyper, -1, "");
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

PolicyFileData readPolicyFile(const std::filesystem::path& path) {
  return parsePolicyYaml(readFile(path), path.string());
}

}  // namespace pilco
