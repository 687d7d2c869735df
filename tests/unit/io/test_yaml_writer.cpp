// The YAML records' writer: structure, exact numbers and texts that read back as texts.
#include <catch2/catch.hpp>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstring>
#include <limits>

#include "pilco/io/number_text.hpp"
#include "pilco/io/yaml_writer.hpp"

using namespace pilco;

TEST_CASE("YamlWriter writes comments, mappings, lists and the shortest exact numbers", "[io][yaml]") {
  YamlWriter w;
  w.comment("a record").beginMap();
  w.number("third", 0.1 + 0.2).integer("count", -3).unsignedInteger("seed", 18446744073709551615ULL);
  w.boolean("done", true).text("status", "Solve_Succeeded");
  w.key("list").beginSeq(true).number(1.5).number(-0.0).endSeq();
  w.key("entries").beginSeq().beginMap().text("start", "fresh 1").number("cost", 2).endMap().endSeq();
  const std::string text = w.endMap().str();
  CHECK(text ==
        "# a record\n"
        "third: 0.30000000000000004\n"
        "count: -3\n"
        "seed: 18446744073709551615\n"
        "done: true\n"
        "status: Solve_Succeeded\n"
        "list: [1.5, -0.0]\n"
        "entries:\n"
        "  - start: fresh 1\n"
        "    cost: 2\n");
  const YAML::Node back = YAML::Load(text);
  CHECK(back["third"].as<double>() == 0.1 + 0.2);
  CHECK(std::signbit(back["list"][1].as<double>()));
  CHECK(back["seed"].as<unsigned long long>() == 18446744073709551615ULL);
}

TEST_CASE("YamlWriter quotes every text a YAML reader could take for a number, boolean or null",
          "[io][yaml]") {
  for (const char* t : {"", "~", "null", "Null", "true", "False", "yes", "NO", "on", "off", "y", "n", "1", "-2",
                        "+3", "1e3", "0.5", ".5", "-.5", "0x1F", "0o17", "017", "1:30", ".inf", "-.inf", ".NaN"}) {
    INFO("'" << t << "'");
    YamlWriter w;
    const std::string text = w.beginMap().text("v", t).endMap().str();
    CHECK(text.find('"') != std::string::npos);
    const YAML::Node v = YAML::Load(text)["v"];
    CHECK(v.Scalar() == t);
    CHECK(v.Tag() == "!");  // quoted: a string to every reader
  }
  for (const char* t : {"Solve_Succeeded", "fresh 1", "configs/pendulum.yaml", "/tmp/run folder/x.yaml",
                        "../x.yaml", "nan.yaml"}) {
    INFO("'" << t << "'");
    YamlWriter w;
    const std::string text = w.beginMap().text("v", t).endMap().str();
    CHECK(YAML::Load(text)["v"].Scalar() == t);
  }
}

TEST_CASE("YamlWriter writes non-finite numbers as YAML's .nan and .inf", "[io][yaml]") {
  YamlWriter w;
  w.beginMap().number("a", std::numeric_limits<double>::quiet_NaN());
  w.number("b", -std::numeric_limits<double>::infinity());
  CHECK(w.endMap().str() == "a: .nan\nb: -.inf\n");
}

TEST_CASE("YamlWriter refuses an unbalanced structure", "[io][yaml]") {
  YamlWriter open;
  open.beginMap().number("a", 1);  // never closed
  CHECK_THROWS(open.str());
  YamlWriter extra;
  extra.beginMap().number("a", 1).endMap().endSeq();  // closes what it never opened
  CHECK_THROWS(extra.str());
}
