#include "pilco/io/spec.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <limits>
#include <set>
#include <sstream>
#include <stdexcept>
#include <system_error>
#include <variant>

#include "pilco/core/counted.hpp"
#include "pilco/io/number_text.hpp"
#include "pilco/io/yaml_input.hpp"
#include "pilco/io/yaml_writer.hpp"

namespace pilco::spec {

namespace {

std::shared_ptr<Node> make(Kind kind, std::string description) {
  auto node = std::make_shared<Node>();
  node->kind = kind;
  node->description = std::move(description);
  return node;
}

/// Where a value sits: the field ("a.b", "a[2]") and, below an array with an item label, its
/// place inside that field ("row 2, entry 3"), which messages give after the field's name.
struct Path {
  std::string field;
  std::string position;
};

Path member(const Path& path, const std::string& name) {
  if (!path.position.empty()) return {path.field, path.position + ", " + name};
  return {path.field.empty() ? name : path.field + "." + name, {}};
}

Path item(const Path& path, const Node& array, std::size_t i) {
  const std::string index = std::to_string(i);
  if (!array.itemLabel.empty()) {
    const std::string place = array.itemLabel + " " + std::to_string(i + 1);
    return {path.field, path.position.empty() ? place : path.position + ", " + place};
  }
  if (!path.position.empty()) return {path.field, path.position + "[" + index + "]"};
  return {path.field + "[" + index + "]", {}};
}

std::string fieldName(const Path& path) {
  if (path.field.empty()) return "the top level";
  return "field '" + path.field + "'" + (path.position.empty() ? "" : ": " + path.position);
}

[[noreturn]] void fail(const std::string& source, const YAML::Mark& mark, const Path& path,
                       const std::string& message) {
  throw InputError(location(source, mark) + ": " + fieldName(path) + ": " + message);
}

YAML::Node validateAt(const YAML::Node& input, const Node& spec, const std::string& source, const Path& path);

std::string join(const std::vector<std::string>& items, const std::string& separator) {
  std::string out;
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (i > 0) out += separator;
    out += items[i];
  }
  return out;
}

// Edit distance, to suggest the key the user probably meant.
std::size_t editDistance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

std::string suggestion(const std::string& word, const std::vector<std::string>& known) {
  std::string best;
  std::size_t bestDistance = std::numeric_limits<std::size_t>::max();
  for (const auto& k : known) {
    const std::size_t d = editDistance(word, k);
    if (d < bestDistance) {
      bestDistance = d;
      best = k;
    }
  }
  if (!best.empty() && bestDistance <= std::max<std::size_t>(2, word.size() / 3)) {
    return " (did you mean '" + best + "'?)";
  }
  return "";
}

std::string describeValue(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Null: return "an empty value";
    case YAML::NodeType::Sequence: return "a list";
    case YAML::NodeType::Map: return "a mapping";
    case YAML::NodeType::Scalar: return "'" + node.Scalar() + "'";
    default: return "nothing";
  }
}

/// The scalar's text as a decimal number, whatever its tag (callers check the form first).
std::optional<double> parseDouble(const YAML::Node& node) {
  if (!node.IsScalar()) return std::nullopt;
  std::string_view text = node.Scalar();
  if (!text.empty() && text[0] == '+') text.remove_prefix(1);
  if (text.empty()) return std::nullopt;
  // Decimal numbers only: not YAML's .inf and .nan, nor the words "inf" and "nan".
  const char first = text[0] == '-' ? (text.size() > 1 ? text[1] : '\0') : text[0];
  if (!(std::isdigit(static_cast<unsigned char>(first)) || first == '.')) return std::nullopt;
  const ParsedNumber parsed = parseNumber(text);
  if (parsed.status != NumberStatus::ok) return std::nullopt;
  return parsed.value;
}

std::string rangeText(const Range& r) {
  std::vector<std::string> parts;
  if (r.min) parts.push_back((r.exclusiveMin ? "> " : ">= ") + formatShortest(*r.min));
  if (r.max) parts.push_back((r.exclusiveMax ? "< " : "<= ") + formatShortest(*r.max));
  return join(parts, " and ");
}

bool inRange(double v, const Range& r) {
  if (r.min && (r.exclusiveMin ? !(v > *r.min) : !(v >= *r.min))) return false;
  if (r.max && (r.exclusiveMax ? !(v < *r.max) : !(v <= *r.max))) return false;
  return true;
}

YAML::Node validateScalar(const YAML::Node& input, const Node& spec, const std::string& source,
                          const Path& path) {
  const auto bad = [&](const std::string& what) {
    throw InputError(location(source, input.Mark()) + ": " + fieldName(path) + ": expected " +
                     expected(spec) + ", got " + what);
  };
  switch (spec.kind) {
    case Kind::Number:
    case Kind::Integer: {
      if (!input.IsScalar()) bad(describeValue(input));
      if (spec.unsigned64) {
        const std::string& t = input.Scalar();
        if (t.empty() || t.size() > 20 || t.find_first_not_of("0123456789") != std::string::npos ||
            (t.size() > 1 && t[0] == '0'))
          bad(describeValue(input));
        std::uint64_t value = 0;
        const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), value);
        if (ec != std::errc() || end != t.data() + t.size()) bad("'" + t + "', too large");
        return YAML::Node(t);
      }
      if (spec.signed64) {
        if (const std::string form = yamlScalarFormProblem(input, YamlScalarType::integer); !form.empty()) bad(form);
        const std::string& t = input.Scalar();
        if (hasLeadingZero(t)) fail(source, input.Mark(), path, leadingZeroText(t));
        long long value = 0;
        const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), value);
        if (ec == std::errc::result_out_of_range) bad("'" + t + "', out of range");
        if (ec != std::errc() || end != t.data() + t.size()) bad(describeValue(input));
        return YAML::Node(t);
      }
      const std::string form = yamlScalarFormProblem(
          input, spec.kind == Kind::Integer ? YamlScalarType::integer : YamlScalarType::number);
      if (!form.empty()) bad(form);
      if (hasLeadingZero(input.Scalar())) {
        fail(source, input.Mark(), path, leadingZeroText(input.Scalar()));
      }
      const auto value = parseDouble(input);
      if (!value) bad(describeValue(input));
      if (spec.kind == Kind::Integer) {
        // Plain decimal digits only (no fraction, exponent or sign other than '-'), and small
        // enough to be exact in a double and to fit every integer type it is read into.
        const std::string& t = input.Scalar();
        const std::size_t start = (!t.empty() && (t[0] == '-' || t[0] == '+')) ? 1 : 0;
        const bool digits = t.size() > start &&
                            std::all_of(t.begin() + static_cast<std::ptrdiff_t>(start), t.end(),
                                        [](char c) { return std::isdigit(static_cast<unsigned char>(c)); });
        if (!digits || std::fabs(*value) > 9007199254740991.0) bad(describeValue(input));
      }
      if (!inRange(*value, spec.range)) bad(describeValue(input));
      // The effective value in one canonical decimal form, so that every later reader (and
      // every other YAML tool reading the effective scenario) sees the same number.
      if (spec.kind == Kind::Integer) return YAML::Node(std::to_string(static_cast<long long>(*value)));
      return YAML::Node(formatShortest(*value));
    }
    case Kind::Boolean: {
      if (!input.IsScalar()) bad(describeValue(input));
      if (const std::string form = yamlScalarFormProblem(input, YamlScalarType::boolean); !form.empty()) bad(form);
      const std::string& t = input.Scalar();
      if (t == "true" || t == "True") return YAML::Node("true");
      if (t == "false" || t == "False") return YAML::Node("false");
      bad(describeValue(input));
      break;
    }
    case Kind::String: {
      if (!input.IsScalar()) bad(describeValue(input));
      if (const std::string form = yamlScalarFormProblem(input, YamlScalarType::text); !form.empty()) bad(form);
      if (input.Tag() == "?" && parseDouble(input)) bad("the number " + describeValue(input) + " (quote it for a text)");
      const std::string& t = input.Scalar();
      if (!spec.choices.empty() &&
          std::find(spec.choices.begin(), spec.choices.end(), t) == spec.choices.end()) {
        fail(source, input.Mark(), path,
             "unknown value '" + t + "'" + suggestion(t, spec.choices) +
                 "; expected one of: " + join(spec.choices, ", "));
      }
      if (spec.safeName && !isSafeName(t)) bad("'" + t + "'");
      YAML::Node out(t);
      out.SetTag("!");  // a string: written quoted where it would read as something else
      return out;
    }
    default: break;
  }
  return input;
}

YAML::Node validateObject(const YAML::Node& input, const Node& spec, const std::string& source,
                          const Path& path) {
  if (!input.IsMap()) {
    fail(source, input.Mark(), path, "expected " + expected(spec) + ", got " + describeValue(input));
  }
  std::vector<std::string> known;
  for (const auto& p : spec.properties) known.push_back(p.name);
  std::set<std::string> seen;
  for (const auto& entry : input) {
    const YAML::Node key = entry.first;
    const std::string name = key.IsScalar() ? key.Scalar() : std::string("?");
    const Path keyPath = member(path, name);
    if (!key.IsScalar()) fail(source, key.Mark(), path, "keys must be plain names");
    if (!seen.insert(name).second) fail(source, key.Mark(), keyPath, "appears twice");
    if (std::find(known.begin(), known.end(), name) == known.end()) {
      fail(source, key.Mark(), keyPath,
           "unknown field" + suggestion(name, known) + "; allowed here: " + join(known, ", "));
    }
  }
  YAML::Node out(YAML::NodeType::Map);
  for (const auto& p : spec.properties) {
    const Path childPath = member(path, p.name);
    const YAML::Node child = input[p.name];
    if (child.IsDefined()) {
      if (child.IsNull()) {
        fail(source, child.Mark(), childPath,
             "expected " + expected(*p.spec) + ", got an empty value");
      }
      out[p.name] = validateAt(child, *p.spec, source, childPath);
    } else if (p.spec->defaultValue) {
      out[p.name] = YAML::Clone(*p.spec->defaultValue);
    } else if (p.required) {
      fail(source, input.Mark(), childPath,
           "missing required field (" + p.spec->description + "; " + expected(*p.spec) + ")");
    }
  }
  return out;
}

// --- JSON output ---------------------------------------------------------------------------

struct Json;
using JsonObject = std::vector<std::pair<std::string, Json>>;
using JsonArray = std::vector<Json>;
struct Raw {
  std::string text;  ///< a number or literal, written as is
};
// The special members are declared here and defined below, once Json is complete: left
// implicit, checking whether Json can be built would instantiate the destructor of a list of
// (key, Json) pairs while Json is still being defined (clang refuses that).
struct Json {
  Json();
  Json(Raw v);
  Json(std::string v);
  Json(JsonArray v);
  Json(JsonObject v);
  Json(const Json&);
  Json(Json&&) noexcept;
  Json& operator=(const Json&);
  Json& operator=(Json&&) noexcept;
  ~Json();
  std::variant<Raw, std::string, JsonArray, JsonObject> value;
};
Json::Json() = default;
Json::Json(Raw v) : value(std::move(v)) {}
Json::Json(std::string v) : value(std::move(v)) {}
Json::Json(JsonArray v) : value(std::move(v)) {}
Json::Json(JsonObject v) : value(std::move(v)) {}
Json::Json(const Json&) = default;
Json::Json(Json&&) noexcept = default;
Json& Json::operator=(const Json&) = default;
Json& Json::operator=(Json&&) noexcept = default;
Json::~Json() = default;

std::string quote(const std::string& s) {
  std::string out = "\"";
  for (const char c : s) {
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\t': out += "\\t"; break;
      default: out += c;
    }
  }
  return out + "\"";
}

void dump(const Json& json, int indent, std::string& out) {
  const std::string pad(static_cast<std::size_t>(indent + 2), ' ');
  const std::string closePad(static_cast<std::size_t>(indent), ' ');
  if (const auto* raw = std::get_if<Raw>(&json.value)) {
    out += raw->text;
  } else if (const auto* str = std::get_if<std::string>(&json.value)) {
    out += quote(*str);
  } else if (const auto* arr = std::get_if<JsonArray>(&json.value)) {
    bool simple = std::all_of(arr->begin(), arr->end(), [](const Json& j) {
      return std::holds_alternative<Raw>(j.value) || std::holds_alternative<std::string>(j.value);
    });
    if (arr->empty()) {
      out += "[]";
    } else if (simple) {
      out += "[";
      for (std::size_t i = 0; i < arr->size(); ++i) {
        if (i > 0) out += ", ";
        dump((*arr)[i], indent, out);
      }
      out += "]";
    } else {
      out += "[\n";
      for (std::size_t i = 0; i < arr->size(); ++i) {
        out += pad;
        dump((*arr)[i], indent + 2, out);
        out += i + 1 < arr->size() ? ",\n" : "\n";
      }
      out += closePad + "]";
    }
  } else if (const auto* obj = std::get_if<JsonObject>(&json.value)) {
    if (obj->empty()) {
      out += "{}";
      return;
    }
    out += "{\n";
    for (std::size_t i = 0; i < obj->size(); ++i) {
      out += pad + quote((*obj)[i].first) + ": ";
      dump((*obj)[i].second, indent + 2, out);
      out += i + 1 < obj->size() ? ",\n" : "\n";
    }
    out += closePad + "}";
  }
}

Json jsonValue(const YAML::Node& value, const Node& spec) {
  switch (spec.kind) {
    case Kind::Number:
    case Kind::Integer: return {Raw{formatShortest(*parseDouble(value))}};
    case Kind::Boolean: return {Raw{value.Scalar()}};
    case Kind::String: return {value.Scalar()};
    case Kind::Array: {
      JsonArray arr;
      for (const auto& item : value) arr.push_back(jsonValue(item, *spec.items));
      return {arr};
    }
    case Kind::OneOf:
      // The option of the value's shape, as validation chooses it.
      for (const auto& o : spec.options) {
        const bool list = o->kind == Kind::Array;
        const bool scalar = o->kind == Kind::Number || o->kind == Kind::Integer ||
                            o->kind == Kind::Boolean || o->kind == Kind::String;
        if ((list && value.IsSequence()) || (scalar && value.IsScalar())) return jsonValue(value, *o);
      }
      return {std::string(toYaml(value))};
    default: return {std::string(toYaml(value))};
  }
}

Json schemaOf(const Node& spec);

Json objectSchema(const Node& spec, const std::optional<std::string>& typeConst) {
  JsonObject out;
  out.emplace_back("type", Json{std::string("object")});
  if (!spec.description.empty()) out.emplace_back("description", Json{spec.description});
  JsonObject props;
  JsonArray req;
  if (typeConst) {
    props.emplace_back("type", Json{JsonObject{{"const", Json{*typeConst}}}});
    req.push_back(Json{std::string("type")});
  }
  for (const auto& p : spec.properties) {
    props.emplace_back(p.name, schemaOf(*p.spec));
    if (p.required && !p.spec->defaultValue) req.push_back(Json{p.name});
  }
  out.emplace_back("properties", Json{props});
  if (!req.empty()) out.emplace_back("required", Json{req});
  out.emplace_back("additionalProperties", Json{Raw{"false"}});
  return {out};
}

Json schemaOf(const Node& spec) {
  JsonObject out;
  const auto describe = [&] {
    if (!spec.description.empty()) out.emplace_back("description", Json{spec.description});
  };
  const auto withDefault = [&] {
    if (spec.defaultValue) out.emplace_back("default", jsonValue(*spec.defaultValue, spec));
  };
  switch (spec.kind) {
    case Kind::Number:
    case Kind::Integer: {
      out.emplace_back("type", Json{std::string(spec.kind == Kind::Number ? "number" : "integer")});
      describe();
      const Range& r = spec.range;
      if (r.min) out.emplace_back(r.exclusiveMin ? "exclusiveMinimum" : "minimum", Json{Raw{formatShortest(*r.min)}});
      if (r.max) out.emplace_back(r.exclusiveMax ? "exclusiveMaximum" : "maximum", Json{Raw{formatShortest(*r.max)}});
      if (spec.unsigned64) out.emplace_back("maximum", Json{Raw{"18446744073709551615"}});
      if (spec.signed64) {
        out.emplace_back("minimum", Json{Raw{"-9223372036854775808"}});
        out.emplace_back("maximum", Json{Raw{"9223372036854775807"}});
      }
      withDefault();
      return {out};
    }
    case Kind::Boolean:
      out.emplace_back("type", Json{std::string("boolean")});
      describe();
      withDefault();
      return {out};
    case Kind::String: {
      out.emplace_back("type", Json{std::string("string")});
      describe();
      if (spec.safeName) {
        out.emplace_back("pattern", Json{std::string("^[A-Za-z0-9][A-Za-z0-9._-]*$")});
        out.emplace_back("maxLength", Json{Raw{std::to_string(kMaxNameLength)}});
      }
      if (!spec.choices.empty()) {
        JsonArray e;
        for (const auto& c : spec.choices) e.push_back(Json{c});
        out.emplace_back("enum", Json{e});
      }
      withDefault();
      return {out};
    }
    case Kind::Array: {
      out.emplace_back("type", Json{std::string("array")});
      describe();
      out.emplace_back("items", schemaOf(*spec.items));
      if (spec.minItems) out.emplace_back("minItems", Json{Raw{std::to_string(*spec.minItems)}});
      if (spec.maxItems) out.emplace_back("maxItems", Json{Raw{std::to_string(*spec.maxItems)}});
      withDefault();
      return {out};
    }
    case Kind::Object: return objectSchema(spec, std::nullopt);
    case Kind::Map:
      out.emplace_back("type", Json{std::string("object")});
      describe();
      out.emplace_back("additionalProperties", schemaOf(*spec.items));
      if (spec.minItems) out.emplace_back("minProperties", Json{Raw{std::to_string(*spec.minItems)}});
      return {out};
    case Kind::Any:
      describe();
      out.emplace_back("not", Json{JsonObject{{"type", Json{std::string("null")}}}});
      return {out};
    case Kind::OneOf: {
      describe();
      withDefault();
      JsonArray forms;
      for (const auto& o : spec.options) forms.push_back(schemaOf(*o));
      out.emplace_back("anyOf", Json{forms});
      return {out};
    }
    case Kind::Choice: {
      out.emplace_back("type", Json{std::string("object")});
      describe();
      JsonArray names;
      JsonArray cases;
      for (const auto& [name, alternative] : spec.alternatives) {
        names.push_back(Json{name});
        JsonObject condition{{"properties", Json{JsonObject{{"type", Json{JsonObject{{"const", Json{name}}}}}}}}};
        Node withoutType = *alternative;
        withoutType.properties.erase(withoutType.properties.begin());  // "type" comes first
        cases.push_back(Json{JsonObject{{"if", Json{condition}},
                                        {"then", objectSchema(withoutType, name)}}});
      }
      out.emplace_back("properties", Json{JsonObject{{"type", Json{JsonObject{{"enum", Json{names}}}}}}});
      out.emplace_back("required", Json{JsonArray{Json{std::string("type")}}});
      out.emplace_back("allOf", Json{cases});
      return {out};
    }
  }
  return {out};
}

void emit(YAML::Emitter& e, const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Map:
      e << YAML::BeginMap;
      for (const auto& entry : node) {
        e << YAML::Key << entry.first.Scalar() << YAML::Value;
        emit(e, entry.second);
      }
      e << YAML::EndMap;
      break;
    case YAML::NodeType::Sequence: {
      const bool flat = std::all_of(node.begin(), node.end(),
                                    [](const YAML::Node& n) { return n.IsScalar(); });
      e << (flat ? YAML::Flow : YAML::Block) << YAML::BeginSeq;
      for (const auto& item : node) emit(e, item);
      e << YAML::EndSeq;
      break;
    }
    case YAML::NodeType::Scalar: {
      const std::string& t = node.Scalar();
      const bool ambiguous = needsYamlQuotes(t);
      if (node.Tag() == "!" && ambiguous) {
        e << YAML::DoubleQuoted << t;
      } else {
        e << t;
      }
      break;
    }
    default: e << YAML::Null; break;
  }
}

}  // namespace

NodePtr number(std::string description, Range range, std::optional<double> def) {
  auto n = make(Kind::Number, std::move(description));
  n->range = range;
  if (def) n->defaultValue = YAML::Node(formatShortest(*def));
  return n;
}

NodePtr integer(std::string description, Range range, std::optional<long long> def) {
  auto n = make(Kind::Integer, std::move(description));
  n->range = range;
  if (def) n->defaultValue = YAML::Node(std::to_string(*def));
  return n;
}

NodePtr boolean(std::string description, std::optional<bool> def) {
  auto n = make(Kind::Boolean, std::move(description));
  if (def) n->defaultValue = YAML::Node(*def ? "true" : "false");
  return n;
}

NodePtr string(std::string description, std::vector<std::string> choices,
               std::optional<std::string> def) {
  auto n = make(Kind::String, std::move(description));
  n->choices = std::move(choices);
  if (def) n->defaultValue = YAML::Node(*def);
  return n;
}

NodePtr safeName(std::string description) {
  auto n = make(Kind::String, std::move(description));
  n->safeName = true;
  return n;
}

bool isSafeName(const std::string& name) {
  const auto alphanumeric = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) != 0; };
  return !name.empty() && name.size() <= kMaxNameLength && alphanumeric(name[0]) &&
         std::all_of(name.begin(), name.end(),
                     [&](char c) { return alphanumeric(c) || c == '.' || c == '_' || c == '-'; });
}

NodePtr array(std::string description, NodePtr items, std::optional<std::size_t> minItems,
              std::optional<std::size_t> maxItems, std::optional<YAML::Node> def) {
  auto n = make(Kind::Array, std::move(description));
  n->items = std::move(items);
  n->minItems = minItems;
  n->maxItems = maxItems;
  n->defaultValue = std::move(def);
  return n;
}

NodePtr numbers(std::string description, Range range, std::optional<std::size_t> minItems,
                std::optional<YAML::Node> def) {
  return array(std::move(description), number("", range), minItems, std::nullopt, std::move(def));
}

NodePtr matrix(std::string description, std::optional<YAML::Node> def) {
  return array(std::move(description), numbers("a row"), std::nullopt, std::nullopt,
               std::move(def));
}

NodePtr numberList(std::string description, Range range) {
  auto n = std::make_shared<Node>(*labelled("entry", numbers(std::move(description), range)));
  n->inPlace = true;
  n->expectation = "a list of numbers";
  return n;
}

NodePtr numberRows(std::string description) {
  auto n = std::make_shared<Node>(*labelled("row", array(std::move(description), numberList("a row"))));
  n->inPlace = true;
  n->expectation = "a list of rows, each a list of numbers";
  return n;
}

NodePtr labelled(std::string label, NodePtr array) {
  auto n = std::make_shared<Node>(*array);
  n->itemLabel = std::move(label);
  return n;
}

NodePtr object(std::string description, std::vector<Property> properties) {
  auto n = make(Kind::Object, std::move(description));
  n->properties = std::move(properties);
  return n;
}

NodePtr defaultedObject(std::string description, std::vector<Property> properties) {
  auto n = make(Kind::Object, std::move(description));
  YAML::Node def(YAML::NodeType::Map);
  for (const auto& p : properties) {
    if (!p.spec->defaultValue) throw std::logic_error("defaultedObject: field without a default");
    def[p.name] = YAML::Clone(*p.spec->defaultValue);
  }
  n->properties = std::move(properties);
  n->defaultValue = def;
  return n;
}

NodePtr choice(std::string description, std::vector<std::pair<std::string, NodePtr>> alternatives) {
  auto n = make(Kind::Choice, std::move(description));
  std::vector<std::string> names;
  for (const auto& a : alternatives) names.push_back(a.first);
  for (auto& [name, alternative] : alternatives) {
    auto withType = std::make_shared<Node>(*alternative);
    withType->properties.insert(withType->properties.begin(),
                                required("type", string("the component type", names)));
    n->alternatives.emplace_back(name, withType);
  }
  return n;
}

NodePtr mapOf(std::string description, NodePtr values, std::optional<std::size_t> minEntries) {
  auto n = make(Kind::Map, std::move(description));
  n->items = std::move(values);
  n->minItems = minEntries;
  return n;
}

NodePtr any(std::string description) { return make(Kind::Any, std::move(description)); }

NodePtr oneOf(std::string description, std::vector<NodePtr> options) {
  auto n = make(Kind::OneOf, std::move(description));
  n->options = std::move(options);
  return n;
}

NodePtr seed(std::string description) {
  auto n = make(Kind::Integer, std::move(description));
  n->unsigned64 = true;
  n->range.min = 0;
  n->expectation = "a seed (a whole number from 0)";
  return n;
}

NodePtr wholeNumber(std::string description) {
  auto n = make(Kind::Integer, std::move(description));
  n->signed64 = true;
  n->expectation = "a whole number";
  return n;
}

NodePtr expecting(std::string expectation, NodePtr node) {
  auto n = std::make_shared<Node>(*node);
  n->expectation = std::move(expectation);
  return n;
}

Property required(std::string name, NodePtr spec) { return {std::move(name), std::move(spec), true}; }
Property optional(std::string name, NodePtr spec) { return {std::move(name), std::move(spec), false}; }

Eigen::VectorXd vectorOf(const YAML::Node& list) {
  Eigen::VectorXd v(static_cast<Eigen::Index>(list.size()));
  for (std::size_t i = 0; i < list.size(); ++i) v(static_cast<Eigen::Index>(i)) = list[i].as<double>();
  return v;
}

double numberOf(const YAML::Node& number) {
  const auto value = parseDouble(number);
  if (!value) throw std::logic_error("spec::numberOf: '" + number.Scalar() + "' was not validated as a number");
  return *value;
}

long long wholeNumberOf(const YAML::Node& number) {
  const std::string& t = number.Scalar();
  long long value = 0;
  const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), value);
  if (ec != std::errc() || end != t.data() + t.size()) {
    throw std::logic_error("spec::wholeNumberOf: '" + t + "' was not validated as a whole number");
  }
  return value;
}

std::string joinNames(const std::vector<std::string>& names) { return join(names, ", "); }

std::string location(const std::string& source, const YAML::Mark& mark) {
  if (mark.is_null()) return source;
  return source + ":" + std::to_string(mark.line + 1) + ":" + std::to_string(mark.column + 1);
}

std::string expected(const Node& spec) {
  if (!spec.expectation.empty()) return spec.expectation;
  switch (spec.kind) {
    case Kind::Number: {
      const std::string r = rangeText(spec.range);
      return r.empty() ? "a number" : "a number " + r;
    }
    case Kind::Integer: {
      const std::string r = rangeText(spec.range);
      return r.empty() ? "an integer" : "an integer " + r;
    }
    case Kind::Boolean: return "true or false";
    case Kind::String:
      if (spec.safeName) {
        return "a name of at most " + std::to_string(kMaxNameLength) +
               " letters, digits, '.', '_' and '-', starting with a letter or digit";
      }
      return spec.choices.empty() ? "a string" : "one of: " + join(spec.choices, ", ");
    case Kind::Array: {
      std::string count;
      if (spec.minItems && spec.maxItems && *spec.minItems == *spec.maxItems) {
        count = std::to_string(*spec.minItems) + " ";
      } else if (spec.minItems && *spec.minItems > 0) {
        count = "at least " + std::to_string(*spec.minItems) + " ";
      }
      return "a list of " + count + "items, each " + expected(*spec.items);
    }
    case Kind::Object: return "a mapping";
    case Kind::Choice: return "a mapping with a 'type'";
    case Kind::Map: return "a mapping whose values are each " + expected(*spec.items);
    case Kind::Any: return "a value";
    case Kind::OneOf: {
      std::vector<std::string> forms;
      for (const auto& o : spec.options) forms.push_back(expected(*o));
      return join(forms, " or ");
    }
  }
  return "a value";
}

namespace {

/// A number validateScalar accepts as is, told without building any text; anything else goes
/// through validateScalar, which accepts it or says why not.
bool isPlainNumber(const YAML::Node& node, const Node& spec) {
  if (spec.kind != Kind::Number || !node.IsScalar() || node.Tag() != "?" || hasLeadingZero(node.Scalar())) {
    return false;
  }
  const auto value = parseDouble(node);
  return value && inRange(*value, spec.range);
}

/// The checks of validateAt on a list of numbers, or of lists of them, without building the
/// effective value: large matrices stay cheap, and the caller keeps the input's marks.
void checkInPlace(const YAML::Node& input, const Node& spec, const std::string& source, const Path& path) {
  if (spec.kind != Kind::Array) {
    if (!isPlainNumber(input, spec)) (void)validateScalar(input, spec, source, path);
    return;
  }
  if (!input.IsSequence()) {
    fail(source, input.Mark(), path, "expected " + expected(spec) + ", got " + describeValue(input));
  }
  const std::size_t n = input.size();
  if ((spec.minItems && n < *spec.minItems) || (spec.maxItems && n > *spec.maxItems)) {
    fail(source, input.Mark(), path, "expected " + expected(spec) + ", got " + std::to_string(n) + " items");
  }
  const Node& items = *spec.items;
  std::size_t i = 0;
  for (const YAML::Node& entry : input) {
    if (entry.IsNull()) {
      fail(source, entry.Mark(), item(path, spec, i), "expected " + expected(items) + ", got an empty value");
    }
    // Numbers are checked without their path, which is only spelled out for a message.
    if (items.kind == Kind::Array || !isPlainNumber(entry, items)) checkInPlace(entry, items, source, item(path, spec, i));
    ++i;
  }
}

YAML::Node validateAt(const YAML::Node& input, const Node& spec, const std::string& source, const Path& path) {
  switch (spec.kind) {
    case Kind::Array: {
      if (!input.IsSequence()) {
        fail(source, input.Mark(), path, "expected " + expected(spec) + ", got " + describeValue(input));
      }
      if (spec.inPlace) {
        checkInPlace(input, spec, source, path);
        return input;
      }
      const std::size_t n = input.size();
      if ((spec.minItems && n < *spec.minItems) || (spec.maxItems && n > *spec.maxItems)) {
        fail(source, input.Mark(), path,
             "expected " + expected(spec) + ", got " + std::to_string(n) + " items");
      }
      YAML::Node out(YAML::NodeType::Sequence);
      for (std::size_t i = 0; i < n; ++i) {
        const YAML::Node entry = input[i];
        const Path itemPath = item(path, spec, i);
        if (entry.IsNull()) {
          fail(source, entry.Mark(), itemPath, "expected " + expected(*spec.items) + ", got an empty value");
        }
        out.push_back(validateAt(entry, *spec.items, source, itemPath));
      }
      return out;
    }
    case Kind::Object: return validateObject(input, spec, source, path);
    case Kind::Map: {
      if (!input.IsMap()) {
        fail(source, input.Mark(), path, "expected " + expected(spec) + ", got " + describeValue(input));
      }
      if (spec.minItems && input.size() < *spec.minItems) {
        fail(source, input.Mark(), path, "expected " + expected(spec) + ", got " + counted(input.size(), "entry", "entries"));
      }
      std::set<std::string> seen;
      YAML::Node out(YAML::NodeType::Map);
      for (const auto& entry : input) {
        const YAML::Node key = entry.first;
        if (!key.IsScalar() || key.Scalar().empty()) fail(source, key.Mark(), path, "keys must be plain names");
        const Path keyPath = member(path, key.Scalar());
        if (!seen.insert(key.Scalar()).second) fail(source, key.Mark(), keyPath, "appears twice");
        if (entry.second.IsNull()) {
          fail(source, entry.second.Mark().is_null() ? key.Mark() : entry.second.Mark(), keyPath,
               "expected " + expected(*spec.items) + ", got an empty value");
        }
        out[key.Scalar()] = validateAt(entry.second, *spec.items, source, keyPath);
      }
      return out;
    }
    case Kind::Any:
      if (input.IsNull() || !input.IsDefined()) fail(source, input.Mark(), path, "expected a value, got an empty value");
      return YAML::Clone(input);
    case Kind::OneOf: {
      const auto shapeOf = [](Kind k) {
        switch (k) {
          case Kind::Array: return YAML::NodeType::Sequence;
          case Kind::Object:
          case Kind::Choice:
          case Kind::Map: return YAML::NodeType::Map;
          default: return YAML::NodeType::Scalar;
        }
      };
      for (const auto& option : spec.options) {
        if (option->kind == Kind::Any || shapeOf(option->kind) == input.Type()) return validateAt(input, *option, source, path);
      }
      fail(source, input.Mark(), path, "expected " + expected(spec) + ", got " + describeValue(input));
    }
    case Kind::Choice: {
      if (!input.IsMap()) {
        fail(source, input.Mark(), path, "expected " + expected(spec) + ", got " + describeValue(input));
      }
      const YAML::Node type = input["type"];
      std::vector<std::string> names;
      for (const auto& a : spec.alternatives) names.push_back(a.first);
      const Path typePath = member(path, "type");
      if (!type.IsDefined()) {
        fail(source, input.Mark(), typePath,
             "missing required field (the component type; one of: " + join(names, ", ") + ")");
      }
      if (!type.IsScalar()) {
        fail(source, type.Mark(), typePath, "expected one of: " + join(names, ", ") + ", got " + describeValue(type));
      }
      for (const auto& [name, alternative] : spec.alternatives) {
        if (name == type.Scalar()) return validateObject(input, *alternative, source, path);
      }
      fail(source, type.Mark(), typePath,
           "unknown type '" + type.Scalar() + "'" + suggestion(type.Scalar(), names) +
               "; known types: " + join(names, ", "));
    }
    default: return validateScalar(input, spec, source, path);
  }
}

}  // namespace

YAML::Node validate(const YAML::Node& input, const Node& spec, const std::string& source,
                    const std::string& path) {
  return validateAt(input, spec, source, Path{path, {}});
}

std::string jsonQuote(const std::string& text) { return quote(text); }

std::string toJsonSchema(const Node& spec, const std::string& title, const std::string& id,
                         const std::vector<std::string>& rules) {
  Json root = schemaOf(spec);
  auto& obj = std::get<JsonObject>(root.value);
  if (!rules.empty()) {
    JsonArray all;
    for (const auto& r : rules) all.push_back(Json{Raw{r}});
    obj.emplace_back("allOf", Json{all});
  }
  obj.insert(obj.begin(), {"title", Json{title}});
  obj.insert(obj.begin(), {"$id", Json{id}});
  obj.insert(obj.begin(), {"$schema", Json{std::string("http://json-schema.org/draft-07/schema#")}});
  std::string out;
  dump(root, 0, out);
  return out + "\n";
}

std::string toYaml(const YAML::Node& node) {
  YAML::Emitter e;
  e.SetIndent(2);
  emit(e, node);
  return std::string(e.c_str()) + "\n";
}

}  // namespace pilco::spec
