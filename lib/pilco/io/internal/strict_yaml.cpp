#include "pilco/io/internal/strict_yaml.hpp"

#include <charconv>
#include <system_error>

#include "pilco/io/yaml_input.hpp"

namespace pilco::strict_yaml {

std::string inQuotes(std::string_view text) {
  std::string result = "'";
  result += text;
  result += '\'';
  return result;
}

std::string keyList(std::span<const std::string_view> keys) {
  std::string list;
  for (std::string_view key : keys) {
    if (!list.empty()) list += ", ";
    list += key;
  }
  return list;
}

bool contains(std::span<const std::string_view> keys, std::string_view key) {
  return std::find(keys.begin(), keys.end(), key) != keys.end();
}

std::string lead(std::string_view prefix, std::string_view separator) {
  return prefix.empty() ? std::string() : std::string(prefix) + std::string(separator);
}

Reader::Reader(std::string_view source, std::span<const std::string_view> keys)
    : source_(source), keys_(keys) {}

std::string Reader::at(const YAML::Mark& mark) const {
  if (mark.is_null()) return source_ + ": ";
  return source_ + ":" + std::to_string(mark.line + 1) + ":" + std::to_string(mark.column + 1) + ": ";
}

std::string Reader::at(std::string_view field, const YAML::Node& node) const {
  return at(node.Mark()) + "field " + inQuotes(field) + ": ";
}

void Reader::load(std::string_view text) {
  const YAML::Node root = loadYamlDocument(text, source_);
  if (!root.IsDefined() || root.IsNull()) {
    throw InvalidArgument(source_ + ": empty document, expected a mapping with the keys " + keyList(keys_));
  }
  if (!root.IsMap()) throw InvalidArgument(at(root.Mark()) + "expected a mapping with the keys " + keyList(keys_));
  for (auto it = root.begin(); it != root.end(); ++it) {
    if (!it->first.IsScalar()) throw InvalidArgument(at(it->first.Mark()) + "expected a key name");
    const std::string key = it->first.Scalar();
    if (!contains(keys_, key)) {
      throw InvalidArgument(at(it->first.Mark()) + "unknown key " + inQuotes(key) + " (known keys: " +
                            keyList(keys_) + ")");
    }
    if (!fields_.emplace(key, std::pair{it->first, it->second}).second) {
      throw InvalidArgument(at(it->first.Mark()) + "duplicate key " + inQuotes(key));
    }
  }
}

std::string Reader::atField(std::string_view field, int entry, std::string_view key) const {
  const YAML::Node* value = find(field);
  if (value == nullptr) return source_ + ": field " + inQuotes(field) + ": ";
  YAML::Mark mark = value->Mark();
  if (entry >= 0 && value->IsSequence() && static_cast<std::size_t>(entry) < value->size()) {
    const YAML::Node item = (*value)[static_cast<std::size_t>(entry)];
    mark = item.Mark();
    if (!key.empty() && item.IsMap()) {
      const YAML::Node keyValue = item[std::string(key)];
      if (keyValue) mark = keyValue.Mark();
    }
  }
  return at(mark) + "field " + inQuotes(field) + ": ";
}

const YAML::Node* Reader::find(std::string_view key) const {
  const auto found = fields_.find(key);
  return found == fields_.end() ? nullptr : &found->second.second;
}

const YAML::Node& Reader::require(std::string_view key, std::string_view why) const {
  const YAML::Node* value = find(key);
  if (value == nullptr) throw InvalidArgument(source_ + ": missing key " + inQuotes(key) + std::string(why));
  return *value;
}

std::string Reader::numberError(std::string_view field, const YAML::Node& node, const std::string& what) const {
  const std::string where = at(field, node) + lead(what, ": ");
  if (!node.IsScalar()) return where + "expected a number";
  const std::string& text = node.Scalar();
  if (const std::string form = yamlScalarFormProblem(node, YamlScalarType::number); !form.empty()) {
    return where + "expected a number, got " + form;
  }
  if (hasLeadingZero(text)) return where + leadingZeroText(text);
  const ParsedNumber parsed = parseNumber(text);
  std::string lower;
  for (char c : text) lower += static_cast<char>(c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c);
  const bool yamlNonFinite = lower == ".inf" || lower == "+.inf" || lower == "-.inf" || lower == ".nan";
  if (parsed.status == NumberStatus::not_finite || yamlNonFinite) {
    return where + inQuotes(text) + " is not allowed (numbers must be finite)";
  }
  if (parsed.status == NumberStatus::out_of_range) return where + inQuotes(text) + " is out of the range of double";
  return where + inQuotes(text) + " is not a number";
}

long Reader::wholeNumber(std::string_view field, const YAML::Node& node, const std::string& what) const {
  const std::string where = at(field, node) + what + ": ";
  if (!node.IsScalar()) throw InvalidArgument(where + "expected a whole number");
  const std::string& text = node.Scalar();
  if (const std::string form = yamlScalarFormProblem(node, YamlScalarType::integer); !form.empty()) {
    throw InvalidArgument(where + "expected a whole number, got " + form);
  }
  if (hasLeadingZero(text)) throw InvalidArgument(where + leadingZeroText(text));
  long value = 0;
  const char* end = text.data() + text.size();
  const auto result = std::from_chars(text.data(), end, value);
  if (result.ec == std::errc::result_out_of_range) throw InvalidArgument(where + inQuotes(text) + " is out of range");
  if (result.ec != std::errc() || result.ptr != end) {
    throw InvalidArgument(where + inQuotes(text) + " is not a whole number");
  }
  return value;
}

std::string Reader::text(std::string_view field, const YAML::Node& node, const std::string& what) const {
  if (!node.IsScalar()) throw InvalidArgument(at(field, node) + lead(what, ": ") + "expected a text");
  if (const std::string form = yamlScalarFormProblem(node, YamlScalarType::text); !form.empty()) {
    throw InvalidArgument(at(field, node) + lead(what, ": ") + "expected a text, got " + form);
  }
  return node.Scalar();
}

Vec Reader::vector(std::string_view field, const YAML::Node& node) const {
  if (!node.IsSequence()) throw InvalidArgument(at(field, node) + "expected a list of numbers");
  Vec v(static_cast<Index>(node.size()));
  for (std::size_t i = 0; i < node.size(); ++i) {
    v(static_cast<Index>(i)) = number(field, node[i], [&] { return entryText(i); });
  }
  return v;
}

Mat Reader::matrix(std::string_view field, const YAML::Node& node, Index columns, std::string_view reason,
                   const std::string& prefix) const {
  if (!node.IsSequence()) {
    throw InvalidArgument(at(field, node) + lead(prefix, ": ") + "expected a list of rows, each a list of numbers");
  }
  const auto rows = static_cast<Index>(node.size());
  if (rows > 0 && columns < 0 && node[0].IsSequence()) {
    columns = static_cast<Index>(node[0].size());
    reason = "as in row 1";
  }
  Mat a(rows, std::max<Index>(columns, 0));
  Index i = 0;
  for (const YAML::Node& row : node) {
    if (!row.IsSequence()) {
      throw InvalidArgument(at(field, row) + lead(prefix, ", ") + rowText(i) + ": expected a list of numbers");
    }
    if (static_cast<Index>(row.size()) != columns) {
      throw InvalidArgument(at(field, row) + lead(prefix, ", ") + rowText(i) + " has " +
                            count(row.size(), "number", "numbers") + ", expected " + std::to_string(columns) +
                            " (" + std::string(reason) + ")");
    }
    Index j = 0;
    for (const YAML::Node& value : row) {
      a(i, j) = number(field, value, [&] { return lead(prefix, ", ") + rowText(i) + ", " + entryText(j); });
      ++j;
    }
    ++i;
  }
  return a;
}

std::vector<std::string> Reader::names(std::string_view field, const YAML::Node& node) const {
  if (!node.IsSequence()) throw InvalidArgument(at(field, node) + "expected a list of names");
  std::vector<std::string> result;
  for (const YAML::Node& name : node) {
    if (!name.IsScalar()) throw InvalidArgument(at(field, name) + entryText(result.size()) + ": expected a name");
    result.push_back(name.Scalar());
  }
  return result;
}

std::map<std::string, YAML::Node, std::less<>> Reader::keyedValues(std::string_view field, const YAML::Node& node,
                                                                   std::span<const std::string_view> keys,
                                                                   const std::string& lead) const {
  if (!node.IsMap()) throw InvalidArgument(at(field, node) + lead + "expected a mapping with the keys " + keyList(keys));
  std::map<std::string, YAML::Node, std::less<>> values;
  for (auto it = node.begin(); it != node.end(); ++it) {
    if (!it->first.IsScalar()) throw InvalidArgument(at(field, it->first) + lead + "expected a key name");
    const std::string key = it->first.Scalar();
    if (!contains(keys, key)) {
      throw InvalidArgument(at(field, it->first) + lead + "unknown key " + inQuotes(key) +
                            " (known keys: " + keyList(keys) + ")");
    }
    if (!values.emplace(key, it->second).second)
      throw InvalidArgument(at(field, it->first) + lead + "duplicate key " + inQuotes(key));
  }
  for (std::string_view key : keys) {
    if (values.find(key) == values.end()) throw InvalidArgument(at(field, node) + lead + "missing key " + inQuotes(key));
  }
  return values;
}

}  // namespace pilco::strict_yaml
