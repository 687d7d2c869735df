#pragma once
// Numbers as text, exactly: the shortest decimal that reads back as the same double
// (std::to_chars without a precision), and a strict, correctly rounded reader
// (std::from_chars). Together they round-trip every finite double bit for bit, including
// -0.0 and subnormals. Shared by the file formats of this module.
#include <string>
#include <string_view>

namespace pilco {

/// Appends the shortest round-trip representation of `value`: "0.1", "-0", "1e+300",
/// "5e-324". Non-finite values give "nan", "inf", "-inf"; writers reject them beforehand.
void appendShortest(std::string& out, double value);
[[nodiscard]] std::string formatShortest(double value);

enum class NumberStatus {
  ok,
  not_a_number,  // not a decimal number, or trailing characters
  out_of_range,  // a decimal number whose magnitude overflows, or underflows to zero
  not_finite,    // "nan", "inf", "infinity" (any case, optional sign)
};

struct ParsedNumber {
  double value = 0.0;
  NumberStatus status = NumberStatus::not_a_number;
};

/// Parses the whole of `text` (no surrounding spaces, no leading '+') as a decimal number in
/// fixed or scientific notation, rounded correctly to the nearest double.
[[nodiscard]] ParsedNumber parseNumber(std::string_view text);

/// Whether the integer part of a number has a leading zero ("040", "-007", "00.5"): octal to
/// YAML 1.1 readers, decimal to others, so pilco's readers refuse it rather than guess.
[[nodiscard]] bool hasLeadingZero(std::string_view text);
/// The message for such a number: "'040' has a leading zero (octal to some YAML readers); write it without".
[[nodiscard]] std::string leadingZeroText(std::string_view text);

}  // namespace pilco
