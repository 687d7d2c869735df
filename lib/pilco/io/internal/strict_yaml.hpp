#pragma once
// The strict reader of pilco's own YAML files (model and policy files): exactly one document,
// a mapping of known keys, none twice, and every value checked as it is read, each error
// naming the file, line, column and field ("m.yaml:4:3: field 'inputs': entry 2: ...").
// Internal to the file formats of this module; its message helpers (inQuotes, count, ...)
// serve the CSV reader too.
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <concepts>
#include <map>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "pilco/core/counted.hpp"
#include "pilco/core/error.hpp"
#include "pilco/core/types.hpp"
#include "pilco/io/number_text.hpp"
#include "pilco/io/yaml_input.hpp"

namespace pilco::strict_yaml {

std::string inQuotes(std::string_view text);
/// "a, b, c"
std::string keyList(std::span<const std::string_view> keys);
bool contains(std::span<const std::string_view> keys, std::string_view key);

/// "1 number", "3 numbers"
template <std::integral I>
std::string count(I n, std::string_view one, std::string_view many) {
  return counted(n, one, many);
}
/// "1 field", "3 fields" (a regular plural)
template <std::integral I>
std::string count(I n, std::string_view noun) {
  return counted(n, noun);
}
template <std::integral I>
std::string entryText(I i) {
  return "entry " + std::to_string(i + 1);
}
template <std::integral I>
std::string rowText(I i) {
  return "row " + std::to_string(i + 1);
}
/// `prefix` followed by `separator`, or nothing for an empty prefix ("set 2" + ", " + "row 1").
std::string lead(std::string_view prefix, std::string_view separator);

class Reader {
 public:
  /// `keys`: the known top-level keys (the view must outlive the reader).
  Reader(std::string_view source, std::span<const std::string_view> keys);

  /// Parses `text`: one document whose root is a mapping of known keys, none twice. Throws
  /// InvalidArgument otherwise.
  void load(std::string_view text);

  [[nodiscard]] const std::string& source() const { return source_; }
  /// "file:line:column: " (just "file: " without a position)
  [[nodiscard]] std::string at(const YAML::Mark& mark) const;
  /// "file:line:column: field 'f': " at the node
  [[nodiscard]] std::string at(std::string_view field, const YAML::Node& node) const;
  /// The start of a message about a top-level field: at its value, at entry `entry` of its
  /// list (>= 0), or at key `key` inside that entry. (Marks, not nodes, are carried along:
  /// assigning a YAML::Node would rebind the node inside the document.)
  [[nodiscard]] std::string atField(std::string_view field, int entry = -1, std::string_view key = {}) const;

  [[nodiscard]] const YAML::Node* find(std::string_view key) const;
  /// The value of a top-level key; `why` follows the "missing key" message.
  [[nodiscard]] const YAML::Node& require(std::string_view key, std::string_view why) const;
  /// The top-level keys as they appear (key node, value node), for rules between keys.
  [[nodiscard]] const std::map<std::string, std::pair<YAML::Node, YAML::Node>, std::less<>>& fields() const {
    return fields_;
  }

  /// A finite number. `label()` names it inside the field ("row 2, entry 3"; empty for the
  /// field itself); it is called only to build an error message, so reading costs no strings.
  template <std::invocable Label>
  double number(std::string_view field, const YAML::Node& node, const Label& label) const {
    if (node.IsScalar() && yamlScalarFormProblem(node, YamlScalarType::number).empty() &&
        !hasLeadingZero(node.Scalar())) {
      const ParsedNumber parsed = parseNumber(node.Scalar());
      if (parsed.status == NumberStatus::ok) return parsed.value;
    }
    throw InvalidArgument(numberError(field, node, label()));
  }
  double number(std::string_view field, const YAML::Node& node, const std::string& what) const {
    return number(field, node, [&] { return what; });
  }
  /// A decimal integer (no sign other than '-', no exponent).
  [[nodiscard]] long wholeNumber(std::string_view field, const YAML::Node& node, const std::string& what) const;
  /// A plain scalar of any content ("expected a text" otherwise).
  [[nodiscard]] std::string text(std::string_view field, const YAML::Node& node, const std::string& what) const;
  /// A list of numbers.
  [[nodiscard]] Vec vector(std::string_view field, const YAML::Node& node) const;
  /// A list of rows of `columns` numbers each (-1: as many as the first row), `reason` saying
  /// why; `prefix` names the matrix inside the field ("set 2"; empty for the field itself).
  [[nodiscard]] Mat matrix(std::string_view field, const YAML::Node& node, Index columns,
                           std::string_view reason, const std::string& prefix = {}) const;
  /// A list of scalars.
  [[nodiscard]] std::vector<std::string> names(std::string_view field, const YAML::Node& node) const;

  /// The values of a nested mapping that must have exactly `keys` (no unknown, duplicate or
  /// missing key); `lead` starts each message after the position ("entry 2: " or "").
  [[nodiscard]] std::map<std::string, YAML::Node, std::less<>> keyedValues(
      std::string_view field, const YAML::Node& node, std::span<const std::string_view> keys,
      const std::string& lead) const;

 private:
  [[nodiscard]] std::string numberError(std::string_view field, const YAML::Node& node,
                                        const std::string& what) const;

  std::string source_;
  std::span<const std::string_view> keys_;
  std::map<std::string, std::pair<YAML::Node, YAML::Node>, std::less<>> fields_;
};

}  // namespace pilco::strict_yaml
