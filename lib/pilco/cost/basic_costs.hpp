#pragma once
// The general building blocks of the seed (chapter 3.3): saturating, quadratic, hinge and
// linear costs of a Gaussian state x ~ N(m, s). Every cost returns L = E[c], S = V[c],
// C = s^{-1} cov(x, c) = (dL/dm)' and all their derivatives (see cost.hpp).
#include "pilco/cost/cost.hpp"

namespace pilco {

/// lossSat: c(x) = 1 - exp(-(x - z)' W (x - z) / 2), in [0, 1]. W plays the role of a
/// precision matrix and is never inverted; zero rows and columns remove variables. W must be
/// symmetric positive semi-definite (InvalidArgument otherwise). The equations are in
/// cost/saturating_moments.hpp; as in the original, a variance below 1e-12 is returned as 0.
class SaturatingCost final : public Cost {
 public:
  SaturatingCost(Mat W, Vec z);
  [[nodiscard]] Index dim() const override { return z_.size(); }

 protected:
  [[nodiscard]] CostMoments doEvaluate(const Vec& m, const Mat& s, Derivatives derivs) const override;

 private:
  Mat W_;
  Vec z_;
  Mat factor_;  ///< F with W = F F'
};

/// lossQuad: c(x) = (x - z)' W (x - z), for any (not necessarily symmetric) W. Only the
/// symmetric part V = (W + W')/2 matters; with d = m - z:
///   L = tr(V s) + d'V d,                 dL/dm = 2 (V d)',      dL/ds = V
///   S = 2 tr(V s V s) + 4 d' V s V d,    dS/dm = 8 (V s V d)',  dS/ds = 4 V s V + 4 V d d' V
///   C = 2 V d,                           dC/dm = 2 V,           dC/ds = 0.
/// (The original package uses W in place of V in dLdm and C, and computes its variance
/// derivatives from the wrong matrix.)
class QuadraticCost final : public Cost {
 public:
  QuadraticCost(Mat W, Vec z);
  [[nodiscard]] Index dim() const override { return z_.size(); }

 protected:
  [[nodiscard]] CostMoments doEvaluate(const Vec& m, const Mat& s, Derivatives derivs) const override;

 private:
  Mat V_;  ///< symmetric part of W
  Vec z_;
};

/// lossHinge (1-D): c(x) = a * (max(0, x - b2) + max(0, b1 - x)), corners b1 <= b2 that may be
/// infinite (a one-sided hinge). With sigma = sqrt(s), the upper hinge h = max(0, x - b2),
/// t = m - b2, u = t / sigma and the standard normal Phi, phi:
///   E[h] = t Phi(u) + sigma phi(u),   E[h^2] = (t^2 + s) Phi(u) + t sigma phi(u),
///   dE[h]/dm = Phi(u),  dE[h]/ds = phi(u) / (2 sigma),  dE[h^2]/dm = 2 E[h],  dE[h^2]/ds = Phi(u),
/// the lower hinge mirrored (x -> -x), and h * (lower hinge) = 0, so
/// S = a^2 (E[h^2] + E[g^2]) - L^2. C = dL/dm, dC/dm = 2 dL/ds (heat equation).
class HingeCost final : public Cost {
 public:
  HingeCost(double slope, double lower, double upper);
  [[nodiscard]] Index dim() const override { return 1; }
  /// Derivative of the expected cost with respect to the corners (b1, b2):
  /// (a Phi((b1 - m)/sigma), -a Phi((m - b2)/sigma)), 0 for an infinite corner.
  /// Throws InvalidArgument unless m is finite and s >= 0 finite.
  [[nodiscard]] Eigen::RowVector2d dLdb(double m, double s) const;

 protected:
  [[nodiscard]] CostMoments doEvaluate(const Vec& m, const Mat& s, Derivatives derivs) const override;

 private:
  double a_, b1_, b2_;
};

/// lossLin: c(x) = a' (x - b): L = a'(m - b), S = a' s a, C = a, dS/ds = a a', the other
/// derivatives zero.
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
