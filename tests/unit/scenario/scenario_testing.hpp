#pragma once
// Shared helpers of the scenario tests: a small valid scenario text, one entry per line so that
// tests can edit single lines and know the line numbers of the messages; the paths of the
// scenario files in configs/; message matchers and bit-exact comparisons.
#include <catch2/catch.hpp>

#include <bit>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "pilco/core/types.hpp"
#include "pilco/scenario/scenario.hpp"

namespace pilco::test {

/// Matches an exception whose what() contains `part` (Catch2 2 has only the exact Message).
class ContainsMessage : public Catch::MatcherBase<std::exception> {
 public:
  explicit ContainsMessage(std::string part) : part_(std::move(part)) {}
  bool match(const std::exception& e) const override {
    return std::string(e.what()).find(part_) != std::string::npos;
  }
  std::string describe() const override { return "message contains \"" + part_ + "\""; }

 private:
  std::string part_;
};

/// Matches an exception whose what() starts with `prefix` (e.g. "test.yaml:5:18: ").
class StartsWithMessage : public Catch::MatcherBase<std::exception> {
 public:
  explicit StartsWithMessage(std::string prefix) : prefix_(std::move(prefix)) {}
  bool match(const std::exception& e) const override {
    return std::string(e.what()).rfind(prefix_, 0) == 0;
  }
  std::string describe() const override { return "message starts with \"" + prefix_ + "\""; }

 private:
  std::string prefix_;
};

inline ContainsMessage MessageHas(std::string part) { return ContainsMessage(std::move(part)); }
inline StartsWithMessage MessageAt(std::string prefix) { return StartsWithMessage(std::move(prefix)); }

/// A valid cart-pole scenario; the comments give the 1-based line numbers.
inline std::vector<std::string> cartPoleLines() {
  return {
      "name: test",                                                 // 1
      "seed: 3",                                                    // 2
      "plant:",                                                     // 3
      "  type: cart_pole",                                          // 4
      "  sampling_time: 0.1",                                       // 5
      "  measurement_noise_std: [0.01, 0.01, 0.01, 0.01]",          // 6
      "indices:",                                                   // 7
      "  state: [x, v, dtheta, theta]",                             // 8
      "  angles: [theta]",                                          // 9
      "  dynamics_inputs: [x, v, dtheta, sin(theta), cos(theta)]",  // 10
      "  policy_inputs: [x, v, dtheta, sin(theta), cos(theta)]",    // 11
      "  difference_targets: [x, v, dtheta, theta]",                // 12
      "start:",                                                     // 13
      "  mean: [0, 0, 0, 0]",                                       // 14
      "  std: [0.1, 0.1, 0.1, 0.1]",                                // 15
      "policy:",                                                    // 16
      "  type: rbf",                                                // 17
      "  basis_functions: 5",                                       // 18
      "  max_control: [10]",                                        // 19
      "cost:",                                                      // 20
      "  type: cart_pole_distance",                                 // 21
      "dynmodel:",                                                  // 22
      "  type: gp",                                                 // 23
      "learning:",                                                  // 24
      "  horizon: 10",                                              // 25
      "  iterations: 2",                                            // 26
  };
}

/// A valid double-pendulum scenario with two controls of different limits.
inline std::vector<std::string> doublePendulumLines() {
  return {
      "name: two_links",
      "plant:",
      "  type: double_pendulum",
      "  sampling_time: 0.05",
      "  measurement_noise_std: [0.01, 0.01, 0.01, 0.01]",
      "indices:",
      "  state: [dtheta1, dtheta2, theta1, theta2]",
      "  angles: [theta1, theta2]",
      "  dynamics_inputs: [dtheta1, dtheta2, sin(theta1), cos(theta1), sin(theta2), cos(theta2)]",
      "  policy_inputs: [dtheta1, dtheta2, sin(theta1), cos(theta1), sin(theta2), cos(theta2)]",
      "  difference_targets: [dtheta1, dtheta2, theta1, theta2]",
      "start:",
      "  mean: [0, 0, 3.141592653589793, 3.141592653589793]",
      "  std: [0.1, 0.1, 0.01, 0.01]",
      "policy:",
      "  type: rbf",
      "  basis_functions: 4",
      "  max_control: [1, 3]",
      "cost:",
      "  type: double_pendulum_distance",
      "dynmodel:",
      "  type: gp",
      "learning:",
      "  horizon: 20",
      "  iterations: 1",
  };
}

inline std::string joinLines(const std::vector<std::string>& lines) {
  std::string text;
  for (const std::string& line : lines) text += line + "\n";
  return text;
}

/// `lines` with line `number` (1-based) replaced.
inline std::vector<std::string> withLine(std::vector<std::string> lines, std::size_t number,
                                         const std::string& replacement) {
  lines.at(number - 1) = replacement;
  return lines;
}

/// `lines` without line `number` (1-based).
inline std::vector<std::string> withoutLine(std::vector<std::string> lines, std::size_t number) {
  lines.erase(lines.begin() + static_cast<std::ptrdiff_t>(number - 1));
  return lines;
}

/// `lines` with `extra` inserted after line `number` (1-based; 0 inserts at the top).
inline std::vector<std::string> withLinesAfter(std::vector<std::string> lines, std::size_t number,
                                               const std::vector<std::string>& extra) {
  lines.insert(lines.begin() + static_cast<std::ptrdiff_t>(number), extra.begin(), extra.end());
  return lines;
}

inline Scenario parseLines(const std::vector<std::string>& lines,
                           const std::string& source = "test.yaml") {
  return parseScenario(joinLines(lines), source);
}

/// The repository root. The test programs know the reference directory,
/// PILCO_REFERENCE_DIR = "<repo>/tests/data/reference", so the root is three levels up.
inline std::filesystem::path repositoryRoot() {
  return std::filesystem::path(PILCO_REFERENCE_DIR "/../../..").lexically_normal();
}

inline std::filesystem::path configPath(const std::string& file) {
  return repositoryRoot() / "configs" / file;
}

inline std::string readText(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + path.string());
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

/// The six scenario files with the tags of their reference vectors.
struct ConfigCase {
  std::string file;
  std::string tag;
  std::string plantType;
};

inline std::vector<ConfigCase> configCases() {
  return {{"pendulum.yaml", "pendulum", "pendulum"},
          {"cartpole.yaml", "cartPole", "cart_pole"},
          {"pendubot.yaml", "pendubot", "pendubot"},
          {"double_pendulum.yaml", "doublePendulum", "double_pendulum"},
          {"cart_double_pendulum.yaml", "cartDoublePendulum", "cart_double_pendulum"},
          {"unicycle.yaml", "unicycle", "unicycle"}};
}

inline std::uint64_t bitsOf(double x) { return std::bit_cast<std::uint64_t>(x); }

/// Entrywise identical bit patterns (so -0.0 differs from 0.0, and NaN equals itself).
inline bool bitEqual(const Mat& a, const Mat& b) {
  if (a.rows() != b.rows() || a.cols() != b.cols()) return false;
  for (Index j = 0; j < a.cols(); ++j) {
    for (Index i = 0; i < a.rows(); ++i) {
      if (bitsOf(a(i, j)) != bitsOf(b(i, j))) return false;
    }
  }
  return true;
}

}  // namespace pilco::test
