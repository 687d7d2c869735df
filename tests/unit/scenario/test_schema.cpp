// The JSON Schema of scenario files: strict JSON, every registered type, the per-plant rules,
// and the copy kept in schemas/.
#include <catch2/catch.hpp>

#include <cctype>
#include <cstddef>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "pilco/io/spec.hpp"
#include "pilco/scenario/registry.hpp"
#include "pilco/scenario/scenario.hpp"
#include "scenario_testing.hpp"

using namespace pilco;
using namespace pilco::test;

namespace {

/// A strict JSON (RFC 8259) recogniser. YAML accepts more than JSON (unquoted keys, single
/// quotes, trailing text, comments), so yaml-cpp's acceptance alone does not show validity.
class JsonChecker {
 public:
  explicit JsonChecker(std::string_view text) : s_(text) {}

  /// Empty when the text is one valid JSON value; otherwise what is wrong and where.
  std::string check() {
    try {
      space();
      value();
      space();
      if (i_ != s_.size()) fail("trailing text");
    } catch (const std::runtime_error& e) {
      return e.what();
    }
    return "";
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw std::runtime_error(what + " at offset " + std::to_string(i_) + ": '" +
                             std::string(s_.substr(i_, 40)) + "'");
  }
  [[nodiscard]] char peek() const { return i_ < s_.size() ? s_[i_] : '\0'; }
  void expect(char c) {
    if (peek() != c) fail(std::string("expected '") + c + "'");
    ++i_;
  }
  void space() {
    while (i_ < s_.size() && (s_[i_] == ' ' || s_[i_] == '\n' || s_[i_] == '\t' || s_[i_] == '\r')) ++i_;
  }
  void literal(std::string_view word) {
    if (s_.substr(i_, word.size()) != word) fail("expected a value");
    i_ += word.size();
  }
  void string() {
    expect('"');
    while (true) {
      if (i_ >= s_.size()) fail("unterminated string");
      const char c = s_[i_++];
      if (c == '"') return;
      if (static_cast<unsigned char>(c) < 0x20) fail("control character in a string");
      if (c == '\\') {
        const char e = peek();
        ++i_;
        if (e == 'u') {
          for (int k = 0; k < 4; ++k) {
            if (!std::isxdigit(static_cast<unsigned char>(peek()))) fail("bad \\u escape");
            ++i_;
          }
        } else if (std::string_view("\"\\/bfnrt").find(e) == std::string_view::npos) {
          fail("bad escape");
        }
      }
    }
  }
  void digits() {
    if (!std::isdigit(static_cast<unsigned char>(peek()))) fail("expected a digit");
    while (std::isdigit(static_cast<unsigned char>(peek()))) ++i_;
  }
  void number() {
    if (peek() == '-') ++i_;
    if (peek() == '0') {
      ++i_;
    } else {
      digits();
    }
    if (peek() == '.') {
      ++i_;
      digits();
    }
    if (peek() == 'e' || peek() == 'E') {
      ++i_;
      if (peek() == '+' || peek() == '-') ++i_;
      digits();
    }
  }
  void value() {
    const char c = peek();
    if (c == '{') {
      ++i_;
      space();
      if (peek() == '}') {
        ++i_;
        return;
      }
      while (true) {
        space();
        string();
        space();
        expect(':');
        space();
        value();
        space();
        if (peek() == ',') {
          ++i_;
          continue;
        }
        expect('}');
        return;
      }
    }
    if (c == '[') {
      ++i_;
      space();
      if (peek() == ']') {
        ++i_;
        return;
      }
      while (true) {
        space();
        value();
        space();
        if (peek() == ',') {
          ++i_;
          continue;
        }
        expect(']');
        return;
      }
    }
    if (c == '"') return string();
    if (c == 't') return literal("true");
    if (c == 'f') return literal("false");
    if (c == 'n') return literal("null");
    if (c == '-' || std::isdigit(static_cast<unsigned char>(c))) return number();
    fail("expected a value");
  }

  std::string_view s_;
  std::size_t i_ = 0;
};

std::vector<std::string> strings(const YAML::Node& list) {
  std::vector<std::string> out;
  for (const auto& n : list) out.push_back(n.as<std::string>());
  return out;
}

template <class Registry>
std::vector<std::string> typesOf(const Registry& registry) {
  std::vector<std::string> types;
  for (const auto& e : registry.entries()) types.push_back(e.type);
  return types;
}

/// The `then` of the if/then case of `type` in an allOf list (an undefined node if none).
YAML::Node caseOf(const YAML::Node& allOf, const std::string& type) {
  for (const auto& c : allOf) {
    const YAML::Node condition = c["if"]["properties"]["type"]["const"];
    if (condition && condition.as<std::string>() == type) return c["then"];
  }
  return YAML::Node(YAML::NodeType::Undefined);
}

/// The rule of the root's allOf that applies to `plantType`.
YAML::Node plantRuleOf(const YAML::Node& root, const std::string& plantType) {
  for (const auto& rule : root["allOf"]) {
    const YAML::Node condition = rule["if"]["properties"]["plant"]["properties"]["type"]["const"];
    if (condition && condition.as<std::string>() == plantType) return rule["then"]["properties"];
  }
  return YAML::Node(YAML::NodeType::Undefined);
}

}  // namespace

TEST_CASE("the recogniser accepts JSON and nothing else", "[scenario][schema]") {
  CHECK(JsonChecker(R"({"a": [1, -2.5e-3, true, null, "x\n"], "b": {}})").check().empty());
  CHECK_FALSE(JsonChecker(R"({a: 1})").check().empty());
  CHECK_FALSE(JsonChecker(R"({"a": [1, 2,]})").check().empty());
  CHECK_FALSE(JsonChecker(R"({"a": 'x'})").check().empty());
  CHECK_FALSE(JsonChecker(R"({"a": 01})").check().empty());
  CHECK_FALSE(JsonChecker(R"({"a": 1} x)").check().empty());
  CHECK_FALSE(JsonChecker(R"({"a": .5})").check().empty());
}

TEST_CASE("the scenario schema is valid JSON", "[scenario][schema]") {
  const std::string schema = scenarioJsonSchema();
  const std::string problem = JsonChecker(schema).check();
  INFO(problem);
  CHECK(problem.empty());
  const YAML::Node root = YAML::Load(schema);
  REQUIRE(root.IsMap());
  CHECK(root["$schema"].as<std::string>() == "http://json-schema.org/draft-07/schema#");
  CHECK(root["title"].as<std::string>() == "pilco scenario file");
  CHECK(root["type"].as<std::string>() == "object");
  CHECK(root["additionalProperties"].as<bool>() == false);
  // The top-level keys and which of them are required.
  std::vector<std::string> keys;
  for (const auto& p : root["properties"]) keys.push_back(p.first.as<std::string>());
  CHECK(keys == std::vector<std::string>{"name", "description", "seed", "plant", "indices", "start",
                                         "policy", "cost", "dynmodel", "learning"});
  CHECK(strings(root["required"]) ==
        std::vector<std::string>{"plant", "indices", "start", "policy", "cost", "dynmodel", "learning"});
}

TEST_CASE("the schema lists every registered type", "[scenario][schema]") {
  const YAML::Node properties = YAML::Load(scenarioJsonSchema())["properties"];
  const auto check = [&](const std::string& key, const std::vector<std::string>& types) {
    INFO(key);
    const YAML::Node block = properties[key];
    CHECK(strings(block["properties"]["type"]["enum"]) == types);
    CHECK(strings(block["required"]) == std::vector<std::string>{"type"});
    REQUIRE(block["allOf"].size() == types.size());
    for (const auto& type : types) {
      INFO(type);
      const YAML::Node then = caseOf(block["allOf"], type);
      REQUIRE(then.IsDefined());
      CHECK(then["properties"]["type"]["const"].as<std::string>() == type);
      CHECK(then["additionalProperties"].as<bool>() == false);
    }
  };
  check("plant", typesOf(plants()));
  check("policy", typesOf(policies()));
  check("cost", typesOf(costs()));
  check("dynmodel", typesOf(dynamicsModels()));
}

TEST_CASE("the schema carries types, bounds and defaults", "[scenario][schema]") {
  const YAML::Node properties = YAML::Load(scenarioJsonSchema())["properties"];
  const YAML::Node cartPole = caseOf(properties["plant"]["allOf"], "cart_pole")["properties"];
  const YAML::Node dt = cartPole["sampling_time"];
  CHECK(dt["type"].as<std::string>() == "number");
  CHECK(dt["exclusiveMinimum"].as<double>() == 0.0);
  CHECK_FALSE(dt["default"]);
  CHECK(cartPole["ode_relative_tolerance"]["default"].as<double>() == 1e-12);
  CHECK(strings(cartPole["control_hold"]["enum"]) == std::vector<std::string>{"zoh", "foh", "lag"});
  CHECK(cartPole["control_hold"]["default"].as<std::string>() == "zoh");
  CHECK(cartPole["parameters"]["properties"]["pole_length"]["default"].as<double>() == 0.5);
  CHECK(cartPole["measurement_noise_std"]["items"]["minimum"].as<double>() == 0.0);
  const YAML::Node rbf = caseOf(properties["policy"]["allOf"], "rbf")["properties"];
  CHECK(rbf["basis_functions"]["type"].as<std::string>() == "integer");
  CHECK(rbf["basis_functions"]["default"].as<int>() == 10);
  CHECK(rbf["squash"]["default"].as<bool>() == true);
  const YAML::Node unicycle = caseOf(properties["plant"]["allOf"], "unicycle")["properties"];
  CHECK(strings(unicycle["equations"]["enum"]) == std::vector<std::string>{"physical", "original"});
  const YAML::Node optimiser = properties["learning"]["properties"]["optimiser"]["properties"];
  CHECK(optimiser["max_iterations"]["default"].as<int>() == 150);
  CHECK(optimiser["tolerance"]["default"].as<double>() == 1e-6);
  CHECK(optimiser["memory"]["default"].as<int>() == 100);
  CHECK(optimiser["evaluations_per_iteration"]["default"].as<int>() == 30);
  // The optimiser block may be left out entirely.
  CHECK(strings(properties["learning"]["required"]) == std::vector<std::string>{"horizon", "iterations"});
}

TEST_CASE("the schema has the per-plant rules", "[scenario][schema]") {
  const YAML::Node root = YAML::Load(scenarioJsonSchema());
  REQUIRE(root["allOf"].IsSequence());
  // One rule per plant whose variables are fixed in advance: all but linear_system, ode and
  // external, whose states the file names.
  CHECK(root["allOf"].size() + 3 == plants().entries().size());
  for (const auto& entry : plants().entries()) {
    INFO(entry.type);
    const bool named = entry.type == "linear_system" || entry.type == "ode" || entry.type == "external";
    CHECK(plantRuleOf(root, entry.type).IsDefined() == !named);
  }

  SECTION("cart-pole") {
    const YAML::Node rule = plantRuleOf(root, "cart_pole");
    const YAML::Node noise = rule["plant"]["properties"]["measurement_noise_std"];
    CHECK(noise["minItems"].as<int>() == 4);
    CHECK(noise["maxItems"].as<int>() == 4);
    CHECK(rule["start"]["properties"]["mean"]["minItems"].as<int>() == 4);
    CHECK(rule["start"]["properties"]["std"]["maxItems"].as<int>() == 4);
    CHECK(rule["policy"]["properties"]["max_control"]["minItems"].as<int>() == 1);
    CHECK(rule["policy"]["properties"]["max_control"]["maxItems"].as<int>() == 1);
    const std::vector<std::string> states{"x", "v", "dtheta", "theta"};
    CHECK(strings(rule["plant"]["properties"]["constraints"]["items"]["properties"]["state"]["enum"]) == states);
    const YAML::Node idx = rule["indices"]["properties"];
    CHECK(strings(idx["state"]["items"]["enum"]) == states);
    CHECK(idx["state"]["uniqueItems"].as<bool>());
    CHECK(strings(idx["angles"]["items"]["enum"]) == states);
    CHECK(strings(idx["difference_targets"]["items"]["enum"]) == states);
    const std::vector<std::string> augmented{"x",      "v",           "dtheta",      "theta",
                                             "sin(x)", "cos(x)",      "sin(v)",      "cos(v)",
                                             "sin(dtheta)", "cos(dtheta)", "sin(theta)", "cos(theta)"};
    CHECK(strings(idx["dynamics_inputs"]["items"]["enum"]) == augmented);
    CHECK(strings(idx["policy_inputs"]["items"]["enum"]) == augmented);
  }
  SECTION("double pendulum and unicycle") {
    const YAML::Node dp = plantRuleOf(root, "double_pendulum");
    CHECK(dp["policy"]["properties"]["max_control"]["maxItems"].as<int>() == 2);
    const YAML::Node pendubot = plantRuleOf(root, "pendubot");
    CHECK(pendubot["policy"]["properties"]["max_control"]["maxItems"].as<int>() == 1);
    const YAML::Node uni = plantRuleOf(root, "unicycle");
    CHECK(uni["plant"]["properties"]["measurement_noise_std"]["maxItems"].as<int>() == 12);
    // Constraints are on ODE states; indices may also name the augmented variables.
    CHECK(uni["plant"]["properties"]["constraints"]["items"]["properties"]["state"]["enum"].size() == 12);
    const std::vector<std::string> full = strings(uni["indices"]["properties"]["state"]["items"]["enum"]);
    CHECK(full.size() == 18);
    CHECK(full.back() == "yc");
    CHECK(uni["indices"]["properties"]["policy_inputs"]["items"]["enum"].size() == 54);
  }
}

TEST_CASE("the schema in schemas/ is the generated one", "[scenario][schema]") {
  // schemas/scenario.schema.json is what `pilco schema` prints; editors and the schema tests
  // validate files against it, so it must not fall behind the registry.
  const std::string committed = readText(repositoryRoot() / "schemas" / "scenario.schema.json");
  const std::string generated = scenarioJsonSchema();
  // Name the first line that differs rather than printing both texts.
  std::istringstream a(committed), b(generated);
  std::string la, lb;
  int line = 0;
  bool same = true;
  while (same) {
    ++line;
    const bool ha = static_cast<bool>(std::getline(a, la));
    const bool hb = static_cast<bool>(std::getline(b, lb));
    if (!ha && !hb) break;
    same = ha == hb && la == lb;
  }
  INFO("first difference at line " << line << ":\n  schemas/scenario.schema.json: " << la
                                   << "\n  scenarioJsonSchema():         " << lb);
  CHECK(same);
  CHECK(committed.size() == generated.size());
}

TEST_CASE("toJsonSchema writes a spec's constraints", "[scenario][schema]") {
  using namespace pilco::spec;
  const NodePtr spec = object(
      "a block", {required("rate", number("a rate", Range{0.0, 1.0, true, false}, 0.5)),
                  optional("name", string("a \"quoted\" name\nwith a line break", {"a", "b"}, std::string("a"))),
                  optional("counts", array("counts", integer("a count", Range{1.0, std::nullopt}), 2, 3))});
  const std::string text = toJsonSchema(*spec, "t", "https://example.invalid/t.json",
                                        {R"({"if": {"required": ["rate"]}, "then": {"required": ["name"]}})"});
  const std::string problem = JsonChecker(text).check();
  INFO(problem);
  CHECK(problem.empty());
  const YAML::Node root = YAML::Load(text);
  CHECK(root["$id"].as<std::string>() == "https://example.invalid/t.json");
  const YAML::Node rate = root["properties"]["rate"];
  CHECK(rate["exclusiveMinimum"].as<double>() == 0.0);
  CHECK(rate["maximum"].as<double>() == 1.0);
  CHECK(rate["default"].as<double>() == 0.5);
  // A field with a default is not required.
  CHECK_FALSE(root["required"]);
  CHECK(root["properties"]["name"]["description"].as<std::string>() == "a \"quoted\" name\nwith a line break");
  CHECK(root["properties"]["counts"]["minItems"].as<int>() == 2);
  CHECK(root["properties"]["counts"]["maxItems"].as<int>() == 3);
  CHECK(root["properties"]["counts"]["items"]["minimum"].as<int>() == 1);
  CHECK(strings(root["allOf"][0]["then"]["required"]) == std::vector<std::string>{"name"});
}
