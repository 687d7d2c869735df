#pragma once
// What the readers of pilco's own files share once the spec has checked a document: the
// mapping at its root, the position of a field, a row or an entry for the messages of the
// shape rules the spec cannot state ("m.yaml:4:3: field 'inputs': entry 2: ..."), and the
// wording of those messages (inQuotes, count, ...), which the CSV reader uses too.
#include <yaml-cpp/yaml.h>

#include <concepts>
#include <string>
#include <string_view>
#include <vector>

#include "pilco/core/counted.hpp"
#include "pilco/core/types.hpp"

namespace pilco::file_reading {

std::string inQuotes(std::string_view text);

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

/// The one YAML document of `text`, whose root must be a mapping; `keys` are the format's keys,
/// which the messages for an empty document or another root list. Throws InvalidArgument.
YAML::Node loadMapping(std::string_view text, const std::string& source, const std::vector<std::string>& keys);

/// "source:line:column: field 'f': " at the value of the root's key `field`, at entry `entry`
/// (>= 0) of its list, or at key `key` inside that entry; "source: field 'f': " when the root
/// has no such key.
std::string atField(const std::string& source, const YAML::Node& root, std::string_view field, int entry = -1,
                    std::string_view key = {});

/// The numbers of a matrix the spec has validated (spec::numberRows), each row of `columns`
/// numbers (-1: as many as the first row), `reason` saying why; a row of another length is an
/// error at that row. `prefix` names the matrix inside the field ("set 2"; empty for the field).
Mat matrix(const std::string& source, std::string_view field, const YAML::Node& rows, Index columns,
           std::string_view reason, const std::string& prefix = {});

/// The numbers of a list the spec has validated (spec::numberList).
Vec vector(const YAML::Node& list);

}  // namespace pilco::file_reading
