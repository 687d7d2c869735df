#pragma once
// Shared helpers of the io tests: a scratch directory that cleans up after itself, random
// doubles drawn from all finite bit patterns, and bit-exact comparisons.
#include <catch2/catch.hpp>
#include <unistd.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "pilco/core/random.hpp"
#include "pilco/core/types.hpp"

namespace pilco::test {

namespace fs = std::filesystem;

/// Matches an exception whose what() contains `part` (Catch2 2 has only the exact Message).
class MessageContainsMatcher : public Catch::MatcherBase<std::exception> {
 public:
  explicit MessageContainsMatcher(std::string part) : part_(std::move(part)) {}
  bool match(const std::exception& e) const override { return std::string(e.what()).find(part_) != std::string::npos; }
  std::string describe() const override { return "message contains \"" + part_ + "\""; }

 private:
  std::string part_;
};

inline MessageContainsMatcher MessageContains(std::string part) { return MessageContainsMatcher(std::move(part)); }

/// A fresh, empty directory under the system's temporary directory, removed with its contents.
class ScratchDirectory {
 public:
  ScratchDirectory() {
    static int counter = 0;
    path_ = fs::temp_directory_path() /
            ("pilco-io-test-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ScratchDirectory(const ScratchDirectory&) = delete;
  ScratchDirectory& operator=(const ScratchDirectory&) = delete;
  ~ScratchDirectory() {
    std::error_code ignored;
    fs::permissions(path_, fs::perms::owner_all, fs::perm_options::add, ignored);
    fs::remove_all(path_, ignored);
  }
  [[nodiscard]] const fs::path& path() const { return path_; }
  [[nodiscard]] fs::path operator/(const std::string& name) const { return path_ / name; }
  /// The names in the directory, sorted.
  [[nodiscard]] std::vector<std::string> entries() const {
    std::vector<std::string> names;
    for (const auto& entry : fs::directory_iterator(path_)) names.push_back(entry.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
  }

 private:
  fs::path path_;
};

/// Writes a file without the code under test.
inline void writePlain(const fs::path& path, const std::string& contents) {
  std::ofstream out(path, std::ios::binary);
  out << contents;
  REQUIRE(out.good());
}

/// Reads a file without the code under test.
inline std::string readPlain(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  REQUIRE(in.good());
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

inline std::uint64_t bits(double x) { return std::bit_cast<std::uint64_t>(x); }

/// A finite double with uniformly random bits: every exponent, subnormals and both zeros occur.
inline double randomDouble(Rng& rng) {
  for (;;) {
    const double x = std::bit_cast<double>(static_cast<std::uint64_t>(rng.engine()()));
    if (std::isfinite(x)) return x;
  }
}

/// Doubles whose text form is most likely to go wrong.
inline std::vector<double> awkwardDoubles() {
  using limits = std::numeric_limits<double>;
  return {0.0,
          -0.0,
          limits::denorm_min(),
          -limits::denorm_min(),
          3.0 * limits::denorm_min(),
          1.5e-310,
          limits::min(),
          std::nextafter(limits::min(), 0.0),
          limits::max(),
          limits::lowest(),
          1e300,
          -1e300,
          1e-300,
          0.1,
          1.0 / 3.0,
          std::nextafter(1.0, 2.0),
          9007199254740993.0,
          123456789012345680000.0,
          5e-324};
}

inline Mat randomMatrix(Rng& rng, Index rows, Index cols) {
  Mat a(rows, cols);
  for (Index j = 0; j < cols; ++j)
    for (Index i = 0; i < rows; ++i) a(i, j) = randomDouble(rng);
  return a;
}

/// Same shape and the same bits in every entry (so -0.0 differs from 0.0).
inline void requireBitEqual(const Mat& actual, const Mat& expected, const std::string& label) {
  INFO(label);
  REQUIRE(actual.rows() == expected.rows());
  REQUIRE(actual.cols() == expected.cols());
  Index mismatches = 0;
  for (Index j = 0; j < expected.cols(); ++j) {
    for (Index i = 0; i < expected.rows(); ++i) {
      if (bits(actual(i, j)) != bits(expected(i, j))) {
        ++mismatches;
        UNSCOPED_INFO("entry (" << i << ", " << j << "): " << actual(i, j) << " != " << expected(i, j));
      }
    }
  }
  CHECK(mismatches == 0);
}

}  // namespace pilco::test
