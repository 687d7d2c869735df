#include "pilco/io/internal/file_reading.hpp"

#include <algorithm>

#include "pilco/core/error.hpp"
#include "pilco/io/spec.hpp"
#include "pilco/io/yaml_input.hpp"

namespace pilco::file_reading {

std::string inQuotes(std::string_view text) {
  std::string result = "'";
  result += text;
  result += '\'';
  return result;
}

std::string lead(std::string_view prefix, std::string_view separator) {
  return prefix.empty() ? std::string() : std::string(prefix) + std::string(separator);
}

YAML::Node loadMapping(std::string_view text, const std::string& source, const std::vector<std::string>& keys) {
  const YAML::Node root = loadYamlDocument(text, source);
  if (!root.IsDefined() || root.IsNull()) {
    throw InvalidArgument(source + ": empty document, expected a mapping with the keys " + spec::joinNames(keys));
  }
  if (!root.IsMap()) {
    throw InvalidArgument(spec::location(source, root.Mark()) + ": expected a mapping with the keys " +
                          spec::joinNames(keys));
  }
  return root;
}

std::string atField(const std::string& source, const YAML::Node& root, std::string_view field, int entry,
                    std::string_view key) {
  const YAML::Node value = root[std::string(field)];
  if (!value) return source + ": field " + inQuotes(field) + ": ";
  YAML::Mark mark = value.Mark();
  if (entry >= 0 && value.IsSequence() && static_cast<std::size_t>(entry) < value.size()) {
    const YAML::Node item = value[static_cast<std::size_t>(entry)];
    mark = item.Mark();
    if (!key.empty() && item.IsMap()) {
      if (const YAML::Node keyValue = item[std::string(key)]) mark = keyValue.Mark();
    }
  }
  return spec::location(source, mark) + ": field " + inQuotes(field) + ": ";
}

Mat matrix(const std::string& source, std::string_view field, const YAML::Node& rows, Index columns,
           std::string_view reason, const std::string& prefix) {
  const auto n = static_cast<Index>(rows.size());
  if (n > 0 && columns < 0) {
    columns = static_cast<Index>(rows[0].size());
    reason = "as in row 1";
  }
  Mat a(n, std::max<Index>(columns, 0));
  Index i = 0;
  for (const YAML::Node& row : rows) {
    if (static_cast<Index>(row.size()) != columns) {
      throw InvalidArgument(spec::location(source, row.Mark()) + ": field " + inQuotes(field) + ": " +
                            lead(prefix, ", ") + rowText(i) + " has " + count(row.size(), "number", "numbers") +
                            ", expected " + std::to_string(columns) + " (" + std::string(reason) + ")");
    }
    Index j = 0;
    for (const YAML::Node& value : row) a(i, j++) = spec::numberOf(value);
    ++i;
  }
  return a;
}

Vec vector(const YAML::Node& list) {
  Vec v(static_cast<Index>(list.size()));
  Index i = 0;
  for (const YAML::Node& value : list) v(i++) = spec::numberOf(value);
  return v;
}

}  // namespace pilco::file_reading
