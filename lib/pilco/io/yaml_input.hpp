#pragma once
// Parsing the YAML text of pilco's input files (scenario, model and policy files), with the
// checks yaml-cpp itself gets wrong: it reports a tab used as indentation as "illegal map
// value", reads a quoted value left open to the end of the file as one long string (the error
// then blames a later, innocent field), and takes seconds, or overflows its stack, on absurd
// nesting. These are refused first, each with the line and column and the cause in plain words.
#include <yaml-cpp/yaml.h>

#include <cstddef>
#include <string>
#include <string_view>

namespace pilco {

/// Deepest nesting of mappings and lists accepted; pilco's own files nest at most 5 deep.
inline constexpr std::size_t kMaxYamlNesting = 32;

/// The one YAML document of `text`, read from `source` (a file name, for messages); a null node
/// for an empty text. Throws InvalidArgument "source:line:column: ..." for a second document, a
/// tab in a line's indentation, a quoted value not closed on its line (none of pilco's values
/// spans lines), a control character, nesting deeper than kMaxYamlNesting, and malformed YAML
/// ("malformed YAML: <the parser's reason>").
YAML::Node loadYamlDocument(std::string_view text, const std::string& source);

/// What a scalar is to be read as.
enum class YamlScalarType { number, integer, boolean, text };

/// Empty when the way `scalar` is written lets it be read as `type`: plain, or with the tag of
/// that type (!!float or !!int for a number, !!int for an integer, !!bool, !!str for a text;
/// a quoted scalar is a text). Otherwise the reason, in the user's words: "the quoted string
/// '0.1'", "'0.1' tagged !!str", "'x' tagged !custom".
[[nodiscard]] std::string yamlScalarFormProblem(const YAML::Node& scalar, YamlScalarType type);

}  // namespace pilco
