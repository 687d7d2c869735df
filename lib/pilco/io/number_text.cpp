#include "pilco/io/number_text.hpp"

#include <charconv>
#include <cmath>
#include <system_error>

namespace pilco {

void appendShortest(std::string& out, double value) {
  // The longest shortest form is 24 characters: "-2.2250738585072014e-308".
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  out.append(buffer, result.ptr);
}

std::string formatShortest(double value) {
  std::string text;
  appendShortest(text, value);
  return text;
}

ParsedNumber parseNumber(std::string_view text) {
  ParsedNumber parsed;
  const char* end = text.data() + text.size();
  const auto result = std::from_chars(text.data(), end, parsed.value);
  if (result.ec == std::errc::invalid_argument || result.ptr != end) {
    parsed.status = NumberStatus::not_a_number;
  } else if (result.ec == std::errc::result_out_of_range) {
    parsed.status = NumberStatus::out_of_range;
  } else if (!std::isfinite(parsed.value)) {
    parsed.status = NumberStatus::not_finite;
  } else {
    parsed.status = NumberStatus::ok;
  }
  return parsed;
}

bool hasLeadingZero(std::string_view text) {
  if (!text.empty() && (text[0] == '-' || text[0] == '+')) text.remove_prefix(1);
  return text.size() > 1 && text[0] == '0' && text[1] >= '0' && text[1] <= '9';
}

std::string leadingZeroText(std::string_view text) {
  return "'" + std::string(text) + "' has a leading zero (octal to some YAML readers); write it without";
}

}  // namespace pilco
