#include "pilco/io/internal/yaml_text.hpp"

#include <array>
#include <cmath>

#include "pilco/io/number_text.hpp"

namespace pilco {

void appendYamlNumber(std::string& out, double value) {
  if (std::isnan(value)) {
    out += ".nan";
  } else if (std::isinf(value)) {
    out += value > 0 ? ".inf" : "-.inf";
  } else if (value == 0.0 && std::signbit(value)) {
    out += "-0.0";
  } else {
    appendShortest(out, value);
  }
}

bool isYamlReservedWord(std::string_view text) {
  static const std::array<std::string_view, 9> kReserved = {"true", "false", "yes", "no", "on",
                                                           "off",  "y",     "n",   "null"};
  std::string lower;
  for (char c : text) lower += static_cast<char>(c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c);
  for (std::string_view word : kReserved) {
    if (lower == word) return true;
  }
  return false;
}

void appendYamlName(std::string& out, const std::string& name) {
  const char first = name.front();
  const bool plain = ((first >= 'a' && first <= 'z') || (first >= 'A' && first <= 'Z') || first == '_') &&
                     name.find_first_of("[]") == std::string::npos && !isYamlReservedWord(name);
  if (plain) {
    out += name;
  } else {
    out += '"';
    out += name;
    out += '"';
  }
}

}  // namespace pilco
