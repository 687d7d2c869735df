#include "options.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cstdint>
#include <string>

#include "pilco/io/number_text.hpp"

namespace pilco::app {

namespace {

bool allDigits(const std::string& text) {
  return !text.empty() && std::all_of(text.begin(), text.end(), [](char c) { return std::isdigit(static_cast<unsigned char>(c)); });
}

std::string shown(const std::string& text) { return "'" + text + "'"; }

}  // namespace

CLI::Validator wholeNumberFrom(double min, double max) {
  const std::string range = "a whole number from " + formatShortest(min) + " to " + formatShortest(max);
  return CLI::Validator(
      [min, max, range](std::string& text) -> std::string {
        const bool negative = !text.empty() && text[0] == '-';
        const std::string digits = negative ? text.substr(1) : text;
        if (!allDigits(digits)) return shown(text) + " is not " + range;
        const ParsedNumber parsed = parseNumber(text);
        if (parsed.status != NumberStatus::ok || parsed.value < min || parsed.value > max) {
          return shown(text) + " is not " + range;
        }
        return {};
      },
      range);
}

CLI::Validator seedNumber() {
  const std::string range = "a whole number from 0 to 18446744073709551615";
  return CLI::Validator(
      [range](std::string& text) -> std::string {
        std::uint64_t value = 0;
        const char* end = text.data() + text.size();
        const auto result = std::from_chars(text.data(), end, value);
        if (!allDigits(text) || result.ec != std::errc() || result.ptr != end) return shown(text) + " is not " + range;
        return {};
      },
      range);
}

CLI::Validator numberFrom(double min, double max, bool excludeMin) {
  const std::string range =
      std::string("a number ") + (excludeMin ? "> " : ">= ") + formatShortest(min) + " and <= " + formatShortest(max);
  return CLI::Validator(
      [min, max, excludeMin, range](std::string& text) -> std::string {
        const ParsedNumber parsed = parseNumber(text);
        const double v = parsed.value;
        if (parsed.status != NumberStatus::ok || (excludeMin ? !(v > min) : !(v >= min)) || !(v <= max)) {
          return shown(text) + " is not " + range;
        }
        return {};
      },
      range);
}

CLI::Option* addOverrideOption(CLI::App& sub, std::vector<std::string>& overrides) {
  return sub.add_option("--set", overrides,
                        "Change a setting of the scenario, e.g. --set learning.horizon=60 --set "
                        "start.mean=[0,0] (repeatable; checked like the file; recorded in the effective scenario)")
      ->type_name("PATH=VALUE")
      ->expected(1)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
}

}  // namespace pilco::app
