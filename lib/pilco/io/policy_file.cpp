#include "pilco/io/policy_file.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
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

/// The keys every policy file has, before its type's own.
constexpr std::array<std::string_view, 3> kCommonKeys = {"type", "inputs", "max_control"};

using file_reading::count;
using file_reading::entryText;
using file_reading::inQuotes;
using file_reading::rowText;

/// The start of a message about `field`; `entry` >= 0 points at that row or entry of the
/// field's list (used for the position in a file), -1 at the field as a whole.
using Where = std::function<std::string(std::string_view field, int entry)>;

/// The layouts in alphabetical order of their types: the order of messages and key lists.
std::vector<const PolicyFileLayout*> sortedLayouts(PolicyFileLayouts layouts) {
  std::vector<const PolicyFileLayout*> sorted;
  for (const PolicyFileLayout& l : layouts) sorted.push_back(&l);
  std::sort(sorted.begin(), sorted.end(), [](const auto* a, const auto* b) { return a->type < b->type; });
  return sorted;
}

/// "'linear' or 'rbf'", "'a', 'b' or 'c'"
std::string typeChoices(PolicyFileLayouts layouts) {
  const auto sorted = sortedLayouts(layouts);
  std::string text;
  for (std::size_t i = 0; i < sorted.size(); ++i) {
    if (i > 0) text += i + 1 == sorted.size() ? " or " : ", ";
    text += inQuotes(sorted[i]->type);
  }
  return text;
}

const PolicyFileLayout* findLayout(PolicyFileLayouts layouts, std::string_view type) {
  for (const PolicyFileLayout& l : layouts)
    if (l.type == type) return &l;
  return nullptr;
}

bool isFieldOf(const PolicyFileLayout& layout, std::string_view key) {
  return std::any_of(layout.fields.begin(), layout.fields.end(), [&](const auto& f) { return f.key == key; });
}

std::string reasonText(const PolicyFileExtent& extent, Index inputs) {
  std::string text = extent.reason;
  const std::string placeholder = "{D}";
  if (const auto at = text.find(placeholder); at != std::string::npos) text.replace(at, placeholder.size(), std::to_string(inputs));
  return text;
}

/// The size an extent asks for, or -1 for "at least one".
Index expectedSize(const PolicyFileExtent& extent, const PolicyFileData& d, Index inputs) {
  switch (extent.rule) {
    case PolicyFileExtent::Rule::AtLeastOne:
      return -1;
    case PolicyFileExtent::Rule::Inputs:
      return inputs + extent.offset;
    case PolicyFileExtent::Rule::RowsOf:
      return d.parameter(extent.key).rows();
    case PolicyFileExtent::Rule::ColumnsOf:
      return d.parameter(extent.key).cols();
  }
  return -1;
}

/// `numbers`: a list of numbers (its entries named alone), not rows of numbers.
void checkFinite(const Mat& a, std::string_view key, bool numbers, const Where& at) {
  for (Index i = 0; i < a.rows(); ++i) {
    for (Index j = 0; j < a.cols(); ++j) {
      if (std::isfinite(a(i, j))) continue;
      const std::string position = numbers ? entryText(i) : rowText(i) + ", " + entryText(j);
      throw InvalidArgument(at(key, static_cast<int>(i)) + position + ": " + formatShortest(a(i, j)) +
                            " is not allowed (numbers must be finite)");
    }
  }
}

/// The extents of one parameter: its rows (or its length) and the length of its rows.
void checkShape(const PolicyFileField& field, const PolicyFileData& d, Index inputs, const Where& at) {
  const Mat& a = d.parameter(field.key);
  const std::string_view key = field.key;
  const Index rows = expectedSize(field.rows, d, inputs);
  const std::string rowsWhy = reasonText(field.rows, inputs);
  if (field.numbers) {
    if (a.cols() > 1) throw InvalidArgument(at(key, -1) + "expected a list of numbers, not rows");
    if (rows < 0 && a.rows() == 0) {
      throw InvalidArgument(at(key, -1) + "at least one number is required (" + rowsWhy + ")");
    }
    if (rows >= 0 && a.rows() != rows) {
      throw InvalidArgument(at(key, -1) + count(a.rows(), "number") + ", expected " + std::to_string(rows) +
                            " (" + rowsWhy + ")");
    }
    return;
  }
  if (rows < 0 && a.rows() == 0) {
    throw InvalidArgument(at(key, -1) + "at least one row is required (" + rowsWhy + ")");
  }
  if (rows >= 0 && a.rows() != rows) {
    throw InvalidArgument(at(key, -1) + count(a.rows(), "row") + ", expected " + std::to_string(rows) + " (" +
                          rowsWhy + ")");
  }
  if (a.rows() == 0) return;
  const Index columns = expectedSize(field.columns, d, inputs);
  const std::string columnsWhy = reasonText(field.columns, inputs);
  if (columns < 0 && a.cols() == 0) {
    throw InvalidArgument(at(key, 0) + "row 1 has 0 numbers, expected at least 1 (" + columnsWhy + ")");
  }
  if (columns >= 0 && a.cols() != columns) {
    throw InvalidArgument(at(key, 0) + "row 1 has " + count(a.cols(), "number") + ", expected " +
                          std::to_string(columns) + " (" + columnsWhy + ")");
  }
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
/// and the reader; the reader checks the syntax and the row lengths while parsing). Returns
/// the type's layout.
const PolicyFileLayout& checkData(const PolicyFileData& d, PolicyFileLayouts layouts, const Where& at) {
  const PolicyFileLayout* layout = findLayout(layouts, d.type);
  if (layout == nullptr) {
    throw InvalidArgument(at("type", -1) + "expected " + typeChoices(layouts) + ", got " + inQuotes(d.type));
  }
  for (const auto& [key, value] : d.parameters) {
    if (!isFieldOf(*layout, key) && value.size() != 0) {
      throw InvalidArgument(at(key, -1) + "must be empty for type " + inQuotes(d.type));
    }
  }
  checkInputs(d.inputs, at);
  const auto D = static_cast<Index>(d.inputs.size());
  for (const PolicyFileField& field : layout->fields) checkShape(field, d, D, at);
  for (const PolicyFileField& field : layout->fields) checkFinite(d.parameter(field.key), field.key, field.numbers, at);

  const Mat& controls = d.parameter(layout->controlsKey);
  const Index E = layout->controlsInColumns ? controls.cols() : controls.rows();
  if (d.max_control.size() != 0 && d.max_control.size() != E) {
    throw InvalidArgument(at("max_control", -1) + count(d.max_control.size(), "number") + ", expected 0 " +
                          "(unsquashed) or " + std::to_string(E) + " (one per control output)");
  }
  checkFinite(d.max_control, "max_control", true, at);
  for (Index i = 0; i < d.max_control.size(); ++i) {
    if (!(d.max_control(i) > 0.0)) {
      throw InvalidArgument(at("max_control", static_cast<int>(i)) + entryText(i) + ": " +
                            formatShortest(d.max_control(i)) + " is not positive");
    }
  }
  return *layout;
}

// ------------------------------------------------------------------------------------------
// Writing
// ------------------------------------------------------------------------------------------

void appendNumbers(std::string& out, const auto& v) {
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
    out += "  - ";
    appendNumbers(out, a.row(i));
  }
}

std::string format(const PolicyFileData& d, PolicyFileLayouts layouts, std::string_view what) {
  const PolicyFileLayout& layout = checkData(
      d, layouts, [&](std::string_view field, int) { return std::string(what) + ": field " + inQuotes(field) + ": "; });
  std::string out = "# pilco policy file\ntype: " + d.type + "\ninputs: [";
  for (std::size_t i = 0; i < d.inputs.size(); ++i) {
    if (i > 0) out += ", ";
    appendYamlName(out, d.inputs[i]);
  }
  out += "]\nmax_control: ";
  appendNumbers(out, d.max_control);
  for (const PolicyFileField& field : layout.fields) {
    const Mat& a = d.parameter(field.key);
    out += field.key + ":";
    if (field.numbers) {
      out += ' ';
      appendNumbers(out, a.col(0));
    } else {
      appendMatrix(out, a);
    }
  }
  return out;
}

// ------------------------------------------------------------------------------------------
// Reading
// ------------------------------------------------------------------------------------------

std::vector<std::string> keyList(PolicyFileLayouts layouts) {
  std::vector<std::string> keys(kCommonKeys.begin(), kCommonKeys.end());
  for (const PolicyFileLayout* l : sortedLayouts(layouts))
    for (const PolicyFileField& f : l->fields)
      if (std::find(keys.begin(), keys.end(), f.key) == keys.end()) keys.push_back(f.key);
  return keys;
}

/// The data of a document validated against policyFileSpec(layouts), once the extents of its
/// type's layout are checked, at the positions of the offending values.
PolicyFileData dataOf(const std::string& source, const YAML::Node& root, PolicyFileLayouts layouts) {
  PolicyFileData d;
  d.type = root["type"].Scalar();
  const PolicyFileLayout& layout = *findLayout(layouts, d.type);  // the spec knows only these types
  const Where where = [&](std::string_view field, int entry) {
    return file_reading::atField(source, root, field, entry);
  };
  for (const YAML::Node& name : root["inputs"]) d.inputs.push_back(name.Scalar());
  // Before the matrices, whose row lengths are checked against the number of inputs.
  checkInputs(d.inputs, where);
  d.max_control = file_reading::vector(root["max_control"]);
  const auto D = static_cast<Index>(d.inputs.size());
  for (const PolicyFileField& field : layout.fields) {
    const YAML::Node node = root[field.key];
    if (field.numbers) {
      d.parameters[field.key] = file_reading::vector(node);
      continue;
    }
    // The row length is checked here where it is known by now (the inputs, or an earlier
    // parameter with rows); otherwise the rows must agree with the first.
    Index columns = expectedSize(field.columns, d, D);
    if (field.columns.rule != PolicyFileExtent::Rule::Inputs && columns == 0) columns = -1;
    d.parameters[field.key] =
        file_reading::matrix(source, field.key, node, columns, columns >= 0 ? reasonText(field.columns, D) : "");
  }
  checkData(d, layouts, where);
  return d;
}

}  // namespace

const Mat& PolicyFileData::parameter(std::string_view key) const {
  static const Mat kEmpty;
  const auto it = parameters.find(key);
  return it == parameters.end() ? kEmpty : it->second;
}

std::string formatPolicyYaml(const PolicyFileData& data, PolicyFileLayouts layouts) {
  return format(data, layouts, "policy data");
}

void writePolicyFile(const std::filesystem::path& path, const PolicyFileData& data, PolicyFileLayouts layouts) {
  writeFileAtomically(path, format(data, layouts, "policy file '" + path.string() + "'"));
}

PolicyFileData parsePolicyYaml(std::string_view text, std::string_view sourceName, PolicyFileLayouts layouts) {
  const std::string source(sourceName);
  const YAML::Node root = file_reading::loadMapping(text, source, keyList(layouts));
  (void)spec::validate(root, *policyFileSpec(layouts), source);
  return dataOf(source, root, layouts);
}

std::vector<std::string> policyFileKeys(PolicyFileLayouts layouts) { return keyList(layouts); }

spec::NodePtr policyFileSpec(PolicyFileLayouts layouts, const std::function<std::string(const PolicyFileLayout&)>& describe) {
  std::vector<std::pair<std::string, spec::NodePtr>> types;
  for (const PolicyFileLayout* layout : sortedLayouts(layouts)) {
    std::vector<spec::Property> keys{
        spec::required("inputs", spec::labelled("entry", spec::expecting("a list of at least one name",
                                                                         spec::array("the policy's input variables, in "
                                                                                     "order (the scenario's "
                                                                                     "indices.policy_inputs)",
                                                                                     spec::expecting("a name",
                                                                                                     spec::string("an input name")),
                                                                                     1)))),
        spec::required("max_control", spec::numberList("squashing amplitudes, one per control output; [] for an "
                                                       "unsquashed policy",
                                                       spec::Range{0.0, {}, true}))};
    for (const PolicyFileField& f : layout->fields) {
      keys.push_back(spec::required(f.key, f.numbers ? spec::numberList(f.description) : spec::numberRows(f.description)));
    }
    types.emplace_back(layout->type, spec::object(describe ? describe(*layout) : std::string(), std::move(keys)));
  }
  return spec::choice("a pilco policy file: the policy type, its inputs and control limits, and the type's parameters",
                      std::move(types));
}

PolicyFileData readPolicyFile(const std::filesystem::path& path, PolicyFileLayouts layouts) {
  return parsePolicyYaml(readFile(path, kMaxModelFileBytes), path.string(), layouts);
}

}  // namespace pilco
