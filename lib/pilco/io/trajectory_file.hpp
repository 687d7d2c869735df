#pragma once
// Trajectory files: a table of numbers with named columns, as CSV.
//
//   # scenario: cartpole            <- optional comment lines, only before the header
//   # seed: 3
//   t,x,v,dtheta,theta,u            <- header: the column names, comma-separated
//   0,0,0,0,0,1.25                  <- one row per line, one number per column
//   0.1,0.0123,0.2461,-0.5,0.025,-3.5e-05
//
// * Column names consist of letters, digits and _ . ( ) [ ] - and are unique.
// * Numbers are written in the shortest form that reads back as exactly the same double
//   (number_text.hpp), so a file round-trips bit for bit. NaN and infinities are not allowed.
// * Reading is strict: every row has one number per column, numbers are decimal (fixed or
//   scientific notation, a leading '+' allowed). Spaces and tabs around fields, CRLF line
//   ends and blank lines after the last row are accepted; comment lines after the header are
//   not. What pandas and R write by default is read too: a UTF-8 byte-order mark, column names
//   in double quotes, and a first column without a name (row labels), which is dropped.
// * A comment line is '#' followed by the comment; one space after '#' is dropped on reading
//   and added on writing, so comments round-trip.
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "pilco/core/types.hpp"

namespace pilco {

struct TrajectoryTable {
  std::vector<std::string> columns;
  Mat values;                         // rows x columns.size()
  std::vector<std::string> comments;  // written as "# <comment>" lines before the header
};

/// Whether a table may hold missing values: NaN in the values, an empty field in the text (for
/// records where a figure does not apply, such as trials.csv). Trajectories have none.
enum class MissingValues { Rejected, Empty };

/// The comma-separated fields of one CSV line, spaces and tabs around each trimmed (the
/// reader's own splitting, for programs that read a table line by line).
void splitCsvFields(std::string_view line, std::vector<std::string_view>& fields);

/// The position of the column called `name`, or -1 when the table has none.
[[nodiscard]] Index findColumn(const TrajectoryTable& table, std::string_view name);

/// The position of the column called `name`. Throws InvalidArgument
/// "<source>: no column '<name>'<why>" when the table has none.
[[nodiscard]] Index requireColumn(const TrajectoryTable& table, std::string_view name, const std::string& source,
                                  std::string_view why = {});

/// The characters allowed in a column name (for messages).
inline constexpr std::string_view kColumnNameCharacters = "letters, digits and _ . ( ) [ ] -";

/// A non-empty name made of kColumnNameCharacters only.
[[nodiscard]] bool isValidColumnName(std::string_view name);

/// The CSV text of `table`. Throws InvalidArgument for an invalid or duplicate column name,
/// values whose column count differs from the names, a non-finite value (naming its row and
/// column, 1-based) or a comment containing a line break.
/// With MissingValues::Empty, NaN is written as an empty field (infinities are still refused).
[[nodiscard]] std::string formatCsv(const TrajectoryTable& table, MissingValues missing = MissingValues::Rejected);

/// formatCsv written with writeFileAtomically. Throws InvalidArgument (bad table, message
/// naming the file) or IoError (filesystem).
void writeCsv(const std::filesystem::path& path, const TrajectoryTable& table,
              MissingValues missing = MissingValues::Rejected);

/// Parses CSV text. Throws InvalidArgument whose message starts with "<sourceName>:<line>:"
/// (1-based) and names the column where one is at fault, e.g.
///   "t.csv:4: column 3 ('theta'): 'abc' is not a number"
///   "t.csv:5: 3 fields, expected 7 (header has 7 columns)"
/// With MissingValues::Empty, an empty field reads as NaN.
[[nodiscard]] TrajectoryTable parseCsv(std::string_view text, std::string_view sourceName,
                                       MissingValues missing = MissingValues::Rejected);

/// parseCsv of the file's contents, with the path as source name. Throws IoError when the
/// file cannot be read.
[[nodiscard]] TrajectoryTable readCsv(const std::filesystem::path& path,
                                      MissingValues missing = MissingValues::Rejected);

}  // namespace pilco
