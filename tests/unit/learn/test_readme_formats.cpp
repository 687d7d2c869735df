// The README's "File formats" section against the readers' own key lists and the trials
// table's columns: a key added to a format, or renamed, fails here until the README says so.
#include <catch2/catch.hpp>

#include <fstream>
#include <sstream>
#include <string>

#include "pilco/scenario/registry.hpp"
#include "pilco/io/model_file.hpp"
#include "pilco/io/policy_file.hpp"
#include "pilco/learn/learning_run.hpp"

using namespace pilco;

namespace {

std::string readme() {
  std::ifstream in(std::string(PILCO_REFERENCE_DIR) + "/../../../README.md");
  REQUIRE(in);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

/// The README's text from the paragraph that starts with `title` to the next one in bold.
std::string section(const std::string& text, const std::string& title) {
  const auto begin = text.find("**" + title + "**");
  REQUIRE(begin != std::string::npos);
  const auto end = text.find("\n**", begin + title.size() + 4);
  return text.substr(begin, end == std::string::npos ? std::string::npos : end - begin);
}

/// Whether `text` has a line that starts with "key:".
bool hasKeyLine(const std::string& text, std::string_view key) {
  std::string needle = "\n";
  needle.append(key);
  needle += ':';
  return text.find(needle) != std::string::npos;
}

/// Whether `text` has "key: " anywhere (a key of a flow mapping).
bool hasKey(const std::string& text, std::string_view key) {
  std::string needle(key);
  needle += ": ";
  return text.find(needle) != std::string::npos;
}

}  // namespace

TEST_CASE("the README's model-file example shows every key the reader knows", "[learn][readme]") {
  const std::string model = section(readme(), "Model files");
  for (std::string_view key : modelFileKeys()) {
    INFO(key);
    CHECK(hasKeyLine(model, key));
  }
  for (std::string_view key : modelDiagnosticsKeys()) {
    INFO("diagnostics: " << key);
    CHECK(hasKey(model, key));
  }
  for (std::string_view key : modelInducingTrainingKeys()) {
    INFO("inducing_training: " << key);
    CHECK(hasKey(model, key));
  }
}

TEST_CASE("the README's policy-file example shows every key the reader knows", "[learn][readme]") {
  const std::string policy = section(readme(), "Policy files");
  for (const std::string& key : policyFileKeys(policyFileLayouts())) {
    INFO(key);
    CHECK(hasKeyLine(policy, key));
  }
}

TEST_CASE("the README lists the columns of trials.csv as the run writes them", "[learn][readme]") {
  const std::string runs = section(readme(), "Run folders");
  std::string csv;
  for (const std::string& column : trialsColumns()) csv += (csv.empty() ? "" : ",") + column;
  INFO(csv);
  CHECK(runs.find("`" + csv + "`") != std::string::npos);
}
