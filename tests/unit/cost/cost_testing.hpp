#pragma once
// Shared helpers of the cost tests: a cost seen as a block for the finite-difference check,
// reference comparison, and Monte-Carlo moments of a cost.
#include <catch2/catch.hpp>

#include <cmath>
#include <functional>
#include <memory>
#include <string>

#include "pilco/core/gaussian_map.hpp"
#include "pilco/core/gradient_check.hpp"
#include "pilco/core/random.hpp"
#include "pilco/cost/cost.hpp"
#include "support/reference.hpp"

namespace pilco::test {

inline constexpr double kRel = 1e-8;
inline constexpr double kAbs = 1e-10;

/// The cost as a function of (m, s) for checkBlockGradients (the cost object is shared).
inline BlockFunction costBlock(std::shared_ptr<const Cost> cost) {
  return [cost](const Vec& m, const Mat& s, const Vec&, bool d) {
    return asGaussianMap(cost->evaluate(m, s, d ? Derivatives::Input : Derivatives::None));
  };
}

/// Every derivative block (dM, dS and, when the cost has C, dC; w.r.t. m and s) within
/// `tolerance` of central differences.
inline void requireCostGradients(std::shared_ptr<const Cost> cost, const Vec& m, const Mat& s,
                                 bool hasC = true, double tolerance = 1e-6) {
  const auto entries = checkBlockGradients(costBlock(std::move(cost)), m, s, Vec());
  REQUIRE(entries.size() == (hasC ? 6u : 4u));
  for (const auto& e : entries) {
    INFO(e.name << ": max scaled error " << e.error);
    CHECK(e.error <= tolerance);
  }
}

/// A D x D reference matrix (or a 1 x D^2 row) as the 1 x D^2 row of its column-major vec.
inline RowVec vecRowOf(const Mat& a) { return Eigen::Map<const RowVec>(a.data(), a.size()); }

/// Monte-Carlo estimates of E[c], V[c] and s^{-1} cov(x, c), each with its standard error.
struct CostSamples {
  double mean = 0, meanSe = 0;
  double var = 0, varSe = 0;
  Vec c, cSe;
};

inline CostSamples sampleCost(const std::function<double(const Vec&)>& f, const Vec& m,
                              const Mat& s, int n, std::uint64_t seed) {
  Rng rng(seed);
  const Mat l = s.llt().matrixL();
  const Index d = m.size();
  Mat z(d, n);
  Eigen::ArrayXd y(n);
  for (int k = 0; k < n; ++k) {
    const Vec e = rng.normalVector(d);
    z.col(k) = e;
    y(k) = f(m + l * e);
  }
  const double nn = n;
  CostSamples r;
  r.mean = y.mean();
  r.meanSe = std::sqrt((y - r.mean).square().sum() / (nn - 1.0) / nn);
  const Eigen::ArrayXd sq = (y - r.mean).square();
  r.var = sq.sum() / (nn - 1.0);
  r.varSe = std::sqrt((sq - sq.mean()).square().sum() / (nn - 1.0) / nn);
  // s^{-1} (x - m) = L^{-T} e for x = m + L e.
  const Mat w = l.transpose().triangularView<Eigen::Upper>().solve(z);
  r.c.resize(d);
  r.cSe.resize(d);
  for (Index i = 0; i < d; ++i) {
    const Eigen::ArrayXd p = w.row(i).transpose().array() * y;
    r.c(i) = p.mean();
    r.cSe(i) = std::sqrt((p - r.c(i)).square().sum() / (nn - 1.0) / nn);
  }
  return r;
}

}  // namespace pilco::test
