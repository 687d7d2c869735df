#pragma once
// Policy parameter files (YAML). The data is kept neutral (plain matrices), so that reading
// and writing do not depend on the policy library; the caller builds the policy from it. The
// keys after max_control are the policy type's own, as its PolicyFileLayout declares them.
//
// Layout, as written for the two built-in types (D inputs, E control outputs, n basis
// functions):
//
//   # pilco policy file
//   type: rbf                                     # "linear" or "rbf"
//   inputs: [x, v, dtheta, sin(theta), cos(theta)]  # the D input variables, in order
//   max_control: [10]                             # E squashing amplitudes; [] = unsquashed
//   # rbf only (GP-mean policy, see RbfPolicy):
//   centres:                                      # n rows of D numbers, one per basis function
//     - [0.1, -0.2, 0.3, 0.9, 0.4]
//     - ...
//   targets:                                      # n rows of E numbers
//     - [1.5]
//     - ...
//   log_hyper:                                    # D + 2 rows of E numbers: the log length-scales,
//     - [0.2]                                     #   log signal std and log noise std, one
//     - ...                                       #   column per output
//   # linear only (u = weights x + bias):
//   weights:                                      # E rows of D numbers
//     - [0.5, -1, 2, 0, 1]
//   bias: [0]                                     # E numbers
//
// Any YAML spelling of the same structure is read, e.g. "centres: [[0.1, -0.2], [0.3, 0.4]]"
// or block lists for the rows; the keys may come in any order.
// Numbers are written in the shortest form that reads back as exactly the same double
// (number_text.hpp; -0.0 is written "-0.0"), so a file round-trips bit for bit.
//
// Reading is strict; every problem is an InvalidArgument whose message starts with
// "<source>:<line>:<column>:" (1-based) where the position is known, and names the field:
//   "policy.yaml:6:5: field 'centres': row 2 has 4 numbers, expected 5 (one per input)"
// Rejected: invalid YAML, more than one document, unknown, duplicate or missing keys, keys of
// another policy type, values of the wrong kind (a scalar where a list is expected, a quoted
// string where a number is expected), numbers that are not finite (.nan, .inf) or out of the
// range of double, invalid or duplicate input names (names follow the column-name rules of
// trajectory files: letters, digits and _ . ( ) [ ] -), inconsistent shapes (rows of
// different lengths, and the type's extents: for the built-in types weights or centres rows
// not matching the inputs, bias or max_control not matching the outputs, targets rows !=
// centres rows, log_hyper rows != D + 2, log_hyper columns != targets columns, no rows at all)
// and max_control entries that are not positive.
#include <filesystem>
#include <functional>
#include <map>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "pilco/core/types.hpp"
#include "pilco/io/spec.hpp"

namespace pilco {

struct PolicyFileData {
  std::string type;                 // the policy type, one of the layouts' types
  std::vector<std::string> inputs;  // names of the policy's input variables (e.g. "x", "sin(theta)")
  Vec max_control;                  // squashing amplitudes (empty: unsquashed)
  /// The type's parameters by key, as its layout lists them; a list of numbers is one column.
  std::map<std::string, Mat, std::less<>> parameters;

  /// The parameter `key`; an empty matrix where there is none.
  [[nodiscard]] const Mat& parameter(std::string_view key) const;
};

/// How many rows a parameter has, or how many numbers each of its rows holds (for a list of
/// numbers: how many numbers it holds, given as its rows).
struct PolicyFileExtent {
  enum class Rule {
    AtLeastOne,  ///< any number from 1
    Inputs,      ///< D, the number of inputs, plus `offset`
    RowsOf,      ///< as many as the rows of parameter `key`
    ColumnsOf,   ///< as many as the numbers in each row of parameter `key`
  };
  Rule rule = Rule::AtLeastOne;
  Index offset = 0;
  std::string key{};
  /// Why, in messages ("one per input"); "{D}" stands for the number of inputs.
  std::string reason{};
};

/// One parameter of a policy type's section of the file.
struct PolicyFileField {
  std::string key;
  std::string description{};
  bool numbers = false;  ///< a list of numbers (its length is `rows`), not a list of rows
  PolicyFileExtent rows{};
  PolicyFileExtent columns{};  ///< rows of numbers only
};

/// What a policy type's section of a policy file holds. Each registered policy type declares
/// its own (scenario/registry.cpp); the reader, the writer, their checks and the key lists
/// follow from it.
struct PolicyFileLayout {
  std::string type;
  std::vector<PolicyFileField> fields;  ///< in the order they are written
  /// The parameter whose rows (or, with controlsInColumns, whose row length) give the number
  /// of control outputs E, which max_control must match.
  std::string controlsKey{};
  bool controlsInColumns = false;
};

using PolicyFileLayouts = std::span<const PolicyFileLayout>;

/// The YAML text of `data`. Throws InvalidArgument if the data breaks any rule of its type's
/// layout or the common ones above (parameters of another type must be empty).
[[nodiscard]] std::string formatPolicyYaml(const PolicyFileData& data, PolicyFileLayouts layouts);

/// formatPolicyYaml written with writeFileAtomically. Throws InvalidArgument (bad data,
/// message naming the file) or IoError (filesystem).
void writePolicyFile(const std::filesystem::path& path, const PolicyFileData& data, PolicyFileLayouts layouts);

/// Parses a policy file's text; `sourceName` starts the error messages. Only the type's own
/// parameters are filled in.
[[nodiscard]] PolicyFileData parsePolicyYaml(std::string_view text, std::string_view sourceName,
                                             PolicyFileLayouts layouts);

/// parsePolicyYaml of the file's contents, with the path as source name. Throws IoError when
/// the file cannot be read.
[[nodiscard]] PolicyFileData readPolicyFile(const std::filesystem::path& path, PolicyFileLayouts layouts);

/// The keys of a policy file, as the reader knows them: the common ones, then each layout's
/// (the types in alphabetical order).
[[nodiscard]] std::vector<std::string> policyFileKeys(PolicyFileLayouts layouts);

/// What a policy file of these layouts may contain: a choice of the types (in alphabetical
/// order), each with the common keys and its own. The reader validates against it (the spec
/// checks keys and kinds, the reader then the layouts' extents); `describe` gives each type's
/// description for the JSON Schema (none without it).
[[nodiscard]] spec::NodePtr policyFileSpec(PolicyFileLayouts layouts,
                                           const std::function<std::string(const PolicyFileLayout&)>& describe = {});

}  // namespace pilco
