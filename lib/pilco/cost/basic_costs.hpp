#pragma once
// The general building blocks of the seed (chapter 3.3): saturating, quadratic, hinge and
// linear costs of a Gaussian state.
#include "pilco/cost/cost.hpp"

namespace pilco {

/// lossSat: c(x) = 1 - exp(-(x - z)' W (x - z) / 2), in [0, 1]. W plays the role of a
/// precision matrix and is never inverted; zero rows and columns remove variables.
class SaturatingCost final : public Cost {
 public:
  SaturatingCost(Mat W, Vec z);
  [[nodiscard]] Index dim() const override { return z_.size(); }

 protected:
  [[nodiscard]] CostMoments doEvaluate(const Vec& m, const Mat& s, Derivatives derivs) const override;

 private:
  Mat W_;
  Vec z_;
};

/// lossQuad: c(x) = (x - z)' W (x - z), for any (not necessarily symmetric) W.
class QuadraticCost final : public Cost {
 public:
  QuadraticCost(Mat W, Vec z);
  [[nodiscard]] Index dim() const override { return z_.size(); }

 protected:
  [[nodiscard]] CostMoments doEvaluate(const Vec& m, const Mat& s, Derivatives derivs) const override;

 private:
  Mat W_;
  Vec z_;
};

/// lossHinge (1-D): c(x) = a * (max(0, x - b2) + max(0, b1 - x)), corners b1 <= b2 that may be
/// infinite (a one-sided hinge).
class HingeCost final : public Cost {
 public:
  HingeCost(double slope, double lower, double upper);
  [[nodiscard]] Index dim() const override { return 1; }
  /// Derivative of the expected cost with respect to the corners (b1, b2).
  [[nodiscard]] Eigen::RowVector2d dLdb(double m, double s) const;

 protected:
  [[nodiscard]] CostMoments doEvaluate(const Vec& m, const Mat& s, Derivatives derivs) const override;

 private:
  double a_, b1_, b2_;
};

/// lossLin: c(x) = a' (x - b).
class LinearCost final : public Cost {
 public:
  LinearCost(Vec a, Vec b);
  [[nodiscard]] Index dim() const override { return a_.size(); }

 protected:
  [[nodiscard]] CostMoments doEvaluate(const Vec& m, const Mat& s, Derivatives derivs) const override;

 private:
  Vec a_, b_;
};

}  // namespace pilco
