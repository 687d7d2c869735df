// The lock that keeps two processes (or two writers in one) out of one output folder, and the
// YAML text checks that run before the parser.
#include <sys/wait.h>
#include <unistd.h>

#include <optional>

#include "io_testing.hpp"
#include "pilco/core/error.hpp"
#include "pilco/io/folder_lock.hpp"
#include "pilco/io/io_error.hpp"
#include "pilco/io/yaml_input.hpp"

using namespace pilco;
using namespace pilco::test;
using Catch::Matchers::Contains;

TEST_CASE("a folder lock is exclusive while held and free once released", "[io]") {
  ScratchDirectory dir;
  const std::filesystem::path folder = dir / "run";
  std::optional<FolderLock> first;
  first.emplace(folder);  // creates the folder
  CHECK(std::filesystem::is_directory(folder));
  CHECK_THROWS_WITH(FolderLock(folder), Contains("is in use by another pilco process"));
  // Another process is refused too, and learns it from its exit code.
  const pid_t child = ::fork();
  if (child == 0) {
    try {
      FolderLock again(folder);
      ::_exit(0);
    } catch (const IoError&) {
      ::_exit(3);
    }
  }
  int status = 0;
  REQUIRE(::waitpid(child, &status, 0) == child);
  CHECK(WEXITSTATUS(status) == 3);
  first.reset();
  CHECK_NOTHROW(FolderLock(folder));
}

TEST_CASE("YAML text checks report their position and cause", "[io]") {
  CHECK_THROWS_WITH(loadYamlDocument("a: 1\n\tb: 2\n", "f.yaml"),
                    "f.yaml:2:1: a tab in the indentation; YAML indents with spaces only");
  CHECK_THROWS_WITH(loadYamlDocument("a: 'x\nb: 2\n", "f.yaml"),
                    "f.yaml:1:4: a quoted value opened here is not closed on its line (missing ')");
  CHECK_THROWS_WITH(loadYamlDocument(std::string("a: [1, ") + std::string(1, '\0') + "]\n", "f.yaml"),
                    Contains("f.yaml:1:8: a control character (byte 0x00)"));
  CHECK_THROWS_WITH(loadYamlDocument("a: [1, 2\n", "f.yaml"), Contains("f.yaml:2:1: malformed YAML: "));
  std::string deep = "a:\n";
  for (int i = 1; i <= 40; ++i) deep += std::string(static_cast<std::size_t>(2 * i), ' ') + "b:\n";
  CHECK_THROWS_WITH(loadYamlDocument(deep, "f.yaml"), Contains("nested more than 32 levels deep"));
  // What is fine: quotes in comments and inside words, escaped quotes.
  const YAML::Node document = loadYamlDocument("a: \"x \\\" y\"  # it's\nb: it's\nc: 'it''s'\nd: 1\n", "f.yaml");
  CHECK(document["a"].as<std::string>() == "x \" y");
  CHECK(document["b"].as<std::string>() == "it's");
  CHECK(document["c"].as<std::string>() == "it's");
  CHECK(document["d"].as<int>() == 1);
  // Streams on which yaml-cpp's LoadAll never returns.
  CHECK_THROWS_WITH(loadYamlDocument(",a\n", "f.yaml"), "f.yaml:1:1: a ',' outside a [...] list or {...} mapping");
  CHECK_THROWS_WITH(loadYamlDocument("a: 1\nb: , 2\n", "f.yaml"), Contains("f.yaml:2:4: a ','"));
  CHECK(loadYamlDocument("a: x, y\n", "f.yaml")["a"].as<std::string>() == "x, y");
  CHECK_THROWS_WITH(loadYamlDocument("]\n", "f.yaml"), Contains("malformed YAML"));
  CHECK_THROWS_WITH(loadYamlDocument("a: 1\n---\nb: 2\n", "f.yaml"),
                    "f.yaml:2:1: a second YAML document; the file holds exactly one");
}

TEST_CASE("a scalar's form decides what it can be read as", "[io]") {
  const YAML::Node doc = YAML::Load("{plain: 0.1, quoted: '0.1', str: !!str 0.1, float: !!float 1, int: !!int 2, "
                                    "custom: !mine 3}");
  CHECK(yamlScalarFormProblem(doc["plain"], YamlScalarType::number).empty());
  CHECK(yamlScalarFormProblem(doc["quoted"], YamlScalarType::number) == "the quoted string '0.1'");
  CHECK(yamlScalarFormProblem(doc["quoted"], YamlScalarType::text).empty());
  CHECK(yamlScalarFormProblem(doc["str"], YamlScalarType::number) == "'0.1' tagged !!str");
  CHECK(yamlScalarFormProblem(doc["str"], YamlScalarType::text).empty());
  CHECK(yamlScalarFormProblem(doc["float"], YamlScalarType::number).empty());
  CHECK(yamlScalarFormProblem(doc["float"], YamlScalarType::integer) == "'1' tagged !!float");
  CHECK(yamlScalarFormProblem(doc["int"], YamlScalarType::integer).empty());
  CHECK(yamlScalarFormProblem(doc["custom"], YamlScalarType::number) == "'3' tagged !mine");
}
