// YAML scalars written for any YAML reader: numbers (shortest round trip, -0, non-finite) and names.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <string>

#include <yaml-cpp/yaml.h>

#include "pilco/io/internal/yaml_text.hpp"

using namespace pilco;

namespace {
std::string yamlNumber(double v) {
  std::string out;
  appendYamlNumber(out, v);
  return out;
}
}  // namespace

TEST_CASE("YAML numbers read back as the same double, non-finite ones as YAML's .nan and .inf", "[io]") {
  for (const double v : {0.1, -2.5, 1e300, 5e-324, 3.0, 0.30000000000000004}) {
    CHECK(YAML::Load(yamlNumber(v)).as<double>() == v);
  }
  CHECK(yamlNumber(-0.0) == "-0.0");
  CHECK(std::signbit(YAML::Load(yamlNumber(-0.0)).as<double>()));
  constexpr double inf = std::numeric_limits<double>::infinity();
  CHECK(yamlNumber(std::numeric_limits<double>::quiet_NaN()) == ".nan");
  CHECK(yamlNumber(inf) == ".inf");
  CHECK(yamlNumber(-inf) == "-.inf");
  CHECK(std::isnan(YAML::Load(".nan").as<double>()));
  CHECK(YAML::Load(yamlNumber(-inf)).as<double>() == -inf);
}
