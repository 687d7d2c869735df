#pragma once
// A declarative description of what a file pilco reads may contain (scenario, sweep, policy
// and model files): one tree of fields with types, bounds, defaults and descriptions. The same
// tree drives
//  * the strict reader (validate: unknown keys, missing required keys, wrong types and
//    out-of-range values are errors naming file:line:column and the field path),
//  * the effective document (validate also fills in every default, in the tree's order),
//  * the JSON Schemas in schemas/ (toJsonSchema), and `pilco list`.
// Keeping one tree per format is what keeps the reader, the schema and the documentation in
// step.
#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <yaml-cpp/yaml.h>

#include "pilco/core/error.hpp"

namespace pilco::spec {

/// An error in an input file: "file:line:column: field 'a.b': message".
class InputError : public InvalidArgument {
 public:
  using InvalidArgument::InvalidArgument;
};

enum class Kind { Number, Integer, Boolean, String, Array, Object, Choice, Map, Any, OneOf };

struct Node;
using NodePtr = std::shared_ptr<const Node>;

struct Property {
  std::string name;
  NodePtr spec;
  bool required = false;
};

/// Bounds of a number; an exclusive bound excludes its value.
struct Range {
  std::optional<double> min, max;
  bool exclusiveMin = false, exclusiveMax = false;
};

struct Node {
  Kind kind = Kind::Number;
  std::string description;
  /// What messages say the field expects ("a seed (a whole number from 0)"); empty: derived
  /// from the kind and its bounds.
  std::string expectation;
  std::optional<YAML::Node> defaultValue;  ///< filled in when the field is absent
  Range range;                             ///< numbers, integers
  std::vector<std::string> choices;        ///< strings: the allowed values (empty: any)
  bool safeName = false;                   ///< strings: only a name that is safe as a file name
  bool unsigned64 = false;                 ///< integers: any whole number from 0 to 2^64 - 1, kept as written
  bool signed64 = false;                   ///< integers: any whole number from -2^63 to 2^63 - 1, kept as written
  NodePtr items;                           ///< arrays: the element; maps: every value
  /// Arrays: messages name an item "<label> N" (from 1) after the field ("field 'a': row 2,
  /// entry 3: ..."), not "a[1][2]"; empty: by index.
  std::string itemLabel;
  /// Arrays of numbers (or of such arrays, at any depth): checked in place and returned as the
  /// input itself, marks included, instead of being rebuilt value by value, which would make
  /// files of thousands of rows slow to read.
  bool inPlace = false;
  std::optional<std::size_t> minItems, maxItems;  ///< arrays: items; maps: entries
  std::vector<Property> properties;        ///< objects: the allowed keys, in order
  /// Choice: an object whose "type" key selects one of these objects (each lists "type").
  std::vector<std::pair<std::string, NodePtr>> alternatives;
  /// OneOf: the forms the value may take, told apart by its shape (scalar, list or mapping): the
  /// first option of the value's shape applies.
  std::vector<NodePtr> options;
};

// Builders. Defaults are optional; a field with a default may be omitted from the file.
NodePtr number(std::string description, Range range = {}, std::optional<double> def = {});
NodePtr integer(std::string description, Range range = {}, std::optional<long long> def = {});
NodePtr boolean(std::string description, std::optional<bool> def = {});
NodePtr string(std::string description, std::vector<std::string> choices = {},
               std::optional<std::string> def = {});
/// A name that may become part of a file or folder name: 1 to kMaxNameLength letters, digits,
/// '.', '_' and '-', starting with a letter or digit (so never "..", "/x" or "-x").
NodePtr safeName(std::string description);
inline constexpr std::size_t kMaxNameLength = 64;
/// Whether `name` is such a name.
bool isSafeName(const std::string& name);
NodePtr array(std::string description, NodePtr items, std::optional<std::size_t> minItems = {},
              std::optional<std::size_t> maxItems = {}, std::optional<YAML::Node> def = {});
/// A list of numbers (a vector), optionally of fixed length.
NodePtr numbers(std::string description, Range range = {}, std::optional<std::size_t> minItems = {},
                std::optional<YAML::Node> def = {});
/// A list of rows of numbers (a matrix).
NodePtr matrix(std::string description, std::optional<YAML::Node> def = {});
/// A list of numbers whose items messages call "entry N", checked in place (large data).
NodePtr numberList(std::string description, Range range = {});
/// A list of rows of numbers, "row N, entry M" in messages, checked in place (large data).
NodePtr numberRows(std::string description);
/// `array` with its items called "<label> N" in messages.
NodePtr labelled(std::string label, NodePtr array);
NodePtr object(std::string description, std::vector<Property> properties);
/// An object whose every field has a default, so the whole block may be omitted.
NodePtr defaultedObject(std::string description, std::vector<Property> properties);
/// `alternatives`: (type name, object spec without the "type" key; it is added here).
NodePtr choice(std::string description, std::vector<std::pair<std::string, NodePtr>> alternatives);
/// A mapping whose keys are the user's (plain names, none twice), every value as `values`.
NodePtr mapOf(std::string description, NodePtr values, std::optional<std::size_t> minEntries = {});
/// Any value but an empty one: a scalar, a list or a mapping, taken as written.
NodePtr any(std::string description);
/// One of several forms of different shapes, e.g. a path or a list of paths.
NodePtr oneOf(std::string description, std::vector<NodePtr> options);
/// A seed: a whole number from 0 to 2^64 - 1.
NodePtr seed(std::string description);
/// A count such as an optimiser's iterations: any whole number of a 64-bit integer, exactly.
NodePtr wholeNumber(std::string description);
/// `node` with the text messages give for what it expects.
NodePtr expecting(std::string expectation, NodePtr node);
Property required(std::string name, NodePtr spec);
Property optional(std::string name, NodePtr spec);

/// The numbers of a validated list node.
Eigen::VectorXd vectorOf(const YAML::Node& list);
/// The value of a number or integer as validate accepts it, in the input or in the effective
/// document (exactly the double its text denotes).
double numberOf(const YAML::Node& number);
/// The value of a validated wholeNumber.
long long wholeNumberOf(const YAML::Node& number);

/// "a, b, c".
std::string joinNames(const std::vector<std::string>& names);

/// Where a node came from, for messages: "file:line:col".
std::string location(const std::string& source, const YAML::Mark& mark);

/// Validates `input` against `spec` and returns the effective value: defaults filled in,
/// object keys in the spec's order, scalars as written. Throws InputError for the first
/// problem found, naming `source`, line, column, the field path and what was expected.
YAML::Node validate(const YAML::Node& input, const Node& spec, const std::string& source,
                    const std::string& path = "");

/// A human-readable summary of what a node accepts, e.g. "a number > 0".
std::string expected(const Node& spec);

/// The JSON Schema (draft-07) of `spec` as pretty-printed JSON text. `rules` are further
/// subschemas (JSON text) the whole document must also satisfy (cross-field conditions).
std::string toJsonSchema(const Node& spec, const std::string& title, const std::string& id,
                         const std::vector<std::string>& rules = {});

/// A JSON string literal.
std::string jsonQuote(const std::string& text);

/// Emits a YAML node as block-style YAML text.
std::string toYaml(const YAML::Node& node);

}  // namespace pilco::spec
