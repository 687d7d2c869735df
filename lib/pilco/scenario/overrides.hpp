#pragma once
// Settings changed from the command line: `--set learning.horizon=60`, repeatable. A path
// names a field of the scenario file (dots between keys, a number for a list element), the
// value is YAML (`--set start.mean=[0,0]`). Overrides go through the same strict checks as
// the file: an unknown path gets "did you mean", a wrong value the field's path.
#include <string>
#include <string_view>
#include <vector>

#include <yaml-cpp/yaml.h>

namespace pilco {

struct ScenarioOverride {
  std::string text;                ///< as given: "learning.horizon=60"
  std::vector<std::string> keys;   ///< {"learning", "horizon"}
  std::string value;               ///< "60"
};

/// Parses "PATH=VALUE". Throws spec::InputError naming the text for a missing '=', an empty
/// path or an empty key.
[[nodiscard]] ScenarioOverride parseOverride(std::string_view text);

/// Sets the override's field in `document` (a scenario file's YAML), creating the blocks on
/// its path that the file leaves out. Throws spec::InputError "--set TEXT: ..." when the path
/// runs through a value or past the end of a list, or the value is not valid YAML.
void applyOverride(YAML::Node document, const ScenarioOverride& override);

}  // namespace pilco
