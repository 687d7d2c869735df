#pragma once
// Checks of numeric command-line options with messages in the user's words. CLI11's own
// range checks print their bounds in full (a positive number's bound has 309 digits) and its
// unsigned conversion takes "-1" for 2^64 - 1; these do neither.
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace pilco::app {

/// A whole number from `min` to `max`: "--horizon: 0 is not a whole number from 1 to 10000".
CLI::Validator wholeNumberFrom(double min, double max);

/// A seed: a whole number from 0 to 18446744073709551615, written in decimal digits.
CLI::Validator seedNumber();

/// A number from `min` to `max` (either may be excluded): "--step: 2 is not a number > 0 and <= 0.1".
CLI::Validator numberFrom(double min, double max, bool excludeMin = false);

/// `--set PATH=VALUE`, repeatable, on a subcommand that reads a scenario (scenario/overrides.hpp).
CLI::Option* addOverrideOption(CLI::App& sub, std::vector<std::string>& overrides);

}  // namespace pilco::app
