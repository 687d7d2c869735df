#pragma once
// Policy parameter files (YAML). The data is kept neutral (plain matrices), so that reading
// and writing do not depend on the policy library; the caller builds the policy from it.
//
// Layout, as written (D inputs, E control outputs, n basis functions):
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
// the other policy type, values of the wrong kind (a scalar where a list is expected, a quoted
// string where a number is expected), numbers that are not finite (.nan, .inf) or out of the
// range of double, invalid or duplicate input names (names follow the column-name rules of
// trajectory files: letters, digits and _ . ( ) [ ] -), inconsistent shapes (rows of
// different lengths, weights or centres rows not matching the inputs, bias or max_control not
// matching the outputs, targets rows != centres rows, log_hyper rows != D + 2, log_hyper
// columns != targets columns, no rows at all) and max_control entries that are not positive.
#include <filesystem>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "pilco/core/types.hpp"

namespace pilco {

struct PolicyFileData {
  std::string type;                 // "linear" or "rbf"
  std::vector<std::string> inputs;  // names of the policy's input variables (e.g. "x", "sin(theta)")
  Vec max_control;                  // squashing amplitudes (empty: unsquashed)
  // linear: u = weights * x + bias
  Mat weights;  // E x D
  Vec bias;     // E
  // rbf: GP-mean policy with centres (n x D), targets (n x E), log_hyper ((D+2) x E: log
  // length-scales, log signal std, log noise std per output)
  Mat centres;
  Mat targets;
  Mat log_hyper;
};

/// The YAML text of `data`. Throws InvalidArgument if the data breaks any of the rules above
/// (the fields of the other type must be empty).
[[nodiscard]] std::string formatPolicyYaml(const PolicyFileData& data);

/// formatPolicyYaml written with writeFileAtomically. Throws InvalidArgument (bad data,
/// message naming the file) or IoError (filesystem).
void writePolicyFile(const std::filesystem::path& path, const PolicyFileData& data);

/// Parses a policy file's text; `sourceName` starts the error messages. The fields of the
/// other type are left empty.
[[nodiscard]] PolicyFileData parsePolicyYaml(std::string_view text, std::string_view sourceName);

/// parsePolicyYaml of the file's contents, with the path as source name. Throws IoError when
/// the file cannot be read.
[[nodiscard]] PolicyFileData readPolicyFile(const std::filesystem::path& path);

/// The keys of a policy file, as the reader knows them (for documentation and its checks).
[[nodiscard]] std::span<const std::string_view> policyFileKeys();

}  // namespace pilco
