#include "support/reference.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <sstream>

#include "pilco/core/vectorize.hpp"

namespace pilco::test {

YAML::Node loadReference(const std::string& file) {
  return YAML::LoadFile(std::string(PILCO_REFERENCE_DIR) + "/" + file);
}

std::vector<YAML::Node> referenceCases(const std::string& file) {
  const YAML::Node root = loadReference(file);
  std::vector<YAML::Node> out;
  for (const auto& c : root["cases"]) out.push_back(c);
  return out;
}

double number(const YAML::Node& n) {
  const std::string s = n.Scalar();
  if (s == "Inf") return std::numeric_limits<double>::infinity();
  if (s == "-Inf") return -std::numeric_limits<double>::infinity();
  if (s == "NaN") return std::numeric_limits<double>::quiet_NaN();
  return n.as<double>();
}

Mat matrix(const YAML::Node& n) {
  if (n.IsScalar()) return Mat::Constant(1, 1, number(n));
  if (!n.IsSequence()) throw std::runtime_error("reference: not a matrix");
  if (n.size() == 0) return Mat(0, 0);
  if (n[0].IsScalar()) {
    Mat out(n.size(), 1);
    for (std::size_t i = 0; i < n.size(); ++i) out(static_cast<Index>(i), 0) = number(n[i]);
    return out;
  }
  const auto rows = static_cast<Index>(n.size());
  const auto cols = static_cast<Index>(n[0].size());
  Mat out(rows, cols);
  for (Index i = 0; i < rows; ++i) {
    const YAML::Node row = n[static_cast<std::size_t>(i)];
    if (static_cast<Index>(row.size()) != cols) throw std::runtime_error("reference: ragged matrix");
    for (Index j = 0; j < cols; ++j) out(i, j) = number(row[static_cast<std::size_t>(j)]);
  }
  return out;
}

Vec vector(const YAML::Node& n) {
  const Mat m = matrix(n);
  return Eigen::Map<const Vec>(m.data(), m.size());
}

std::vector<Mat> pages(const YAML::Node& n) {
  if (n.IsSequence() && n.size() > 0 && n[0].IsSequence() && n[0].size() > 0 &&
      n[0][0].IsSequence()) {
    std::vector<Mat> out;
    for (const auto& p : n) out.push_back(matrix(p));
    return out;
  }
  return {matrix(n)};
}

std::vector<Index> indices(const YAML::Node& n) {
  std::vector<Index> out;
  if (n.IsScalar()) {
    out.push_back(static_cast<Index>(number(n)) - 1);
  } else {
    for (const auto& e : n) {
      const auto sub = indices(e);
      out.insert(out.end(), sub.begin(), sub.end());
    }
  }
  return out;
}

void requireClose(const Mat& actual, const Mat& expected, double rel, double abs,
                  const std::string& what) {
  INFO(what);
  REQUIRE(actual.rows() == expected.rows());
  REQUIRE(actual.cols() == expected.cols());
  double worst = 0.0;
  Index wi = 0, wj = 0;
  for (Index j = 0; j < expected.cols(); ++j) {
    for (Index i = 0; i < expected.rows(); ++i) {
      const double e = expected(i, j);
      const double a = actual(i, j);
      const double tol = std::max(rel * std::abs(e), abs);
      const double err = std::abs(a - e);
      const double excess = err == 0.0 ? 0.0 : err / tol;
      if (!(excess <= worst)) {  // also catches NaN
        worst = std::isnan(excess) ? INFINITY : excess;
        wi = i;
        wj = j;
      }
    }
  }
  std::ostringstream o;
  if (expected.size() > 0) {
    o.precision(17);
    o << what << ": worst entry (" << wi << ", " << wj << ") actual " << actual(wi, wj)
      << " expected " << expected(wi, wj) << " (error / tolerance = " << worst << ")";
  }
  INFO(o.str());
  CHECK(worst <= 1.0);
}

Mat symmetricColumns(const Mat& d, Index dim) {
  Mat out = d;
  symmetrizeColumns(out, dim);
  return out;
}

}  // namespace pilco::test
