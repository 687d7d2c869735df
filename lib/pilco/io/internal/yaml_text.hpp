#pragma once
// Writing YAML scalars that every YAML reader reads back as meant, shared by the policy and
// model file writers.
#include <string>
#include <string_view>

namespace pilco {

/// The shortest text that reads back as exactly `value`; -0 as "-0.0", since "-0" would be the
/// integer 0 to a YAML reader that resolves types; NaN and infinities as YAML's .nan, .inf and
/// -.inf (for records such as a cost that could not be evaluated; the policy and model writers
/// reject non-finite numbers before they get here).
void appendYamlNumber(std::string& out, double value);

/// Whether a YAML 1.1 reader would take the word for a boolean or null (any case).
bool isYamlReservedWord(std::string_view text);

/// A name as a plain scalar when no YAML reader could take it for anything but a string
/// (starts with a letter or '_', no flow indicators, not a number, boolean or null); otherwise
/// double-quoted. Valid names contain neither quotes nor backslashes, so none are escaped.
void appendYamlName(std::string& out, const std::string& name);

}  // namespace pilco
