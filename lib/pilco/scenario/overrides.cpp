#include "pilco/scenario/overrides.hpp"

#include "pilco/core/error.hpp"
#include "pilco/io/spec.hpp"
#include "pilco/io/yaml_input.hpp"

namespace pilco {

namespace {

[[noreturn]] void refuse(const ScenarioOverride& o, const std::string& message) {
  throw spec::InputError("--set " + o.text + ": " + message);
}

std::string joined(const std::vector<std::string>& keys, std::size_t count) {
  std::string out;
  for (std::size_t i = 0; i < count; ++i) out += (i > 0 ? "." : "") + keys[i];
  return out;
}

}  // namespace

ScenarioOverride parseOverride(std::string_view text) {
  ScenarioOverride o;
  o.text = std::string(text);
  const auto eq = text.find('=');
  if (eq == std::string_view::npos) refuse(o, "expected PATH=VALUE, e.g. learning.horizon=60");
  const std::string_view path = text.substr(0, eq);
  o.value = std::string(text.substr(eq + 1));
  if (path.empty()) refuse(o, "the path before '=' is empty");
  std::size_t start = 0;
  while (true) {
    const auto dot = path.find('.', start);
    const std::string_view key = path.substr(start, dot == std::string_view::npos ? std::string_view::npos : dot - start);
    if (key.empty()) refuse(o, "an empty key in the path '" + std::string(path) + "'");
    o.keys.emplace_back(key);
    if (dot == std::string_view::npos) break;
    start = dot + 1;
  }
  return o;
}

void applyOverride(YAML::Node document, const ScenarioOverride& o) {
  YAML::Node value;
  try {
    value = loadYamlDocument(o.value, "--set " + o.text);
  } catch (const InvalidArgument& e) {
    throw spec::InputError(e.what());
  }
  YAML::Node node = document;
  for (std::size_t i = 0; i < o.keys.size(); ++i) {
    const std::string& key = o.keys[i];
    const bool last = i + 1 == o.keys.size();
    if (node.IsSequence()) {
      std::size_t index = 0;
      const bool digits = !key.empty() && key.find_first_not_of("0123456789") == std::string::npos && key.size() < 10;
      if (digits) index = std::stoul(key);
      if (!digits || index >= node.size())
        refuse(o, "'" + joined(o.keys, i) + "' is a list of " + std::to_string(node.size()) +
                      (node.size() == 1 ? " element" : " elements") + "; '" + key + "' is not one of its indices (0 to " +
                      std::to_string(node.size() == 0 ? 0 : node.size() - 1) + ")");
      if (last) {
        node[index] = value;
        return;
      }
      node.reset(node[index]);
      continue;
    }
    if (!node.IsMap() && !node.IsNull())
      refuse(o, "'" + joined(o.keys, i) + "' is a value, not a block with fields");
    if (last) {
      node[key] = value;
      return;
    }
    YAML::Node child = node[key];
    if (!child.IsDefined() || child.IsNull()) {
      node[key] = YAML::Node(YAML::NodeType::Map);
      child.reset(node[key]);  // reset: assigning a Node would overwrite what it refers to
    }
    node.reset(child);
  }
}

}  // namespace pilco
