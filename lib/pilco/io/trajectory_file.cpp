#include "pilco/io/trajectory_file.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>
#include <unordered_set>

#include "pilco/core/error.hpp"
#include "pilco/io/atomic_file.hpp"
#include "pilco/io/internal/file_reading.hpp"
#include "pilco/io/number_text.hpp"

namespace pilco {
namespace {

bool isColumnNameCharacter(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '.' ||
         c == '(' || c == ')' || c == '[' || c == ']' || c == '-';
}

using file_reading::inQuotes;

/// Checks the names of a header; `where` prefixes the messages.
void checkColumnNames(const std::vector<std::string_view>& names, const std::string& where) {
  if (names.empty()) throw InvalidArgument(where + "no columns");
  std::unordered_set<std::string_view> seen;
  for (std::size_t j = 0; j < names.size(); ++j) {
    const std::string column = "column " + std::to_string(j + 1) + ": ";
    if (!isValidColumnName(names[j])) {
      throw InvalidArgument(where + column + "invalid column name " + inQuotes(names[j]) + " (allowed: " +
                            std::string(kColumnNameCharacters) + ")");
    }
    if (!seen.insert(names[j]).second) {
      throw InvalidArgument(where + column + "duplicate column name " + inQuotes(names[j]));
    }
  }
}

std::string formatTable(const TrajectoryTable& table, std::string_view what, MissingValues missing) {
  const bool emptyForNaN = missing == MissingValues::Empty;
  const std::string where = std::string(what) + ": ";
  checkColumnNames(std::vector<std::string_view>(table.columns.begin(), table.columns.end()), where);
  if (table.values.cols() != static_cast<Index>(table.columns.size())) {
    throw InvalidArgument(where + std::to_string(table.columns.size()) + " column names but the values have " +
                          std::to_string(table.values.cols()) + " columns");
  }
  for (Index i = 0; i < table.values.rows(); ++i) {
    for (Index j = 0; j < table.values.cols(); ++j) {
      const double value = table.values(i, j);
      if (!std::isfinite(value) && !(emptyForNaN && std::isnan(value))) {
        throw InvalidArgument(where + "row " + std::to_string(i + 1) + ", column " + std::to_string(j + 1) + " (" +
                              inQuotes(table.columns[static_cast<std::size_t>(j)]) + "): " + formatShortest(value) +
                              " is not allowed (values must be finite)");
      }
    }
  }

  std::string text;
  for (std::size_t c = 0; c < table.comments.size(); ++c) {
    const std::string& comment = table.comments[c];
    if (comment.find_first_of("\r\n") != std::string::npos) {
      throw InvalidArgument(where + "comment " + std::to_string(c + 1) + " contains a line break");
    }
    text += comment.empty() ? "#" : "# ";
    text += comment;
    text += '\n';
  }
  for (std::size_t j = 0; j < table.columns.size(); ++j) {
    if (j > 0) text += ',';
    text += table.columns[j];
  }
  text += '\n';
  for (Index i = 0; i < table.values.rows(); ++i) {
    for (Index j = 0; j < table.values.cols(); ++j) {
      if (j > 0) text += ',';
      if (!std::isnan(table.values(i, j))) appendShortest(text, table.values(i, j));
    }
    text += '\n';
  }
  return text;
}

bool isSpace(char c) { return c == ' ' || c == '\t'; }

std::string_view trim(std::string_view text) {
  while (!text.empty() && isSpace(text.front())) text.remove_prefix(1);
  while (!text.empty() && isSpace(text.back())) text.remove_suffix(1);
  return text;
}

/// A field in double quotes ("x", as R writes names) without them.
std::string_view unquoted(std::string_view field) {
  if (field.size() >= 2 && field.front() == '"' && field.back() == '"' &&
      field.substr(1, field.size() - 2).find('"') == std::string_view::npos)
    return field.substr(1, field.size() - 2);
  return field;
}

/// "+1.5" as "1.5": an explicit sign, as some writers (R's format, printf's %+g) give.
std::string_view withoutPlus(std::string_view field) {
  if (field.size() >= 2 && field.front() == '+' &&
      (std::isdigit(static_cast<unsigned char>(field[1])) || field[1] == '.'))
    return field.substr(1);
  return field;
}

}  // namespace

void splitCsvFields(std::string_view line, std::vector<std::string_view>& fields) {
  fields.clear();
  for (;;) {
    const std::size_t comma = line.find(',');
    fields.push_back(trim(line.substr(0, comma)));
    if (comma == std::string_view::npos) return;
    line.remove_prefix(comma + 1);
  }
}

Index findColumn(const TrajectoryTable& table, std::string_view name) {
  const auto it = std::find(table.columns.begin(), table.columns.end(), name);
  return it == table.columns.end() ? -1 : static_cast<Index>(it - table.columns.begin());
}

Index requireColumn(const TrajectoryTable& table, std::string_view name, const std::string& source,
                    std::string_view why) {
  const Index at = findColumn(table, name);
  if (at < 0) throw InvalidArgument(source + ": no column '" + std::string(name) + "'" + std::string(why));
  return at;
}

bool isValidColumnName(std::string_view name) {
  if (name.empty()) return false;
  for (char c : name) {
    if (!isColumnNameCharacter(c)) return false;
  }
  return true;
}

std::string formatCsv(const TrajectoryTable& table, MissingValues missing) {
  return formatTable(table, "trajectory table", missing);
}

void writeCsv(const std::filesystem::path& path, const TrajectoryTable& table, MissingValues missing) {
  writeFileAtomically(path, formatTable(table, "trajectory file '" + path.string() + "'", missing));
}

TrajectoryTable parseCsv(std::string_view text, std::string_view sourceName, MissingValues missing) {
  TrajectoryTable table;
  std::vector<double> rowMajor;
  std::vector<std::string_view> fields;
  bool haveHeader = false;
  std::size_t blankLine = 0;  // the first blank line after the header, 0 if none yet
  std::size_t lineNumber = 0;
  std::size_t position = 0;
  // What pandas and R write by default: a UTF-8 byte-order mark (Excel, R's fileEncoding
  // "UTF-8-BOM"), and a first column of row labels without a name (pandas' index, R's row.names).
  if (text.starts_with("\xEF\xBB\xBF")) position = 3;
  bool indexColumn = false;
  while (position < text.size()) {
    const std::size_t end = text.find('\n', position);
    std::string_view line = text.substr(position, end == std::string_view::npos ? std::string_view::npos : end - position);
    position = end == std::string_view::npos ? text.size() : end + 1;
    ++lineNumber;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    const std::string where = std::string(sourceName) + ":" + std::to_string(lineNumber) + ": ";

    if (trim(line).empty()) {
      if (haveHeader && blankLine == 0) blankLine = lineNumber;
      continue;
    }
    if (line.front() == '#') {
      if (haveHeader) throw InvalidArgument(where + "comment lines are only allowed before the header");
      line.remove_prefix(1);
      if (!line.empty() && line.front() == ' ') line.remove_prefix(1);
      // What the writer cannot write back (a comment is one line) is not read either.
      if (line.find('\r') != std::string_view::npos) {
        throw InvalidArgument(where + "a carriage return inside a comment line");
      }
      table.comments.emplace_back(line);
      continue;
    }
    if (blankLine != 0) {
      throw InvalidArgument(std::string(sourceName) + ":" + std::to_string(blankLine) +
                            ": blank line inside the data (more rows follow on line " + std::to_string(lineNumber) +
                            ")");
    }
    splitCsvFields(line, fields);
    if (!haveHeader) {
      for (auto& f : fields) f = unquoted(f);  // names only: data fields stay numbers
      if (fields.size() > 1 && fields.front().empty()) {
        indexColumn = true;  // row labels: not data
        fields.erase(fields.begin());
      }
      checkColumnNames(fields, where);
      table.columns.assign(fields.begin(), fields.end());
      haveHeader = true;
      continue;
    }
    const std::size_t expected = table.columns.size() + (indexColumn ? 1 : 0);
    if (fields.size() != expected) {
      throw InvalidArgument(where + file_reading::count(fields.size(), "field") + ", expected " +
                            std::to_string(expected) + " (header has " +
                            file_reading::count(expected, "column") + (indexColumn ? ", the first unnamed" : "") + ")");
    }
    if (indexColumn) fields.erase(fields.begin());
    for (std::size_t j = 0; j < fields.size(); ++j) {
      fields[j] = withoutPlus(fields[j]);
      const ParsedNumber number = parseNumber(fields[j]);
      if (number.status == NumberStatus::ok) {
        rowMajor.push_back(number.value);
        continue;
      }
      if (fields[j].empty() && missing == MissingValues::Empty) {
        rowMajor.push_back(std::numeric_limits<double>::quiet_NaN());
        continue;
      }
      const std::string column = where + "column " + std::to_string(j + 1) + " (" + inQuotes(table.columns[j]) + "): ";
      if (fields[j].empty()) throw InvalidArgument(column + "empty field, expected a number");
      switch (number.status) {
        case NumberStatus::out_of_range:
          throw InvalidArgument(column + inQuotes(fields[j]) + " is out of the range of double");
        case NumberStatus::not_finite:
          throw InvalidArgument(column + inQuotes(fields[j]) + " is not allowed (values must be finite)");
        default:
          throw InvalidArgument(column + inQuotes(fields[j]) + " is not a number");
      }
    }
  }
  if (!haveHeader) {
    throw InvalidArgument(std::string(sourceName) + ": no header line (expected the comma-separated column names)");
  }

  const auto columns = static_cast<Index>(table.columns.size());
  const Index rows = static_cast<Index>(rowMajor.size()) / columns;
  table.values.resize(rows, columns);
  for (Index i = 0; i < rows; ++i) {
    for (Index j = 0; j < columns; ++j) table.values(i, j) = rowMajor[static_cast<std::size_t>(i * columns + j)];
  }
  return table;
}

TrajectoryTable readCsv(const std::filesystem::path& path, MissingValues missing) {
  return parseCsv(readFile(path), path.string(), missing);
}

}  // namespace pilco
