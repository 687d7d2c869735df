#pragma once
// Shared helpers of the moments tests: reference comparison of a GaussianMap, Gaussian
// sampling for the Monte-Carlo checks, and the finite-difference check of a block.
#include <catch2/catch.hpp>

#include <array>
#include <functional>
#include <string>

#include "pilco/core/gaussian_map.hpp"
#include "pilco/core/gradient_check.hpp"
#include "pilco/core/random.hpp"
#include "support/reference.hpp"

namespace pilco::test {

inline constexpr double kRel = 1e-8;
inline constexpr double kAbs = 1e-10;

/// Compare every output of g with the reference outputs named, in order, M S C dMdm dSdm dCdm
/// dMds dSds dCds. The input-covariance derivatives are compared in symmetric form: the
/// original package puts some cross-covariance terms into one of the columns (i, j), (j, i).
inline void requireMatchesReference(const GaussianMap& g, const YAML::Node& out,
                                    const std::array<const char*, 9>& names, Index dim,
                                    const std::string& label) {
  requireClose(g.M, matrix(out[names[0]]), kRel, kAbs, label + " M");
  requireClose(g.S, matrix(out[names[1]]), kRel, kAbs, label + " S");
  requireClose(g.C, matrix(out[names[2]]), kRel, kAbs, label + " C");
  requireClose(g.dMdm, matrix(out[names[3]]), kRel, kAbs, label + " dMdm");
  requireClose(g.dSdm, matrix(out[names[4]]), kRel, kAbs, label + " dSdm");
  requireClose(g.dCdm, matrix(out[names[5]]), kRel, kAbs, label + " dCdm");
  requireClose(g.dMds, symmetricColumns(matrix(out[names[6]]), dim), kRel, kAbs, label + " dMds");
  requireClose(g.dSds, symmetricColumns(matrix(out[names[7]]), dim), kRel, kAbs, label + " dSds");
  requireClose(g.dCds, symmetricColumns(matrix(out[names[8]]), dim), kRel, kAbs, label + " dCds");
}

/// Run checkBlockGradients and require every block to be present and within `tolerance`.
inline void requireGradients(const BlockFunction& f, const Vec& m, const Mat& s,
                             double tolerance = 1e-6) {
  const auto entries = checkBlockGradients(f, m, s, Vec());
  REQUIRE(entries.size() == 6);
  for (const auto& e : entries) {
    INFO(e.name << ": max scaled error " << e.error);
    CHECK(e.error <= tolerance);
  }
}

/// Draws of x ~ N(m, s) through a Cholesky factor of s (s positive definite).
class GaussianSampler {
 public:
  GaussianSampler(const Vec& m, const Mat& s) : m_(m), l_(s.llt().matrixL()) {}
  Vec draw(Rng& rng) const { return m_ + l_ * rng.normalVector(m_.size()); }

 private:
  Vec m_;
  Mat l_;
};

/// Sample mean, covariance and s^{-1} cov(x, y) of y = f(x) over n draws, with the standard
/// error of every entry (from the spread of the per-draw terms).
struct MonteCarloMoments {
  Vec mean, meanSe;
  Mat cov, covSe;
  Mat c, cSe;
};

inline MonteCarloMoments monteCarlo(const std::function<Vec(const Vec&)>& f, const Vec& m,
                                    const Mat& s, int n, std::uint64_t seed) {
  Rng rng(seed);
  const GaussianSampler sampler(m, s);
  const Index d = m.size();
  Mat xs(d, n);
  for (int k = 0; k < n; ++k) xs.col(k) = sampler.draw(rng);
  const Index e = f(m).size();
  Mat ys(e, n);
  for (int k = 0; k < n; ++k) ys.col(k) = f(xs.col(k));

  MonteCarloMoments r;
  const double nn = n;
  r.mean = ys.rowwise().mean();
  r.meanSe = ((ys.colwise() - r.mean).array().square().rowwise().sum() / (nn - 1.0) / nn).sqrt();

  const Mat yc = ys.colwise() - r.mean;
  r.cov.resize(e, e);
  r.covSe.resize(e, e);
  for (Index a = 0; a < e; ++a) {
    for (Index b = 0; b < e; ++b) {
      const Eigen::ArrayXd p = yc.row(a).array() * yc.row(b).array();
      const double mu = p.mean();
      r.cov(a, b) = mu;
      r.covSe(a, b) = std::sqrt((p - mu).square().sum() / (nn - 1.0) / nn);
    }
  }

  // s^{-1} cov(x, y) = E[s^{-1} (x - m) y']: an average of i.i.d. terms.
  const Mat z = s.llt().solve(xs.colwise() - m);  // D x n
  r.c.resize(d, e);
  r.cSe.resize(d, e);
  for (Index i = 0; i < d; ++i) {
    for (Index b = 0; b < e; ++b) {
      const Eigen::ArrayXd p = z.row(i).array() * ys.row(b).array();
      const double mu = p.mean();
      r.c(i, b) = mu;
      r.cSe(i, b) = std::sqrt((p - mu).square().sum() / (nn - 1.0) / nn);
    }
  }
  return r;
}

/// |actual - estimate| <= k * se entrywise (plus a tiny floor for entries that are exactly
/// zero in both, where the standard error vanishes).
inline void requireWithinStandardErrors(const Mat& actual, const Mat& estimate, const Mat& se,
                                        double k, const std::string& what) {
  INFO(what);
  REQUIRE(actual.rows() == estimate.rows());
  REQUIRE(actual.cols() == estimate.cols());
  for (Index j = 0; j < actual.cols(); ++j) {
    for (Index i = 0; i < actual.rows(); ++i) {
      INFO("entry (" << i << ", " << j << "): analytic " << actual(i, j) << ", sampled "
                     << estimate(i, j) << " +- " << se(i, j));
      CHECK(std::abs(actual(i, j) - estimate(i, j)) <= k * se(i, j) + 1e-12);
    }
  }
}

}  // namespace pilco::test
