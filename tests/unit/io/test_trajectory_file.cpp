// Trajectory CSV files: exact numbers, comments, and the reader's error messages.
#include <cmath>
#include <limits>

#include "io_testing.hpp"
#include "pilco/core/error.hpp"
#include "pilco/io/atomic_file.hpp"
#include "pilco/io/number_text.hpp"
#include "pilco/io/trajectory_file.hpp"

using namespace pilco;
using namespace pilco::test;
using Catch::Matchers::Message;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

TrajectoryTable smallTable() {
  TrajectoryTable table;
  table.columns = {"t", "x", "sin(theta)"};
  table.values.resize(2, 3);
  table.values << 0.0, 1.5, -0.0,  //
      0.1, 1e300, 5e-324;
  table.comments = {"scenario: cartpole", "seed: 3"};
  return table;
}

void requireSameTable(const TrajectoryTable& actual, const TrajectoryTable& expected) {
  CHECK(actual.columns == expected.columns);
  CHECK(actual.comments == expected.comments);
  requireBitEqual(actual.values, expected.values, "values");
}

}  // namespace

TEST_CASE("formatCsv writes the comments, the header and the shortest exact numbers", "[io]") {
  CHECK(formatCsv(smallTable()) ==
        "# scenario: cartpole\n"
        "# seed: 3\n"
        "t,x,sin(theta)\n"
        "0,1.5,-0\n"
        "0.1,1e+300,5e-324\n");
}

TEST_CASE("shortest number text reads back bit for bit", "[io]") {
  Rng rng(11);
  std::vector<double> values = awkwardDoubles();
  for (int i = 0; i < 100000; ++i) values.push_back(randomDouble(rng));
  int mismatches = 0;
  for (double x : values) {
    const std::string text = formatShortest(x);
    const ParsedNumber back = parseNumber(text);
    if (back.status != NumberStatus::ok || bits(back.value) != bits(x)) {
      ++mismatches;
      UNSCOPED_INFO(text);
    }
  }
  CHECK(mismatches == 0);
  // Shortest: nothing beyond the 17 significant digits a double may need.
  CHECK(formatShortest(0.1) == "0.1");
  CHECK(formatShortest(1.0 / 3.0) == "0.3333333333333333");
  CHECK(formatShortest(-0.0) == "-0");
}

TEST_CASE("random doubles, subnormals, 1e300 and -0.0 round-trip through a CSV file exactly", "[io]") {
  Rng rng(12);
  TrajectoryTable table;
  table.columns = {"t", "x", "v", "dtheta", "theta", "u", "q[2]"};
  table.values = randomMatrix(rng, 300, 7);
  const std::vector<double> awkward = awkwardDoubles();
  for (std::size_t k = 0; k < awkward.size(); ++k) table.values(static_cast<Index>(k), static_cast<Index>(k % 7)) = awkward[k];
  table.comments = {"scenario: cartpole", "", "  indented", "seed: 42, rollout 3"};

  requireSameTable(parseCsv(formatCsv(table), "memory"), table);
  ScratchDirectory dir;
  writeCsv(dir / "t.csv", table);
  requireSameTable(readCsv(dir / "t.csv"), table);
  CHECK(dir.entries() == std::vector<std::string>{"t.csv"});
}

TEST_CASE("a table without rows round-trips as the header alone", "[io]") {
  TrajectoryTable table;
  table.columns = {"t", "x"};
  table.values.resize(0, 2);
  CHECK(formatCsv(table) == "t,x\n");
  const TrajectoryTable back = parseCsv("t,x\n", "t.csv");
  CHECK(back.columns == table.columns);
  CHECK(back.values.rows() == 0);
  CHECK(back.values.cols() == 2);
  CHECK(back.comments.empty());
}

TEST_CASE("the reader skips comment lines at the top and accepts CRLF, spaces and trailing blank lines", "[io]") {
  const TrajectoryTable table = parseCsv("#a\r\n#  b\r\n# \r\n\r\nx, y\r\n 1 ,\t2.5\r\n-3e2,4\r\n\r\n  \n", "t.csv");
  CHECK(table.comments == std::vector<std::string>{"a", " b", ""});
  CHECK(table.columns == std::vector<std::string>{"x", "y"});
  REQUIRE(table.values.rows() == 2);
  REQUIRE(table.values.cols() == 2);
  CHECK(table.values(0, 0) == 1.0);
  CHECK(table.values(0, 1) == 2.5);
  CHECK(table.values(1, 0) == -300.0);
  CHECK(table.values(1, 1) == 4.0);
  // No final line break at all.
  CHECK(parseCsv("x\n7", "t.csv").values(0, 0) == 7.0);
}

TEST_CASE("the reader names the line and the expected count when a row has the wrong number of fields", "[io]") {
  const std::string header = "# scenario\n# seed 1\nt,x,v,dtheta,theta,u,w\n0,1,2,3,4,5,6\n";
  REQUIRE_THROWS_MATCHES(parseCsv(header + "0,1,2\n", "t.csv"), InvalidArgument,
                         Message("t.csv:5: 3 fields, expected 7 (header has 7 columns)"));
  REQUIRE_THROWS_MATCHES(parseCsv(header + "0,1,2,3,4,5,6,7\n", "t.csv"), InvalidArgument,
                         Message("t.csv:5: 8 fields, expected 7 (header has 7 columns)"));
  REQUIRE_THROWS_MATCHES(parseCsv("x\n1,2\n", "t.csv"), InvalidArgument,
                         Message("t.csv:2: 2 fields, expected 1 (header has 1 column)"));
}

TEST_CASE("the reader names line, column and text of a field that is not a number", "[io]") {
  const std::string head = "# c\nt,x,theta\n0,1,2\n0.1,2,";
  REQUIRE_THROWS_MATCHES(parseCsv(head + "abc\n", "t.csv"), InvalidArgument,
                         Message("t.csv:4: column 3 ('theta'): 'abc' is not a number"));
  for (const std::string bad : {"1.5x", "0x10", "+-1", "1e", "--1", "1 2", "1e5.5", "\"1\""}) {
    INFO(bad);
    REQUIRE_THROWS_MATCHES(parseCsv(head + bad + "\n", "t.csv"), InvalidArgument,
                           Message("t.csv:4: column 3 ('theta'): '" + bad + "' is not a number"));
  }
  REQUIRE_THROWS_MATCHES(parseCsv("t,x\n0,\n", "t.csv"), InvalidArgument,
                         Message("t.csv:2: column 2 ('x'): empty field, expected a number"));
  REQUIRE_THROWS_MATCHES(parseCsv("t,x\n0,1e400\n", "t.csv"), InvalidArgument,
                         Message("t.csv:2: column 2 ('x'): '1e400' is out of the range of double"));
}

TEST_CASE("the reader rejects NaN and infinities", "[io]") {
  for (const std::string bad : {"nan", "NaN", "-nan", "inf", "-inf", "Infinity"}) {
    INFO(bad);
    REQUIRE_THROWS_MATCHES(parseCsv("t,x\n0," + bad + "\n", "t.csv"), InvalidArgument,
                           Message("t.csv:2: column 2 ('x'): '" + bad + "' is not allowed (values must be finite)"));
  }
}

TEST_CASE("the reader checks the header", "[io]") {
  REQUIRE_THROWS_MATCHES(parseCsv("t,a b\n", "t.csv"), InvalidArgument,
                         Message("t.csv:1: column 2: invalid column name 'a b' (allowed: letters, digits and _ . "
                                 "( ) [ ] -)"));
  REQUIRE_THROWS_MATCHES(parseCsv("# c\nt,,x\n", "t.csv"), InvalidArgument,
                         MessageContains("t.csv:2: column 2: invalid column name ''"));
  REQUIRE_THROWS_MATCHES(parseCsv("t,x,x\n", "t.csv"), InvalidArgument,
                         Message("t.csv:1: column 3: duplicate column name 'x'"));
  for (const std::string empty : {"", "\n\n", "# only a comment\n"}) {
    REQUIRE_THROWS_MATCHES(parseCsv(empty, "t.csv"), InvalidArgument,
                           Message("t.csv: no header line (expected the comma-separated column names)"));
  }
}

TEST_CASE("the reader rejects comments after the header and blank lines between rows", "[io]") {
  REQUIRE_THROWS_MATCHES(parseCsv("t\n0\n# late\n1\n", "t.csv"), InvalidArgument,
                         Message("t.csv:3: comment lines are only allowed before the header"));
  REQUIRE_THROWS_MATCHES(parseCsv("t\n0\n\n1\n", "t.csv"), InvalidArgument,
                         Message("t.csv:3: blank line inside the data (more rows follow on line 4)"));
}

TEST_CASE("the writer rejects non-finite values, naming row and column", "[io]") {
  TrajectoryTable table = smallTable();
  table.values(1, 2) = kNaN;
  REQUIRE_THROWS_MATCHES(formatCsv(table), InvalidArgument,
                         Message("trajectory table: row 2, column 3 ('sin(theta)'): nan is not allowed (values must "
                                 "be finite)"));
  table.values(1, 2) = 0.0;
  table.values(0, 1) = -kInf;
  REQUIRE_THROWS_MATCHES(formatCsv(table), InvalidArgument,
                         MessageContains("row 1, column 2 ('x'): -inf is not allowed"));

  ScratchDirectory dir;
  const fs::path target = dir / "t.csv";
  REQUIRE_THROWS_MATCHES(writeCsv(target, table), InvalidArgument,
                         MessageContains("trajectory file '" + target.string() + "': row 1, column 2 ('x')"));
  CHECK(dir.entries().empty());
}

TEST_CASE("the writer checks names, shapes and comments", "[io]") {
  TrajectoryTable table = smallTable();
  table.columns[1] = "x,y";
  REQUIRE_THROWS_MATCHES(formatCsv(table), InvalidArgument,
                         MessageContains("trajectory table: column 2: invalid column name 'x,y'"));
  table.columns[1] = "t";
  REQUIRE_THROWS_MATCHES(formatCsv(table), InvalidArgument,
                         Message("trajectory table: column 2: duplicate column name 't'"));
  table = smallTable();
  table.columns.pop_back();
  REQUIRE_THROWS_MATCHES(formatCsv(table), InvalidArgument,
                         Message("trajectory table: 2 column names but the values have 3 columns"));
  table = smallTable();
  table.comments.push_back("two\nlines");
  REQUIRE_THROWS_MATCHES(formatCsv(table), InvalidArgument,
                         Message("trajectory table: comment 3 contains a line break"));
  TrajectoryTable empty;
  REQUIRE_THROWS_MATCHES(formatCsv(empty), InvalidArgument, Message("trajectory table: no columns"));
}

TEST_CASE("column names allow letters, digits and _ . ( ) [ ] - only", "[io]") {
  for (const char* good : {"x", "sin(theta)", "q[3]", "d_theta", "x.dot", "u-1", "0"}) CHECK(isValidColumnName(good));
  for (const char* bad : {"", "a b", "x,y", "x\"", "x#", "θ", "a:b", "a\tb"}) CHECK_FALSE(isValidColumnName(bad));
}

TEST_CASE("readCsv of a missing file throws IoError", "[io]") {
  ScratchDirectory dir;
  REQUIRE_THROWS_MATCHES(readCsv(dir / "none.csv"), IoError,
                         Message("cannot open '" + (dir / "none.csv").string() + "': No such file or directory"));
}

TEST_CASE("readCsv names the file in its messages", "[io]") {
  ScratchDirectory dir;
  writePlain(dir / "bad.csv", "t,x\n0,zero\n");
  REQUIRE_THROWS_MATCHES(readCsv(dir / "bad.csv"), InvalidArgument,
                         Message((dir / "bad.csv").string() + ":2: column 2 ('x'): 'zero' is not a number"));
}

TEST_CASE("tables with missing values write NaN as an empty field and read it back as NaN", "[io]") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  TrajectoryTable table;
  table.columns = {"trial", "cost"};
  table.values.resize(2, 2);
  table.values << 0, nan, 1, 0.25;
  const std::string text = formatCsv(table, MissingValues::Empty);
  CHECK(text == "trial,cost\n0,\n1,0.25\n");
  const TrajectoryTable back = parseCsv(text, "r.csv", MissingValues::Empty);
  REQUIRE(back.values.rows() == 2);
  CHECK(std::isnan(back.values(0, 1)));
  CHECK(back.values(1, 1) == 0.25);
  // Trajectories have no missing values: an empty field and NaN stay errors by default.
  REQUIRE_THROWS_MATCHES(parseCsv(text, "t.csv"), InvalidArgument,
                         Message("t.csv:2: column 2 ('cost'): empty field, expected a number"));
  REQUIRE_THROWS_AS(formatCsv(table), InvalidArgument);
  // Infinities are never missing values.
  table.values(0, 1) = std::numeric_limits<double>::infinity();
  REQUIRE_THROWS_AS(formatCsv(table, MissingValues::Empty), InvalidArgument);
  REQUIRE_THROWS_AS(parseCsv("trial,cost\n0,inf\n", "r.csv", MissingValues::Empty), InvalidArgument);
}

TEST_CASE("a comment the writer could not write back is not read", "[io]") {
  CHECK_THROWS_WITH(parseCsv("#a\rb\nx\n1\n", "t.csv"), "t.csv:1: a carriage return inside a comment line");
  // Windows line ends are fine.
  CHECK(parseCsv("# a\r\nx\r\n1\r\n", "t.csv").comments == std::vector<std::string>{"a"});
}

TEST_CASE("the reader takes what pandas and R write: a byte-order mark, quoted names, row labels, '+'", "[io][interop]") {
  // pandas.DataFrame.to_csv(): an unnamed index column first.
  const TrajectoryTable pandas = parseCsv(",x,v\n0,1.5,2\n1,+3,-4e-1\n", "p.csv");
  CHECK(pandas.columns == std::vector<std::string>{"x", "v"});
  REQUIRE(pandas.values.rows() == 2);
  CHECK(pandas.values(1, 0) == 3.0);
  CHECK(pandas.values(1, 1) == -0.4);
  // R's write.csv(): quoted names, quoted row names, and the byte-order mark of "UTF-8-BOM".
  const TrajectoryTable r = parseCsv("\xEF\xBB\xBF\"\",\"x\",\"v\"\r\n\"1\",1,2\r\n\"2\",3,4\r\n", "r.csv");
  CHECK(r.columns == std::vector<std::string>{"x", "v"});
  CHECK(r.values(1, 1) == 4.0);
  // Without row labels, quoted names alone.
  CHECK(parseCsv("\"x\",\"v\"\n1,2\n", "q.csv").columns == std::vector<std::string>{"x", "v"});
  // A row that lacks its label is still an error, naming the unnamed column.
  CHECK_THROWS_WITH(parseCsv(",x,v\n1,2\n", "p.csv"),
                    Catch::Contains("p.csv:2: 2 fields, expected 3 (header has 3 columns, the first unnamed)"));
  // '+' alone, or twice, is not a number.
  CHECK_THROWS_WITH(parseCsv("x\n+\n", "a.csv"), Catch::Contains("'+' is not a number"));
  CHECK_THROWS_WITH(parseCsv("x\n++1\n", "a.csv"), Catch::Contains("'++1' is not a number"));
}
